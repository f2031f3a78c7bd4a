// SPDX-License-Identifier: GPL-3.0-or-later
// Adding and removing a project's takes as one batch (opening and closing a project): the
// project's batch signals around the per-take ones, the Takes model's one reset instead of a
// row insert or removal per take, its rows and summaries, and the rows of single adds and
// removes as before; every change of a take reaching the project's one shared signal, the
// project's own state and the Takes model's row (no connection per take).
#include "document/project.h"
#include "panels/takefilterproxy.h"
#include "panels/takelistmodel.h"
#include "document/takesource.h"
#include "project/projectio.h"

#include <QSet>
#include <QSignalSpy>
#include <QTest>

using namespace mocapcut;

namespace {

/** CMU 13_29 read and proposed once; copies of it under other names are cheap takes with real data. */
const TakeData &sampleTake()
{
    static const TakeData take = [] {
        TakeData d;
        LoadError error;
        if (!loadNewTake(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/13_29.bvh"), d, error))
            qFatal("%s", qPrintable(error.toString()));
        return d;
    }();
    return take;
}

std::vector<TakeData> takesNamed(const QStringList &names)
{
    std::vector<TakeData> out;
    for (const QString &n : names) {
        TakeData d = sampleTake();
        d.name = n;
        out.push_back(std::move(d));
    }
    return out;
}

QStringList modelNames(const QAbstractItemModel &m)
{
    QStringList out;
    for (int r = 0; r < m.rowCount(); ++r)
        out << m.index(r, TakeListModel::NameColumn).data().toString();
    return out;
}

} // namespace

class TestTakeBatch : public QObject {
    Q_OBJECT
private slots:
    void projectSignalsABatchAroundThePerTakeSignals()
    {
        Project project;
        QStringList order;
        connect(&project, &Project::takesAboutToBeAdded, this, [&](int a, int b) {
            QVERIFY(project.isChangingTakesInBatch());
            order << QStringLiteral("batch+ %1-%2").arg(a).arg(b);
        });
        connect(&project, &Project::takeAdded, this, [&](int i) {
            // Each take is there when its signal comes, as with addTake().
            QCOMPARE(project.takeCount(), i + 1);
            order << QStringLiteral("take+ %1").arg(i);
        });
        connect(&project, &Project::takesAdded, this, [&](int a, int b) {
            QVERIFY(!project.isChangingTakesInBatch());
            order << QStringLiteral("batch+done %1-%2").arg(a).arg(b);
        });
        connect(&project, &Project::labelVocabularyChanged, this, [&] { order << QStringLiteral("labels"); });
        QSignalSpy modified(&project, &Project::modifiedChanged);
        project.addTakes(takesNamed({QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c")}));
        QCOMPARE(order, QStringList({QStringLiteral("batch+ 0-2"), QStringLiteral("take+ 0"), QStringLiteral("take+ 1"),
                                     QStringLiteral("take+ 2"), QStringLiteral("batch+done 0-2"), QStringLiteral("labels")}));
        QCOMPARE(modified.count(), 1);
        QVERIFY(project.isModified());
        QCOMPARE(project.take(2)->name(), QStringLiteral("c"));
        QCOMPARE(project.take(0)->frameCount(), sampleTake().take.motion.frameCount());
        // A second batch goes after the first.
        order.clear();
        project.addTakes(takesNamed({QStringLiteral("d")}));
        QCOMPARE(order.first(), QStringLiteral("batch+ 3-3"));
        project.addTakes({}); // nothing: no signal
        QCOMPARE(project.takeCount(), 4);

        QStringList removed;
        connect(&project, &Project::takesAboutToBeRemoved, this, [&](int a, int b) { removed << QStringLiteral("batch- %1-%2").arg(a).arg(b); });
        connect(&project, &Project::takeRemoved, this, [&](int i) {
            QCOMPARE(project.takeCount(), i); // from the end
            removed << QStringLiteral("take- %1").arg(i);
        });
        connect(&project, &Project::takesRemoved, this, [&](int a, int b) { removed << QStringLiteral("batch-done %1-%2").arg(a).arg(b); });
        project.clear();
        QCOMPARE(removed, QStringList({QStringLiteral("batch- 0-3"), QStringLiteral("take- 3"), QStringLiteral("take- 2"),
                                       QStringLiteral("take- 1"), QStringLiteral("take- 0"), QStringLiteral("batch-done 0-3")}));
        QCOMPARE(project.takeCount(), 0);
        QVERIFY(!project.isModified());
        removed.clear();
        project.clear(); // already empty: no batch
        QVERIFY(removed.isEmpty());
    }

    void takesModelResetsOnceForABatch()
    {
        Project project;
        TakeListModel model;
        model.setProject(&project);
        TakeFilterProxy proxy(&model);
        QSignalSpy aboutToReset(&model, &QAbstractItemModel::modelAboutToBeReset);
        QSignalSpy reset(&model, &QAbstractItemModel::modelReset);
        QSignalSpy inserted(&model, &QAbstractItemModel::rowsInserted);
        QSignalSpy removed(&model, &QAbstractItemModel::rowsRemoved);
        QSignalSpy summaries(&model, &TakeListModel::summariesChanged);
        const QStringList names{QStringLiteral("walk"), QStringLiteral("jump"), QStringLiteral("kick")};
        project.addTakes(takesNamed(names));
        QCOMPARE(aboutToReset.count(), 1);
        QCOMPARE(reset.count(), 1);
        QCOMPARE(inserted.count(), 0);
        QCOMPARE(summaries.count(), 1);
        QCOMPARE(modelNames(model).size(), 3);
        QVERIFY(modelNames(model).first().startsWith(QLatin1String("walk")));
        QCOMPARE(model.rowCount(), 3);
        for (int r = 0; r < 3; ++r) {
            QCOMPARE(model.summary(r).name, names[r]);
            QCOMPARE(model.document(r), project.take(r));
            QCOMPARE(model.index(r, TakeListModel::FramesColumn).data().toInt(), sampleTake().take.motion.frameCount());
        }
        QCOMPARE(proxy.rowCount(), 3);
        proxy.setFilterText(QStringLiteral("jump"));
        QCOMPARE(proxy.rowCount(), 1);
        proxy.setFilterText(QString());

        // The rows of a batch follow their documents like any other: a rename updates the row.
        QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
        project.take(1)->setName(QStringLiteral("hop"));
        QVERIFY(changed.count() >= 1);
        QCOMPARE(model.summary(1).name, QStringLiteral("hop"));

        // A single take is still a row insert, a single removal a row removal.
        reset.clear();
        project.addTake(takesNamed({QStringLiteral("spin")}).front());
        QCOMPARE(inserted.count(), 1);
        QCOMPARE(reset.count(), 0);
        QCOMPARE(model.rowCount(), 4);
        QCOMPARE(model.summary(3).name, QStringLiteral("spin"));
        project.removeTake(0);
        QCOMPARE(removed.count(), 1);
        QCOMPARE(model.rowCount(), 3);
        QCOMPARE(model.summary(0).name, QStringLiteral("hop"));
        QCOMPARE(proxy.rowCount(), 3);

        // Closing the project: one reset, no row removal per take.
        removed.clear();
        project.clear();
        QCOMPARE(reset.count(), 1);
        QCOMPARE(removed.count(), 0);
        QCOMPARE(model.rowCount(), 0);
        QCOMPARE(proxy.rowCount(), 0);
    }

    /**
     * Each kind of change of any take (not only the current one) comes through
     * Project::takeChanged() with its take, before the document's own signal, and the Takes
     * model's row, the modified state and the label vocabulary follow.
     */
    void everyChangeOfATakeReachesTheProjectAndItsRow()
    {
        Project project;
        TakeListModel model;
        model.setProject(&project);
        project.addTakes(takesNamed({QStringLiteral("walk"), QStringLiteral("jump"), QStringLiteral("kick")}));
        project.markSaved();
        MotionDocument *doc = project.take(1);
        QStringList order;
        connect(&project, &Project::takeChanged, this, [&](MotionDocument *take, TakeChange change) {
            order << QStringLiteral("project %1 %2").arg(project.indexOf(take)).arg(int(change));
        });
        connect(doc, &MotionDocument::cutsChanged, this, [&] { order << QStringLiteral("doc cuts"); });
        connect(doc, &MotionDocument::nameChanged, this, [&] { order << QStringLiteral("doc name"); });
        QSignalSpy rows(&model, &QAbstractItemModel::dataChanged);
        QSignalSpy modified(&project, &Project::modifiedChanged);
        QSignalSpy vocabulary(&project, &Project::labelVocabularyChanged);
        auto changedRows = [&] {
            QSet<int> out;
            for (const QList<QVariant> &args : std::as_const(rows))
                out << args.at(0).value<QModelIndex>().row();
            rows.clear();
            return out;
        };
        auto kinds = [&] {
            QList<int> out;
            for (const QString &o : std::as_const(order))
                if (o.startsWith(QLatin1String("project 1 ")))
                    out << o.section(QLatin1Char(' '), 2).toInt();
            return out;
        };

        // A rename (not undoable: it modifies the take by itself).
        doc->setName(QStringLiteral("hop"));
        QCOMPARE(order, QStringList({QStringLiteral("project 1 %1").arg(int(TakeChange::Name)), QStringLiteral("doc name"),
                                     QStringLiteral("project 1 %1").arg(int(TakeChange::Modified))}));
        QCOMPARE(changedRows(), QSet<int>{1});
        QCOMPARE(model.summary(1).name, QStringLiteral("hop"));
        QVERIFY(model.summary(1).modified);
        QCOMPARE(modified.count(), 1);
        // Saved: every take says so, the project is clean.
        order.clear();
        project.markSaved();
        QVERIFY(!project.isModified());
        QVERIFY(!model.summary(1).modified);
        QCOMPARE(modified.count(), 2);
        modified.clear();
        changedRows();

        // An edit: the cut, the undo stack, the first modification and the edit time, in one go.
        order.clear();
        const int clipsBefore = model.summary(1).clips;
        // A frame where a cut can go (not on or beside one the take has).
        auto insertCutNear = [](MotionDocument *take, int frame) {
            for (int f = frame; f < take->frameCount() - 1; ++f)
                if (take->insertCut(f).ok())
                    return true;
            return false;
        };
        const int frame = doc->frameCount() / 2;
        QVERIFY(insertCutNear(doc, frame));
        const QList<int> edit = kinds();
        for (TakeChange c : {TakeChange::Cuts, TakeChange::History, TakeChange::Modified, TakeChange::Edited})
            QVERIFY2(edit.contains(int(c)), qPrintable(order.join(QLatin1String(", "))));
        QVERIFY(order.indexOf(QStringLiteral("project 1 %1").arg(int(TakeChange::Cuts))) < order.indexOf(QStringLiteral("doc cuts")));
        QCOMPARE(changedRows(), QSet<int>{1});
        QCOMPARE(model.summary(1).clips, clipsBefore + 1);
        QVERIFY(model.summary(1).editedMs > 0);
        QCOMPARE(modified.count(), 1);
        QVERIFY(project.isModified());

        // A label: the vocabulary is announced, the row's labels follow.
        vocabulary.clear();
        order.clear();
        QVERIFY(doc->setClipLabel(0, QStringLiteral("Hopscotch")).ok());
        QVERIFY(kinds().contains(int(TakeChange::ClipLabel)));
        QVERIFY(vocabulary.count() >= 1);
        QVERIFY(project.labelVocabulary().contains(QStringLiteral("Hopscotch")));
        QVERIFY(changedRows().contains(1));
        QVERIFY(model.summary(1).labels.contains(QStringLiteral("Hopscotch")));

        // Undo back to the saved state: the project is clean again, the row shows it.
        order.clear();
        doc->undoStack()->undo();
        doc->undoStack()->undo();
        QVERIFY(kinds().contains(int(TakeChange::History)));
        QVERIFY(!project.isModified());
        QCOMPARE(modified.count(), 2);
        QCOMPARE(model.summary(1).clips, clipsBefore);
        QVERIFY(!model.summary(1).labels.contains(QStringLiteral("Hopscotch")));

        // Another take's change reaches the model's row of that take, and only that one.
        changedRows();
        QVERIFY(insertCutNear(project.take(2), frame));
        QCOMPARE(changedRows(), QSet<int>{2});
        QCOMPARE(model.summary(2).clips, clipsBefore + 1);

        // A removed take reports nothing any more; the others still do, at their new rows.
        project.removeTake(0);
        order.clear();
        QVERIFY(insertCutNear(project.take(1), frame / 2)); // was row 2
        QVERIFY(changedRows().contains(1));
        QCOMPARE(model.summary(1).clips, clipsBefore + 2);
        QVERIFY(order.first().startsWith(QLatin1String("project 1 ")));
    }

    void openingAProjectIsOneBatch()
    {
        Project project;
        project.addTakes(takesNamed({QStringLiteral("old")}));
        TakeListModel model;
        model.setProject(&project);
        QSignalSpy reset(&model, &QAbstractItemModel::modelReset);
        QSignalSpy inserted(&model, &QAbstractItemModel::rowsInserted);
        QSignalSpy removed(&model, &QAbstractItemModel::rowsRemoved);
        LoadedProject loaded;
        loaded.path = QStringLiteral("/tmp/library.mocapcut");
        loaded.data.takes = takesNamed({QStringLiteral("t1"), QStringLiteral("t2"), QStringLiteral("t3"), QStringLiteral("t4")});
        applyLoadedProject(project, std::move(loaded));
        QCOMPARE(reset.count(), 2); // the old takes go, the new ones come
        QCOMPARE(inserted.count(), 0);
        QCOMPARE(removed.count(), 0);
        QCOMPARE(model.rowCount(), 4);
        QCOMPARE(model.summary(3).name, QStringLiteral("t4"));
        QVERIFY(!project.isModified());
        QCOMPARE(project.path(), QStringLiteral("/tmp/library.mocapcut"));
    }
};

QTEST_MAIN(TestTakeBatch)
#include "tst_takebatch.moc"
