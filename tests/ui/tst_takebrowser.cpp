// SPDX-License-Identifier: GPL-3.0-or-later
// The Takes panel as a take browser, on CMU takes: the filter box hides and shows rows (the
// current take stays current), the progress line counts curated takes, columns sort (ties in
// project order), rows follow the project's add, remove and rename, and Take ▸ Next Take to
// Review walks the uncurated takes least confident first, among the takes the filter shows.
#include "library/curatedlibrary.h"
#include "document/project.h"
#include "project/projectio.h"
#include "library/takefilter.h"
#include "i18n/translationmanager.h"
#include "panels/takefilterproxy.h"
#include "panels/takelistmodel.h"
#include "panels/takespanel.h"
#include "panels/takesview.h"
#include "uitestutil.h"
#include "window/documentcontroller.h"
#include "window/mainwindow.h"
#include "window/mainwindowactions.h"
#include "window/preferences.h"

#include <QAction>
#include <QLabel>
#include <QMenu>
#include <QStatusBar>
#include <QLineEdit>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::uitest;

namespace {

/** A CMU take proposed by the change points; with confidence >= 0, a library proposal whose least sure label has it. */
TakeData proposedTake(const QString &name, double confidence)
{
    TakeData d;
    LoadError error;
    DetectionParams params;
    params.method = QStringLiteral("changepoint");
    if (!loadNewTake(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/") + name + QStringLiteral(".bvh"), d, error, true, {}, params))
        qFatal("%s", qPrintable(error.toString()));
    if (confidence >= 0.0) {
        d.proposal.method = QStringLiteral("library");
        d.proposal.labels = {{0, 300, QStringLiteral("Squat"), 0.95}, {301, 700, QStringLiteral("Jog"), confidence}};
    }
    return d;
}

/**
 * Confirms every cut and labels two clips: the take becomes curated (isCurated()); with one
 * candidate left unreviewed it is not.
 */
void curate(MotionDocument &doc)
{
    QVERIFY(doc.setClipLabel(0, QStringLiteral("JumpJack")).ok());
    QVERIFY(doc.setClipLabel(1, QStringLiteral("Twist")).ok());
    QList<int> frames;
    for (const Cut &c : doc.cutList().cuts())
        frames << c.frame;
    QVERIFY(frames.size() >= 2);
    QVERIFY(doc.confirmCuts(frames.mid(0, frames.size() - 1)).ok());
    QVERIFY(!isCurated(doc)); // the last candidate still waits for review
    QVERIFY(doc.confirmCuts({frames.last()}).ok());
    QVERIFY(isCurated(doc));
}

QStringList shownNames(const TakesView &view)
{
    QStringList names;
    const QAbstractItemModel *m = view.model();
    for (int r = 0; r < m->rowCount(); ++r)
        names << m->index(r, TakeListModel::NameColumn).data().toString();
    return names;
}

} // namespace

class TestTakeBrowser : public QObject {
    Q_OBJECT
    TranslationManager mTranslations;  // English plurals ("1 take", "3 takes")

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("MocapCutTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_takebrowser"));
        QSettings().clear();
        QVERIFY(mTranslations.setLanguage(QStringLiteral("en")));
    }

    void filterProgressAndSort()
    {
        Project project;
        project.addTake(proposedTake(QStringLiteral("13_29"), 0.7));  // 4593 frames
        project.addTake(proposedTake(QStringLiteral("13_30"), 0.2));  // 2466
        project.addTake(proposedTake(QStringLiteral("14_14"), -1.0));
        TakesPanel panel;
        panel.view()->setProject(&project);
        QCOMPARE(panel.progressText(), QStringLiteral("0 of 3 takes curated (0 %)"));
        curate(*project.take(1));
        QCOMPARE(panel.progressText(), QStringLiteral("1 of 3 takes curated (33 %)"));
        QTRY_COMPARE(panel.findChild<QLabel *>(QStringLiteral("takeProgress"))->text(), panel.progressText());
        {
            // Rounded: two of three are 67 %.
            Project three;
            three.addTake(proposedTake(QStringLiteral("13_29"), 0.7));
            three.addTake(proposedTake(QStringLiteral("13_30"), 0.2));
            three.addTake(proposedTake(QStringLiteral("14_14"), -1.0));
            TakesPanel progress;
            progress.view()->setProject(&three);
            curate(*three.take(0));
            curate(*three.take(1));
            QCOMPARE(progress.progressText(), QStringLiteral("2 of 3 takes curated (67 %)"));
        }
        QCOMPARE(project.take(1)->cutCount() > 1, true);
        const TakeListModel *model = panel.view()->takeModel();
        QCOMPARE(model->data(model->index(1, TakeListModel::StateColumn)).toString(), QStringLiteral("curated"));
        QCOMPARE(model->data(model->index(0, TakeListModel::StateColumn)).toString(), QStringLiteral("proposed"));
        QCOMPARE(model->data(model->index(0, TakeListModel::ConfidenceColumn)).toString(), QStringLiteral("70 %"));
        QCOMPARE(model->data(model->index(2, TakeListModel::ConfidenceColumn)).toString(), QStringLiteral("0 %"));
        // Curated: the review is done, its proposal's confidence (20 %) is no longer shown.
        QCOMPARE(model->data(model->index(1, TakeListModel::ConfidenceColumn)).toString(), QString());
        QVERIFY(!model->data(model->index(1, TakeListModel::EditedColumn)).toString().isEmpty());
        QVERIFY(model->data(model->index(0, TakeListModel::EditedColumn)).toString().isEmpty());

        // The filter box: every word must match.
        panel.view()->setCurrentDocument(project.take(1));
        QTest::keyClicks(panel.filterEdit(), QStringLiteral("uncurated"));
        QCOMPARE(shownNames(*panel.view()), (QStringList{QStringLiteral("13_29"), QStringLiteral("14_14")}));
        QCOMPARE(panel.progressText(), QStringLiteral("1 of 3 takes curated (33 %) \u00b7 2 shown"));
        QVERIFY(!panel.view()->currentIndex().isValid());  // 13_30 is hidden, not replaced
        panel.filterEdit()->setText(QStringLiteral("twist"));
        QCOMPARE(shownNames(*panel.view()), QStringList{QStringLiteral("13_30 *")});
        panel.filterEdit()->clear();
        QCOMPARE(shownNames(*panel.view()).size(), 3);
        // The current take is selected again once the filter shows it.
        QCOMPARE(panel.view()->currentIndex().row(), 1);

        // Sorting: frames ascending puts 13_30 (2466 frames) before 13_29 (4593).
        panel.view()->sortByColumn(TakeListModel::FramesColumn, Qt::AscendingOrder);
        QStringList byFrames = shownNames(*panel.view());
        QVERIFY2(byFrames.indexOf(QStringLiteral("13_30 *")) < byFrames.indexOf(QStringLiteral("13_29")), qPrintable(byFrames.join(',')));
        panel.view()->sortByColumn(TakeListModel::ConfidenceColumn, Qt::AscendingOrder);
        // The curated 13_30 shows no confidence and sorts as such (its hidden 20 % would put it
        // between 14_14's 0 % (nothing labelled) and 13_29's 70 %).
        QCOMPARE(shownNames(*panel.view()), (QStringList{QStringLiteral("13_30 *"), QStringLiteral("14_14"), QStringLiteral("13_29")}));
        panel.view()->sortByColumn(TakeListModel::StateColumn, Qt::DescendingOrder);
        QCOMPARE(shownNames(*panel.view()).first(), QStringLiteral("13_30 *"));  // curated last ascending, first descending

        // Rows follow renames (a rename is an unsaved change: the star), additions and removals, also while filtered and sorted.
        panel.filterEdit()->setText(QStringLiteral("walk"));
        QCOMPARE(shownNames(*panel.view()), QStringList{});
        project.take(2)->setName(QStringLiteral("walk-14_14"));
        QCOMPARE(shownNames(*panel.view()), QStringList{QStringLiteral("walk-14_14 *")});
        project.addTake(proposedTake(QStringLiteral("14_20"), 0.5));
        project.take(3)->setName(QStringLiteral("walk-14_20"));
        QCOMPARE(shownNames(*panel.view()).size(), 2);
        project.removeTake(2);
        QCOMPARE(shownNames(*panel.view()), QStringList{QStringLiteral("walk-14_20 *")});
        QCOMPARE(panel.progressText(), QStringLiteral("1 of 3 takes curated (33 %) \u00b7 1 shown"));
    }

    /**
     * A curated take whose file went missing (a disk not mounted, a folder moved) is still the
     * user's work: the progress and the "curated" filter count it, its State says it is missing,
     * and the review queue skips it (it cannot be reviewed). `project show` takes its
     * "curation" from the same curationStateOf().
     */
    void curatedTakeWithMissingSourceStaysCurated()
    {
        QTemporaryDir dir;
        const QString source = dir.filePath(QStringLiteral("13_30.bvh"));
        QVERIFY(QFile::copy(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/13_30.bvh"), source));
        TakeData copied;
        LoadError error;
        DetectionParams params;
        params.method = QStringLiteral("changepoint");
        QVERIFY2(loadNewTake(source, copied, error, true, {}, params), qPrintable(error.toString()));
        Project project;
        project.addTake(std::move(copied));
        project.addTake(proposedTake(QStringLiteral("14_14"), 0.4));
        curate(*project.take(0));
        const QString path = dir.filePath(QStringLiteral("p.mocapcut"));
        QString why;
        QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        QVERIFY(QFile::remove(source));

        LoadedProject loaded;
        QVERIFY2(loadProject(path, loaded, error), qPrintable(error.toString()));
        QCOMPARE(loaded.data.takes[0].source.state, SourceState::Missing);
        Project reopened;
        applyLoadedProject(reopened, std::move(loaded));
        TakesPanel panel;
        panel.view()->setProject(&reopened);
        QCOMPARE(panel.progressText(), QStringLiteral("1 of 2 takes curated (50 %)"));
        const TakeListModel *model = panel.view()->takeModel();
        QCOMPARE(model->data(model->index(0, TakeListModel::StateColumn)).toString(), QStringLiteral("missing"));
        panel.filterEdit()->setText(QStringLiteral("curated"));
        QCOMPARE(shownNames(*panel.view()), QStringList{QStringLiteral("13_30")});
        panel.filterEdit()->setText(QStringLiteral("uncurated"));
        QCOMPARE(shownNames(*panel.view()), QStringList{QStringLiteral("14_14")});
        const auto take = [model](int i) -> const TakeSummary & { return model->summary(i); };
        QCOMPARE(nextTakeToReview(take, {0, 1}, -1), 1);
    }

    /**
     * "Equal values stay in project order" in both directions: reversing a sort reverses the
     * values, not the takes that share one (sorted by State descending, a library's hundreds of
     * "proposed" takes came last-added first).
     */
    void tiesStayInProjectOrderBothWays()
    {
        Project project;
        const QStringList names{QStringLiteral("13_29"), QStringLiteral("13_30"), QStringLiteral("14_14"), QStringLiteral("14_20")};
        for (const QString &n : names)
            project.addTake(proposedTake(n, -1.0));
        curate(*project.take(2));
        TakesPanel panel;
        panel.view()->setProject(&project);
        const QString curated = QStringLiteral("14_14 *");
        const QStringList proposed{QStringLiteral("13_29"), QStringLiteral("13_30"), QStringLiteral("14_20")};
        panel.view()->sortByColumn(TakeListModel::StateColumn, Qt::AscendingOrder);
        QCOMPARE(shownNames(*panel.view()), proposed + QStringList{curated});
        panel.view()->sortByColumn(TakeListModel::StateColumn, Qt::DescendingOrder);
        QCOMPARE(shownNames(*panel.view()), QStringList{curated} + proposed);
        // A row that changes is put back among its equals in project order too.
        QVERIFY(project.take(1)->setClipLabel(0, QStringLiteral("Jog")).ok());
        QCOMPARE(shownNames(*panel.view()), (QStringList{curated, QStringLiteral("13_29"), QStringLiteral("13_30 *"), QStringLiteral("14_20")}));
        panel.view()->sortByColumn(TakeListModel::ConfidenceColumn, Qt::DescendingOrder); // every uncurated take 0 %, the curated one none
        QCOMPARE(shownNames(*panel.view()), (QStringList{QStringLiteral("13_29"), QStringLiteral("13_30 *"), QStringLiteral("14_20"), curated}));
    }

    void nextTakeToReviewInTheWindow()
    {
        Preferences::instance().setLearnFromProject(false);  // no re-proposal from a worker thread while the test runs
        MainWindow w;
        w.documents()->setInteractive(false);
        Project *p = w.documents()->project();
        p->addTake(proposedTake(QStringLiteral("13_29"), 0.7));
        p->addTake(proposedTake(QStringLiteral("13_30"), 0.2));
        p->addTake(proposedTake(QStringLiteral("14_14"), 0.9));
        p->addTake(proposedTake(QStringLiteral("14_20"), 0.2));
        curate(*p->take(3));
        QAction *next = w.actions()->nextTakeToReview;
        QCOMPARE(next->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
        QVERIFY(w.findChild<QMenu *>(QStringLiteral("takeMenu"))->actions().contains(next));
        // 13_30 (20 %), 13_29 (70 %), 14_14 (90 %); 14_20 is curated.
        QStringList visited;
        for (int i = 0; i < 4; ++i) {
            next->trigger();
            QVERIFY(w.documents()->currentDocument());
            visited << w.documents()->currentDocument()->name();
            QCOMPARE(w.takesView()->currentIndex().data().toString().remove(QStringLiteral(" *")), visited.last());
        }
        QCOMPARE(visited, (QStringList{QStringLiteral("13_30"), QStringLiteral("13_29"), QStringLiteral("14_14"), QStringLiteral("13_30")}));
        // Among what the filter shows.
        w.takesPanel()->filterEdit()->setText(QStringLiteral("14_"));
        next->trigger();
        QCOMPARE(w.documents()->currentDocument()->name(), QStringLiteral("14_14"));
        next->trigger();  // the only one left is current
        QCOMPARE(w.documents()->currentDocument()->name(), QStringLiteral("14_14"));
        QVERIFY(w.statusBar()->currentMessage().contains(QStringLiteral("filter")));
    }

    /** In Chinese the State column and the filter use the Chinese words (the English ones still filter). */
    void chineseStateWords()
    {
        QVERIFY(mTranslations.setLanguage(QStringLiteral("zh_CN")));
        Project project;
        project.addTake(proposedTake(QStringLiteral("13_29"), 0.7));
        project.addTake(proposedTake(QStringLiteral("13_30"), 0.2));
        curate(*project.take(1));
        TakesPanel panel;
        panel.view()->setProject(&project);
        const QString curated = TakeFilter::stateName(TakeFilter::State::Curated);
        QVERIFY2(curated != QStringLiteral("curated"), qPrintable(curated));
        QCOMPARE(panel.view()->takeModel()->data(panel.view()->takeModel()->index(1, TakeListModel::StateColumn)).toString(), curated);
        panel.filterEdit()->setText(curated);
        QCOMPARE(shownNames(*panel.view()), QStringList{QStringLiteral("13_30 *")});
        panel.filterEdit()->setText(QStringLiteral("proposed"));
        QCOMPARE(shownNames(*panel.view()), QStringList{QStringLiteral("13_29")});
        QVERIFY2(panel.progressText().startsWith(QStringLiteral("2 个运动序列中已整理 1 个")), qPrintable(panel.progressText()));
        QVERIFY(mTranslations.setLanguage(QStringLiteral("en")));
    }
};

QTEST_MAIN(TestTakeBrowser)
#include "tst_takebrowser.moc"
