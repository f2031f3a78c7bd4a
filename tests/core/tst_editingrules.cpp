// SPDX-License-Identifier: GPL-3.0-or-later
// What the user decided stays decided: rejected candidates, confirmed cuts and labels
// survive re-detection; parameter gestures, marking while watching and the project lock.
#include "analysis/detector.h"
#include "project/autosavemanager.h"
#include "document/project.h"
#include "document/reviewsession.h"
#include "project/projectio.h"
#include "project/projectlock.h"
#include "documenttesthelpers.h"
#include "undoroundtrip.h"
#include "io/projectformat.h"
#include "io/projectreader.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QRegularExpression>
#include <QSysInfo>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <cmath>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

std::shared_ptr<const DetectionOutput> outputWith(const std::vector<int> &frames)
{
    auto out = std::make_shared<DetectionOutput>();
    for (int f : frames) {
        Candidate c;
        c.frame = f;
        c.kind = Candidate::Kind::Score;
        c.detector = QStringLiteral("changepoint");
        c.ratio = 2.0f;
        out->candidates.push_back(c);
    }
    return out;
}

std::vector<int> candidateFrames(const MotionDocument &doc)
{
    std::vector<int> out;
    for (const Cut &c : doc.cutList().cuts())
        if (!c.isConfirmed())
            out.push_back(c.frame);
    return out;
}

} // namespace

class TestEditingRules : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QVERIFY(mRecovery.isValid());
        AutosaveManager::setRecoveryDirectory(mRecovery.path());
    }

    // --- rejected candidates ---------------------------------------------------

    void deletedCandidateIsNotProposedAgain()
    {
        MotionDocument doc(syntheticTake(3000));
        QVERIFY(doc.applyDetection(outputWith({600, 1200, 2400})).ok());
        QCOMPARE(candidateFrames(doc), (std::vector<int>{600, 1200, 2400}));
        QVERIFY(checkUndoRoundTrip(doc, [&] { return doc.removeCut(1200); }).ok);
        QCOMPARE(doc.rejectedFrames(), std::vector<int>{1200});
        // The same detection again, and one that moved the candidate by 10 frames (< 0.2 s): neither brings it back.
        QVERIFY(doc.applyDetection(outputWith({600, 1200, 2400})).ok());
        QCOMPARE(candidateFrames(doc), (std::vector<int>{600, 2400}));
        QVERIFY(doc.applyDetection(outputWith({600, 1210, 2400})).ok());
        QCOMPARE(candidateFrames(doc), (std::vector<int>{600, 2400}));
        // Farther away than the tolerance is a different change.
        QVERIFY(doc.applyDetection(outputWith({600, 1200 + doc.rejectToleranceFrames() + 1, 2400})).ok());
        QCOMPARE(candidateFrames(doc).size(), size_t(3));
        // Undo back, through the detections, to before the delete: no rejection, the candidate is back.
        while (doc.undoStack()->index() > 1)
            doc.undoStack()->undo();
        QVERIFY(doc.rejectedFrames().empty());
        QCOMPARE(candidateFrames(doc), (std::vector<int>{600, 1200, 2400}));
    }

    void removingAConfirmedCutRejectsNothing()
    {
        MotionDocument doc(syntheticTake(3000, {900}));
        QVERIFY(doc.removeCut(900).ok());
        QVERIFY(doc.rejectedFrames().empty());
    }

    void draggingACandidateAwayRejectsItsFrame()
    {
        MotionDocument doc(syntheticTake(3000));
        QVERIFY(doc.applyDetection(outputWith({600, 1200, 2400})).ok());
        // The whole drag is one undo entry, its rejection included.
        QVERIFY(checkUndoRoundTrip(doc, [&] {
                    const int drag = doc.newDragId();
                    if (const EditResult first = doc.moveCut(1200, 1300, drag); !first.ok())
                        return first;
                    const EditResult last = doc.moveCut(1300, 1500, drag);
                    doc.finishDrag(drag);
                    return last;
                }).ok);
        QCOMPARE(doc.rejectedFrames(), std::vector<int>{1200});
        QVERIFY(doc.applyDetection(outputWith({600, 1200, 2400})).ok());
        QCOMPARE(candidateFrames(doc), (std::vector<int>{600, 2400}));
        QVERIFY(doc.cut(doc.indexOfCut(1500)).isConfirmed());

        // A drag that comes back to where it began rejects nothing and leaves no entry.
        MotionDocument back(syntheticTake(3000));
        QVERIFY(back.applyDetection(outputWith({600})).ok());
        const int d2 = back.newDragId();
        QVERIFY(back.moveCut(600, 700, d2).ok());
        QVERIFY(back.moveCut(700, 600, d2).ok());
        back.finishDrag(d2);
        QVERIFY(back.rejectedFrames().empty());
        QCOMPARE(back.undoStack()->count(), 1);
        QVERIFY(!back.cut(0).isConfirmed());
        // Escape during a drag: nothing rejected either.
        const int d3 = back.newDragId();
        QVERIFY(back.moveCut(600, 650, d3).ok());
        back.cancelDrag(d3);
        QVERIFY(back.rejectedFrames().empty());
    }

    void restoreBringsTheCandidateBack()
    {
        MotionDocument doc(syntheticTake(3000));
        QVERIFY(doc.applyDetection(outputWith({600, 1200})).ok());
        QVERIFY(doc.removeCut(600).ok());
        QVERIFY(!doc.restoreCandidate(700).ok()); // not rejected
        QVERIFY(checkUndoRoundTrip(doc, [&] { return doc.restoreCandidate(600); }).ok);
        QVERIFY(doc.rejectedFrames().empty());
        QCOMPARE(candidateFrames(doc), (std::vector<int>{600, 1200}));
        QCOMPARE(doc.cut(0).evidence.detector, QStringLiteral("changepoint")); // the last detection's evidence
        // A restored frame is proposed by the next detection again.
        QVERIFY(doc.applyDetection(outputWith({600, 1200})).ok());
        QCOMPARE(candidateFrames(doc), (std::vector<int>{600, 1200}));
    }

    void rejectedFramesRoundTripThroughTheProjectFile()
    {
        ProjectFileFixture file(QStringLiteral("rejected.mocapcut"));
        MotionDocument *doc = file.doc;
        QVERIFY(doc->applyDetection(outputWith({600, 1200, 2400})).ok());
        QVERIFY(doc->removeCut(600).ok());
        QVERIFY(doc->removeCut(2400).ok());
        QString why;
        QVERIFY2(saveProject(file.project, file.path, &why), qPrintable(why));
        QFile f(file.path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(root.value(QStringLiteral("formatVersion")).toInt(), ProjectFormat::kCurrentVersion);
        QCOMPARE(root.value(QStringLiteral("takes")).toArray().at(0).toObject().value(QStringLiteral("rejected")).toArray(),
                 (QJsonArray{600, 2400}));
        ProjectData data;
        LoadError error;
        QVERIFY2(ProjectReader::readFile(file.path, data, error), qPrintable(error.toString()));
        QCOMPARE(data.takes.at(0).cuts.rejectedFrames(), (std::vector<int>{600, 2400}));
        QCOMPARE(data.takes.at(0).cuts.cutFrames(), doc->cutList().cutFrames());
    }

    void version2ProjectsMigrateWithoutRejections()
    {
        QJsonObject take{{"name", "t"},
                         {"source", QJsonObject{{"relative", "t.bvh"}, {"absolute", ""}, {"sha256", ""}, {"frameCount", 1000}}},
                         {"boneMap", QJsonValue::Null},
                         {"cuts", QJsonArray{QJsonObject{{"frame", 300}, {"state", "confirmed"}}}},
                         {"clips", QJsonArray{QJsonObject{{"label", "walk"}, {"excluded", false}},
                                              QJsonObject{{"label", ""}, {"excluded", false}}}}};
        QJsonObject root{{"format", "mocapcut-project"}, {"formatVersion", 2}, {"generator", "MocapCut 0.1.0"},
                         {"labels", QJsonArray()}, {"takes", QJsonArray{take}}};
        QString why;
        QVERIFY2(ProjectFormat::migrate(root, 2, &why), qPrintable(why));
        QCOMPARE(root.value(QStringLiteral("formatVersion")).toInt(), ProjectFormat::kCurrentVersion);
        QCOMPARE(root.value(QStringLiteral("takes")).toArray().at(0).toObject().value(QStringLiteral("rejected")).toArray(),
                 QJsonArray());
        QTemporaryDir tmp;
        const QString file = tmp.filePath(QStringLiteral("v2.mocapcut"));
        root.insert(QStringLiteral("formatVersion"), 2);
        root.insert(QStringLiteral("takes"), QJsonArray{take});
        QVERIFY(testing::writeJsonFile(file, root));
        ProjectData data;
        LoadError error;
        QVERIFY2(ProjectReader::readFile(file, data, error), qPrintable(error.toString()));
        QCOMPARE(data.formatVersion, 2);
        QVERIFY(data.takes.at(0).cuts.rejectedFrames().empty());
        QCOMPARE(data.takes.at(0).cuts.clip(0).label, QStringLiteral("walk"));

        // A rejected frame outside the take is refused with its position.
        QJsonObject v3 = root;
        take.insert(QStringLiteral("rejected"), QJsonArray{5000});
        v3.insert(QStringLiteral("formatVersion"), 3);
        v3.insert(QStringLiteral("takes"), QJsonArray{take});
        QFile g(tmp.filePath(QStringLiteral("bad.mocapcut")));
        QVERIFY(g.open(QIODevice::WriteOnly));
        g.write(QJsonDocument(v3).toJson());
        g.close();
        QVERIFY(!ProjectReader::readFile(g.fileName(), data, error));
        QVERIFY2(error.message.contains(QStringLiteral("takes[0].rejected[0]")), qPrintable(error.toString()));
    }

    // --- a moved cut keeps the minimum clip on both sides ---------------------------

    /**
     * A move stops the detector's minimum clip (the distance re-detection keeps from a confirmed
     * cut) short of a neighbour, not one frame short: the cut at 667 moved towards the one at 821
     * may go to 821 - minimum and no further, whoever asks (a drag clamps with clampMoveTarget(),
     * moveCut() refuses the rest), so no clip of a frame is left.
     */
    void aMovedCutKeepsTheMinimumClipOnBothSides()
    {
        MotionDocument doc(syntheticTake(3000, {400, 667, 821}));
        const int minClip = doc.minClipFrames();
        QCOMPARE(minClip, int(std::lround(minClipSeconds(doc.detectionParams()) / doc.frameTime())));
        QCOMPARE(minClip, 60); // the swing rule's 0.5 s at 120 fps
        const int i = doc.indexOfCut(667);
        QCOMPARE(doc.clampMoveTarget(i, 900), 821 - minClip);
        QCOMPARE(doc.clampMoveTarget(i, 820), 821 - minClip);
        QCOMPARE(doc.clampMoveTarget(i, 300), 400 + minClip);
        QCOMPARE(doc.clampMoveTarget(i, 700), 700); // room enough: where asked
        // One frame closer is refused, with where the cut may go, and leaves no undo entry.
        const EditResult tooClose = doc.moveCut(667, 821 - minClip + 1);
        QVERIFY(!tooClose.ok());
        QVERIFY2(tooClose.reason.contains(QStringLiteral("frame %1").arg(821 - minClip)), qPrintable(tooClose.reason));
        QVERIFY2(tooClose.reason.contains(QStringLiteral("at least %1 frame").arg(minClip)), qPrintable(tooClose.reason));
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(doc.moveCut(667, doc.clampMoveTarget(i, 900)).ok());
        QCOMPARE(doc.clip(i + 1).frameCount(), minClip);
        // The take's ends count as neighbours.
        QCOMPARE(doc.clampMoveTarget(0, 1), minClip);
        QCOMPARE(doc.clampMoveTarget(2, 2999), 3000 - minClip);
        QVERIFY(!doc.moveCut(821, 2999).ok());
        QVERIFY(doc.moveCut(821, 3000 - minClip).ok());
        // A parameter of the detection that sets the minimum sets it for moves too.
        DetectionParams p = doc.detectionParams();
        p.minGapSeconds = 1.0;
        QVERIFY(doc.setDetectionParams(p, false).ok());
        QCOMPARE(doc.minClipFrames(), 120);
        QCOMPARE(doc.clampMoveTarget(0, 1), 120);
        // A cut already closer than that to a neighbour (here: the end) may stay and move away, not come closer.
        QCOMPARE(doc.clampMoveTarget(2, 2999), 3000 - minClip);
        QVERIFY(doc.moveCut(3000 - minClip, 3000 - 130).ok());
        QVERIFY(!doc.moveCut(3000 - 130, 3000 - 110).ok());
        QCOMPARE(doc.cut(2).frame, 3000 - 130);
        // Inserting is not held to the minimum: a cut goes wherever a frame is free.
        QVERIFY(doc.insertCut(405).ok());
        QCOMPARE(doc.clip(1).frameCount(), 5);

        CutList tight = CutList::fromCuts(100, {});
        for (int f : {20, 25, 60}) {
            Cut c;
            c.frame = f;
            c.state = CutState::Confirmed;
            tight.insert(c);
        }
        QCOMPARE(tight.clampMoveTarget(1, 21, 10), 25);
        QCOMPARE(tight.clampMoveTarget(1, 40, 10), 40);
        QCOMPARE(tight.clampMoveTarget(1, 59, 10), 50);
        QCOMPARE(tight.clampMoveTarget(1, 59, 1), 59); // 1: anywhere between the neighbours
    }

    /**
     * The review's arrow keys nudge a cut by the same rule: towards a neighbour 70 frames away
     * (minimum 60) a nudge of 10 stops at the minimum, the next one is refused with the reason,
     * one away still moves; all of it one undo entry.
     */
    void aNudgedCutKeepsTheMinimumClip()
    {
        MotionDocument doc(syntheticTake(3000, {1000, 1070}, CutState::Candidate));
        QCOMPARE(doc.minClipFrames(), 60);
        ReviewSession review(&doc);
        QCOMPARE(review.count(), 2);
        const int item = review.current();
        QCOMPARE(review.item(item).frame, 1000);
        QVERIFY(review.nudge(5).ok());
        QCOMPARE(doc.cut(0).frame, 1005);
        QVERIFY(review.nudge(10).ok()); // Shift+Right: as far as the minimum allows
        QCOMPARE(doc.cut(0).frame, 1010);
        QCOMPARE(review.item(item).frame, 1010);
        QCOMPARE(review.outcome(item), ReviewOutcome::Moved);
        const EditResult refused = review.nudge(1);
        QVERIFY(!refused.ok());
        QVERIFY2(refused.reason.contains(QStringLiteral("cut at frame 1010 cannot move")), qPrintable(refused.reason));
        QCOMPARE(doc.cut(0).frame, 1010);
        QCOMPARE(review.item(item).frame, 1010);
        QVERIFY(review.nudge(-1).ok());
        QCOMPARE(doc.cut(0).frame, 1009);
        QCOMPARE(doc.undoStack()->count(), 1);
        doc.undoStack()->undo();
        QCOMPARE(doc.cut(0).frame, 1000);
    }

    // --- confirmed cuts and labels survive detection ------------------------------

    void noCandidateWithinTheMinimumClipOfAConfirmedCut()
    {
        MotionDocument doc(syntheticTake(3000, {1000}));
        DetectionParams p = doc.detectionParams();
        p.method = QStringLiteral("changepoint");
        QVERIFY(doc.setDetectionParams(p, false).ok());
        const int minClip = int(std::lround(minClipSeconds(p) / doc.frameTime()));
        QCOMPARE(minClip, 180); // 1.5 s at 120 fps
        QVERIFY(doc.applyDetection(outputWith({24 + 1000, 1000 - 179, 1000 + 180, 2000})).ok());
        QCOMPARE(candidateFrames(doc), (std::vector<int>{1180, 2000}));
    }

    void aLabelGoesToThePieceHoldingMostOfTheClip()
    {
        MotionDocument doc(syntheticTake(3000, {1000}));
        QVERIFY(doc.setClipLabel(1, QStringLiteral("kick")).ok());
        QVERIFY(checkUndoRoundTrip(doc, [&] { return doc.applyDetection(outputWith({1500, 2500})); }).ok);
        QCOMPARE(doc.clipCount(), 4);
        QCOMPARE(doc.clip(1).label, QString());
        QCOMPARE(doc.clip(2).label, QStringLiteral("kick")); // 1500..2499: 1000 of its 2000 frames
        QCOMPARE(doc.clip(3).label, QString());
    }

    // --- a parameter gesture is one undo entry --------------------------------------

    void aParameterGestureIsOneEntry()
    {
        MotionDocument doc(syntheticTake(3000));
        const DetectionParams start = doc.detectionParams();
        const int gesture = doc.newDragId();
        QVERIFY(checkUndoRoundTrip(doc, [&] {
                    EditResult r;
                    for (double v : {0.55, 0.60, 0.65}) {
                        DetectionParams p = start;
                        p.param = v;
                        if (r = doc.setDetectionParams(p, false, gesture); !r.ok())
                            break;
                    }
                    doc.finishParamsChange(gesture);
                    return r;
                }).ok);
        QCOMPARE(doc.detectionParams().param, 0.65);
        // The next gesture is its own entry, even with the same id after the end.
        DetectionParams p = start;
        p.param = 0.7;
        QVERIFY(checkUndoRoundTrip(doc, [&] { return doc.setDetectionParams(p, false, gesture); }).ok);
        QCOMPARE(doc.undoStack()->count(), 2);
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QCOMPARE(doc.detectionParams(), start);
        doc.undoStack()->redo();
        QCOMPARE(doc.detectionParams().param, 0.65);
        // A gesture that ends where it began leaves no entry.
        const int g2 = doc.newDragId();
        DetectionParams q = doc.detectionParams();
        q.param = 0.3;
        QVERIFY(doc.setDetectionParams(q, false, g2).ok());
        q.param = 0.65;
        QVERIFY(doc.setDetectionParams(q, false, g2).ok());
        doc.finishParamsChange(g2);
        QCOMPARE(doc.undoStack()->index(), 1);
    }

    // --- marking while watching -------------------------------------------------------

    void markWhileWatchingSubtractsTheReactionTime()
    {
        MotionDocument doc(syntheticTake(3000));
        int at = -1;
        QVERIFY(checkUndoRoundTrip(doc, [&] { return doc.markCutWhileWatching(1000, 0.25, false, &at); }).ok);
        QCOMPARE(at, 970); // 0.25 s at 120 fps
        QVERIFY(doc.cut(doc.indexOfCut(970)).isConfirmed());
        // Twice at the same moment: refused, no second entry.
        QVERIFY(!doc.markCutWhileWatching(1000, 0.25, false).ok());
        QCOMPARE(doc.undoStack()->count(), 1);
        // Near the start: clamped into the take.
        QVERIFY(doc.markCutWhileWatching(10, 0.25, false, &at).ok());
        QCOMPARE(at, 1);
    }

    void markWhileWatchingSnapsToAMotionChange()
    {
        MotionDocument doc(syntheticTake(3000));
        QVERIFY(doc.applyDetection(outputWith({930, 2000})).ok());
        const int before = doc.cutCount();
        int at = -1;
        // 970 is 40 frames (0.33 s) from the candidate at 930: it is confirmed, no new cut.
        QVERIFY(checkUndoRoundTrip(doc, [&] { return doc.markCutWhileWatching(1000, 0.25, true, &at); }).ok);
        QCOMPARE(at, 930);
        QCOMPARE(doc.cutCount(), before);
        QVERIFY(doc.cut(doc.indexOfCut(930)).isConfirmed());
        // Nothing within 0.5 s: the cut goes where the user reacted.
        QVERIFY(doc.markCutWhileWatching(1600, 0.25, true, &at).ok());
        QCOMPARE(at, 1570);
        // Snap off: no snapping even next to a candidate.
        QVERIFY(doc.markCutWhileWatching(2040, 0.25, false, &at).ok());
        QCOMPARE(at, 2010);
    }

    // --- recovery ------------------------------------------------------------------

    void recoveredTakesAreModified()
    {
        RecoveryInfo info;
        {
            Project project;
            project.addTake(syntheticTake(300, {100}));
            AutosaveManager autosave(&project);
            QVERIFY(autosave.saveNow());
            info.recoveryFile = autosave.recoveryFile();
            autosave.setEnabled(false);
        }
        Project restored;
        LoadError error;
        QVERIFY(AutosaveManager::restore(info, restored, error));
        QVERIFY(restored.isModified());
        QVERIFY(restored.take(0)->isModified()); // the Takes list shows it as modified
        AutosaveManager autosave(&restored);
        autosave.discard();
    }

    // --- one project, one window ----------------------------------------------------

    void aLiveLockIsReportedAndAStaleOneTakenOver()
    {
        QTemporaryDir tmp;
        const QString project = tmp.filePath(QStringLiteral("p.mocapcut"));
        ProjectLock first(project);
        QCOMPARE(first.tryLock(), ProjectLock::Result::Locked);
        QVERIFY(QFile::exists(ProjectLock::lockPathFor(project)));
        ProjectLock second(project);
        QCOMPARE(second.tryLock(), ProjectLock::Result::HeldByOther);
        QVERIFY2(second.holder().contains(QString::number(QCoreApplication::applicationPid())), qPrintable(second.holder()));
        first.unlock();
        QVERIFY(!QFile::exists(ProjectLock::lockPathFor(project)));

        // A lock left by a process that no longer runs (kill -9) is taken over silently.
        QFile stale(ProjectLock::lockPathFor(project));
        QVERIFY(stale.open(QIODevice::WriteOnly));
        stale.write(QByteArray("2147483000\nmocapcut\n") + QSysInfo::machineHostName().toUtf8() + "\n");
        stale.close();
        ProjectLock third(project);
        QCOMPARE(third.tryLock(), ProjectLock::Result::Locked);
    }

private:
    QTemporaryDir mRecovery;
};

QTEST_GUILESS_MAIN(TestEditingRules)
#include "tst_editingrules.moc"
