// SPDX-License-Identifier: GPL-3.0-or-later
// The proposal record of a take (what a detector proposed before the user's edits) and the
// statistics of how it did once the take is curated: saved and reopened, untouched by cut and
// label edits and by undo, replaced by a new detection run, absent from older projects.
#include "documenttesthelpers.h"

#include "analysis/evaluation.h"
#include "analysis/proposaledits.h"
#include "library/curatedlibrary.h"
#include "document/project.h"
#include "library/proposalstats.h"
#include "io/projectformat.h"
#include "io/projectreader.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

/** 13_30 read as a new take, proposed by the change-point detector (as the editor adds it). */
TakeData changePointTake()
{
    TakeData d;
    LoadError error;
    DetectionParams params;
    params.method = QStringLiteral("changepoint");
    if (!loadNewTake(dataPath(QStringLiteral("cmu/bvh/13_30.bvh")), d, error, true, {}, params))
        qWarning("%s", qPrintable(error.toString()));
    return d;
}

/** The take curated from its ground truth (13_30.json), as `project import-truth` does. */
QString curateFromTruth(MotionDocument &doc)
{
    QString why;
    const std::optional<GroundTruth> gt = GroundTruth::readFile(dataPath(QStringLiteral("groundtruth/13_30.json")), &why);
    if (!gt)
        return why;
    CutList curated;
    if (const QString problem = curatedCutsFromTruth(*gt, doc.frameCount(), curated); !problem.isEmpty())
        return problem;
    return applyCuratedCuts(doc, curated);
}

} // namespace

class TestProposalStats : public QObject {
    Q_OBJECT

private slots:
    /** The protocol's counts on lists worked out by hand (120 fps: 0.5 s = 60 frames, 0.1 s = 12). */
    void countsFollowTheProtocol()
    {
        ProposalRecord p;
        p.method = QStringLiteral("changepoint");
        p.frameTime = 1.0 / 120.0;
        // 500: 5 frames from 505 (kept, not moved); 1300: 45 from 1345 (kept, moved);
        // 2000: 103 from 1897 (deleted); 2749 has nothing near it (inserted).
        p.cuts = {500, 1300, 2000};
        p.labels = {{0, 499, QStringLiteral("JumpJack"), 0.9}, {500, 1299, QStringLiteral("Twist"), 0.7},
                    {1300, 2999, QStringLiteral("Squat"), 0.5}};
        const std::vector<int> curated{505, 1345, 1897, 2749};
        const QStringList labels{QStringLiteral("JumpJack"), QStringLiteral("Twist"), QStringLiteral("ArmCircle"),
                                 QStringLiteral("ToeTouch"), QStringLiteral("Squat")};
        const ProposalEdits e = countProposalEdits(p, curated, labels, 3000);
        QCOMPARE(e.proposedCuts, 3);
        QCOMPARE(e.curatedCuts, 4);
        QCOMPARE(e.matched, 2);
        QCOMPARE(e.moved, 1);
        QCOMPARE(e.deleted, 1);
        QCOMPARE(e.inserted, 2); // 1897 (2000 is 103 frames away) and 2749
        QCOMPARE(e.edits(), 4);
        QCOMPARE(e.byHand(), 4);
        // JumpJack over 0-499: curated clip 0 (0-504) holds it all; Twist over 500-1299: clip 1
        // (505-1344) holds 795 of its 800 frames; Squat over 1300-2999: clip 2 (1345-1896) holds
        // the most (552) frames, and is ArmCircle.
        QCOMPARE(e.labelsProposed, 3);
        QCOMPARE(e.labelsAccepted, 2);

        // The same numbers as the evaluation code on the same lists.
        GroundTruth gt;
        gt.fps = 120;
        gt.cuts = curated;
        const MatchResult m = matchCuts(gt, p.cuts, 0.5);
        const EditCount edits = m.editsFromCandidates(kDefaultDragToleranceSeconds);
        QCOMPARE(e.edits(), edits.total());
        QCOMPARE(e.matched, m.counts.matched);
    }

    /** The record of a new take survives edits, undo, redo and save/reopen; a re-detection replaces it, its undo restores it. */
    void recordSurvivesEditsUndoAndSaving()
    {
        Project project;
        MotionDocument *doc = project.take(project.addTake(changePointTake()));
        QVERIFY(doc->frameCount() > 0);
        const ProposalRecord proposed = doc->proposal();
        QCOMPARE(proposed.method, QStringLiteral("changepoint"));
        QVERIFY(!proposed.cuts.empty());
        QCOMPARE(proposed.cuts, doc->cutList().cutFrames());
        QVERIFY(qAbs(proposed.frameTime - 1.0 / 120.0) < 1e-6); // the BVH says 0.008333

        // Curating by hand: every kind of edit, then undo all and redo all.
        QVERIFY(doc->moveCut(proposed.cuts[0], proposed.cuts[0] + 30).ok());
        QVERIFY(doc->removeCut(proposed.cuts[1]).ok());
        QVERIFY(doc->insertCut(100).ok());
        QVERIFY(doc->setClipLabel(0, QStringLiteral("TPose")).ok());
        QVERIFY(doc->confirmCuts({proposed.cuts[2]}).ok());
        QCOMPARE(doc->proposal(), proposed);
        while (doc->undoStack()->canUndo())
            doc->undoStack()->undo();
        QCOMPARE(doc->proposal(), proposed);
        while (doc->undoStack()->canRedo())
            doc->undoStack()->redo();
        QCOMPARE(doc->proposal(), proposed);
        QCOMPARE(curateFromTruth(*doc), QString());
        QCOMPARE(doc->proposal(), proposed);

        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("p.mocapcut"));
        QString why;
        QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        ProjectData reread;
        LoadError error;
        QVERIFY2(ProjectReader::readFile(path, reread, error), qPrintable(error.toString()));
        QCOMPARE(reread.takes.size(), size_t(1));
        QCOMPARE(reread.takes[0].proposal, proposed);
        LoadedProject loaded;
        QVERIFY(loadProject(path, loaded, error));
        QCOMPARE(loaded.data.takes[0].proposal, proposed);

        // The curated take is scored against what was proposed: 13_30's change points.
        const TakeProposalStats s = proposalStatsOf(reread.takes[0]);
        QVERIFY(s.curated);
        QCOMPARE(s.proposed, proposed.cuts);
        QCOMPARE(s.curatedCuts, (std::vector<int>{217, 805, 1417, 1933}));
        QCOMPARE(s.edits.curatedCuts, 4);
        QCOMPARE(s.edits.matched + s.edits.deleted, s.edits.proposedCuts);
        QCOMPARE(s.edits.matched + s.edits.inserted, s.edits.curatedCuts);

        // Asking the detector again (another sensitivity) replaces the record; undo brings it back.
        DetectionParams p = doc->detectionParams();
        p.param = 0.9;
        QVERIFY(doc->setDetectionParams(p, true).ok());
        QVERIFY(doc->proposal() != proposed);
        QCOMPARE(doc->proposal().method, QStringLiteral("changepoint"));
        doc->undoStack()->undo();
        QCOMPARE(doc->proposal(), proposed);

        // A slider drag is one entry: its undo gives the record before the drag; a drag back to
        // where it began leaves no entry and the record it began with.
        const int entries = doc->undoStack()->count();
        for (double param : {0.8, 0.2}) {
            p.param = param;
            QVERIFY(doc->setDetectionParams(p, true, 7).ok());
        }
        doc->finishParamsChange(7);
        QVERIFY(doc->proposal() != proposed);
        doc->undoStack()->undo();
        QCOMPARE(doc->proposal(), proposed);
        const double start = doc->detectionParams().param;
        for (double param : {0.8, start}) {
            p.param = param;
            QVERIFY(doc->setDetectionParams(p, true, 8).ok());
        }
        doc->finishParamsChange(8);
        QCOMPARE(doc->proposal(), proposed);
        QCOMPARE(doc->undoStack()->index(), entries - 1);
    }

    /** A library proposal records its candidates and labelled clips; undo gives back the record before. */
    void libraryProposalIsRecorded()
    {
        Project project;
        MotionDocument *doc = project.take(project.addTake(changePointTake()));
        const ProposalRecord before = doc->proposal();
        LibraryProposal proposal;
        proposal.cuts = {400, 900};
        proposal.clips = {{0, 399, QStringLiteral("JumpJack"), 0.9}, {400, 899, QString(), 0.0},
                          {900, doc->frameCount() - 1, QStringLiteral("Squat"), 0.6}};
        QVERIFY(applyLibraryProposal(*doc, proposal).ok());
        QCOMPARE(doc->proposal().method, QStringLiteral("library"));
        QCOMPARE(doc->proposal().cuts, (std::vector<int>{400, 900}));
        QCOMPARE(doc->proposal().labels.size(), size_t(2));
        QCOMPARE(doc->proposal().labels[1].label, QStringLiteral("Squat"));
        doc->undoStack()->undo();
        QCOMPARE(doc->proposal(), before);
    }

    /** A project saved before takes kept a record (format version 5 and 1) opens; its takes have no statistics. */
    void olderProjectHasNoRecord()
    {
        QTemporaryDir dir;
        const QString v5 = dir.filePath(QStringLiteral("v5.mocapcut"));
        const QJsonObject take{{QStringLiteral("name"), QStringLiteral("13_30")},
                               {QStringLiteral("source"), QJsonObject{{QStringLiteral("absolute"), dataPath(QStringLiteral("cmu/bvh/13_30.bvh"))},
                                                                      {QStringLiteral("frameCount"), 2466}}},
                               {QStringLiteral("cuts"), QJsonArray{QJsonObject{{QStringLiteral("frame"), 253}, {QStringLiteral("state"), QStringLiteral("confirmed")}}}},
                               {QStringLiteral("clips"), QJsonArray{QJsonObject{{QStringLiteral("label"), QStringLiteral("a")}},
                                                                    QJsonObject{{QStringLiteral("label"), QStringLiteral("b")}}}},
                               {QStringLiteral("rejected"), QJsonArray()},
                               {QStringLiteral("suggestions"), QJsonArray()}};
        QVERIFY(writeJsonFile(v5, QJsonObject{{QStringLiteral("format"), QStringLiteral("mocapcut-project")},
                                              {QStringLiteral("formatVersion"), 5},
                                              {QStringLiteral("takes"), QJsonArray{take}}}));
        for (const QString &path : {v5, dataPath(QStringLiteral("projects/v1_single_take.mocapcut"))}) {
            ProjectData data;
            LoadError error;
            QVERIFY2(ProjectReader::readFile(path, data, error), qPrintable(error.toString()));
            QCOMPARE(data.takes.size(), size_t(1));
            QVERIFY(!data.takes[0].proposal.isSet());
            const ProjectProposalStats stats = proposalStatsOf({&data.takes[0]});
            QVERIFY(stats.takes.empty());
            QCOMPARE(stats.takesWithoutRecord, 1);
            QCOMPARE(stats.curatedTakes, 0);
        }
        // Saved again it is the current version, still without a record, and reads back the same.
        Project project;
        LoadedProject loaded;
        LoadError error;
        QVERIFY(loadProject(v5, loaded, error));
        applyLoadedProject(project, std::move(loaded));
        QString why;
        QVERIFY2(saveProject(project, v5, &why), qPrintable(why));
        ProjectData again;
        QVERIFY(ProjectReader::readFile(v5, again, error));
        QCOMPARE(again.formatVersion, ProjectFormat::kCurrentVersion);
        QVERIFY(!again.takes[0].proposal.isSet());
    }

    /** A record that does not fit its take is refused with the field named. */
    void brokenRecordIsRefused()
    {
        QTemporaryDir dir;
        Project project;
        project.addTake(changePointTake());
        const QString path = dir.filePath(QStringLiteral("p.mocapcut"));
        QString why;
        QVERIFY(saveProject(project, path, &why));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        f.close();
        QJsonArray takes = root.value(QStringLiteral("takes")).toArray();
        QJsonObject take = takes[0].toObject();
        QJsonObject proposal = take.value(QStringLiteral("proposal")).toObject();
        proposal.insert(QStringLiteral("cuts"), QJsonArray{900, 400});
        take.insert(QStringLiteral("proposal"), proposal);
        takes[0] = take;
        root.insert(QStringLiteral("takes"), takes);
        QVERIFY(writeJsonFile(path, root));
        ProjectData data;
        LoadError error;
        QVERIFY(!ProjectReader::readFile(path, data, error));
        QVERIFY2(error.message.contains(QStringLiteral("takes[0].proposal.cuts[1]")), qPrintable(error.message));
    }
};

QTEST_GUILESS_MAIN(TestProposalStats)
#include "tst_proposalstats.moc"
