// SPDX-License-Identifier: GPL-3.0-or-later
#include "document/clippicker.h"
#include "document/project.h"
#include "documenttesthelpers.h"
#include "undoroundtrip.h"

#include <QSignalSpy>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

class TestDocument : public QObject {
    Q_OBJECT
private slots:
    void pickFromCuts_data()
    {
        QTest::addColumn<QList<int>>("frames");
        QTest::addColumn<int>("first");
        QTest::addColumn<int>("last");
        QTest::addColumn<int>("span");
        QTest::addColumn<QString>("label");
        QTest::newRow("inside first") << QList<int>{5} << 0 << 199 << 1 << "a";
        QTest::newRow("on a cut") << QList<int>{200} << 200 << 599 << 1 << "b";
        QTest::newRow("last frame") << QList<int>{999} << 600 << 999 << 1 << "c";
        QTest::newRow("two in one clip") << QList<int>{300, 598} << 200 << 599 << 1 << "b";
        QTest::newRow("spanning") << QList<int>{650, 150} << 0 << 999 << 3 << "";
        QTest::newRow("two clips") << QList<int>{199, 200} << 0 << 599 << 2 << "";
    }
    void pickFromCuts()
    {
        QFETCH(QList<int>, frames);
        QFETCH(int, first);
        QFETCH(int, last);
        QFETCH(int, span);
        QFETCH(QString, label);
        MotionDocument doc(syntheticTake(1000, {200, 600}));
        QVERIFY(doc.setClipLabel(0, QStringLiteral("a")).ok());
        QVERIFY(doc.setClipLabel(1, QStringLiteral("b")).ok());
        QVERIFY(doc.setClipLabel(2, QStringLiteral("c")).ok());
        const ClipPick p = ClipPicker::pick(doc, frames);
        QVERIFY2(p.ok(), qPrintable(p.reason));
        QCOMPARE(p.first, first);
        QCOMPARE(p.last, last);
        QCOMPARE(p.clipSpan, span);
        QCOMPARE(p.label, label);
        QVERIFY(!p.fromDetection);
        QCOMPARE(p.firstClip, doc.clipAt(first));
    }

    void pickRefusals()
    {
        MotionDocument doc(syntheticTake(1000, {200}));
        ClipPick p = ClipPicker::pick(doc, {});
        QVERIFY(!p.ok());
        QVERIFY(p.reason.contains(QStringLiteral("No frame")));
        p = ClipPicker::pick(doc, {10, 1000});
        QVERIFY(!p.ok());
        QVERIFY(p.reason.contains(QStringLiteral("Frame 1000 is outside")));
        p = ClipPicker::pick(doc, {-1});
        QVERIFY(!p.ok());
    }

    void pickByDetectionMatchesFullDetection()
    {
        TakeData d;
        LoadError error;
        QVERIFY(loadNewTake(dataPath(QStringLiteral("cmu/bvh/14_14.bvh")), d, error, false));
        MotionDocument doc(d);
        QCOMPARE(doc.cutCount(), 0);
        auto full = doc.runDetection(doc.detectionParams());
        QVERIFY(full && full->candidates.size() > 4);
        int exact = 0;
        int tested = 0;
        for (int frame = 300; frame < doc.frameCount() - 300; frame += 577) {
            const ClipPick p = ClipPicker::pick(doc, {frame});
            QVERIFY(p.ok());
            QVERIFY(p.fromDetection);
            QVERIFY(p.first <= frame && frame <= p.last);
            int left = 0, right = doc.frameCount();
            for (const Candidate &c : full->candidates) {
                if (c.frame <= frame)
                    left = c.frame;
                else if (right == doc.frameCount())
                    right = c.frame;
            }
            ++tested;
            exact += (p.first == left && p.last == right - 1) ? 1 : 0;
            QVERIFY2(std::abs(p.first - left) <= 15 && std::abs(p.last - (right - 1)) <= 15,
                     qPrintable(QStringLiteral("frame %1: picked [%2, %3], full [%4, %5]").arg(frame).arg(p.first).arg(p.last).arg(left).arg(right - 1)));
        }
        qInfo("%d of %d picks equal to full-take detection", exact, tested);
        QVERIFY(exact * 2 >= tested);
        // a selection across a candidate reports more than one clip
        const int c = full->candidates[2].frame;
        const ClipPick across = ClipPicker::pick(doc, {c - 5, c + 5});
        QVERIFY(across.ok());
        QVERIFY(across.clipSpan >= 2);
    }

    void adoptResetsAndClearsUndo()
    {
        MotionDocument doc(syntheticTake(1000, {200}));
        QVERIFY(doc.insertCut(300).ok());
        QSignalSpy about(&doc, &MotionDocument::aboutToReset);
        QSignalSpy reset(&doc, &MotionDocument::reset);
        QSignalSpy modified(&doc, &MotionDocument::modifiedChanged);
        doc.adopt(syntheticTake(50, {10, 20}));
        QCOMPARE(about.count(), 1);
        QCOMPARE(reset.count(), 1);
        QCOMPARE(doc.undoStack()->count(), 0);
        QCOMPARE(doc.frameCount(), 50);
        QCOMPARE(doc.cutCount(), 2);
        QVERIFY(!doc.isModified());
        QCOMPARE(modified.count(), 1);
    }

    void projectTracksTakesModifiedAndLabels()
    {
        Project project;
        QSignalSpy added(&project, &Project::takeAdded);
        QSignalSpy removed(&project, &Project::takeRemoved);
        QSignalSpy modified(&project, &Project::modifiedChanged);
        QSignalSpy vocabulary(&project, &Project::labelVocabularyChanged);
        QVERIFY(!project.isModified());
        project.addTake(syntheticTake(100, {50}));
        project.addTake(syntheticTake(200, {100}));
        QCOMPARE(added.count(), 2);
        QCOMPARE(added.at(1).at(0).toInt(), 1);
        QVERIFY(project.isModified());
        QCOMPARE(project.undoGroup()->stacks().size(), 2);
        project.markSaved();
        QVERIFY(!project.isModified());
        QCOMPARE(modified.count(), 2);

        vocabulary.clear();
        QVERIFY(project.take(1)->setClipLabel(0, QStringLiteral("walk")).ok());
        QVERIFY(project.take(0)->setClipLabel(1, QStringLiteral("Run")).ok());
        QVERIFY(project.take(0)->setClipLabel(0, QStringLiteral("walk")).ok());
        QVERIFY(vocabulary.count() >= 3);
        QVERIFY(project.isModified());
        QCOMPARE(project.labelVocabulary(), (QStringList{"Run", "walk"}));
        project.setExtraLabels({QStringLiteral("kick"), QStringLiteral("walk")});
        QCOMPARE(project.labelVocabulary(), (QStringList{"kick", "Run", "walk"}));

        // undoing back to clean makes the project clean again
        project.markSaved();
        MotionDocument &first = *project.take(0);
        QVERIFY(checkUndoRoundTrip(first, [&] { return first.insertCut(70); }).ok);
        QVERIFY(project.isModified());
        project.take(0)->undoStack()->undo();
        QVERIFY(!project.isModified());

        project.removeTake(0);
        QCOMPARE(removed.count(), 1);
        QCOMPARE(project.takeCount(), 1);
        QCOMPARE(project.take(0)->frameCount(), 200);
        QVERIFY(project.isModified());
        QCOMPARE(project.undoGroup()->stacks().size(), 1);
    }
};

QTEST_GUILESS_MAIN(TestDocument)
#include "tst_document.moc"
