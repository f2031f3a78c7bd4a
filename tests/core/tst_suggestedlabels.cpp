// SPDX-License-Identifier: GPL-3.0-or-later
// Suggested labels (the library detector's): which clip shows which suggestion, accepting one
// or all as undo entries that never replace a typed label, the proposal as one undo entry,
// and the project file (format version 4 and later: saved, read back, migrated from 3, bad input refused);
// a dismissed suggestion stays dismissed for its clip when the proposals are renewed, and in the file.
#include "analysis/detector.h"
#include "document/project.h"
#include "project/projectio.h"
#include "documenttesthelpers.h"
#include "undoroundtrip.h"
#include "io/projectformat.h"
#include "io/projectreader.h"
#include "io/projectwriter.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

std::shared_ptr<const DetectionOutput> libraryOutput(const std::vector<int> &frames)
{
    auto out = std::make_shared<DetectionOutput>();
    for (int f : frames) {
        Candidate c;
        c.frame = f;
        c.kind = Candidate::Kind::Score;
        c.detector = QString::fromLatin1(kLibraryMethodId);
        c.score = 0.9f;
        out->candidates.push_back(c);
    }
    return out;
}

DetectionParams libraryParams()
{
    DetectionParams p;
    p.method = QString::fromLatin1(kLibraryMethodId);
    return p;
}

/** Three clips [0,999] [1000,1999] [2000,2999] suggested walk / run / kick. */
SuggestedLabels threeSuggestions()
{
    return {{0, 999, QStringLiteral("walk"), 0.9}, {1000, 1999, QStringLiteral("run"), 0.75}, {2000, 2999, QStringLiteral("kick"), 0.5}};
}

QStringList labels(const MotionDocument &doc)
{
    QStringList out;
    for (int i = 0; i < doc.clipCount(); ++i)
        out << doc.clip(i).label;
    return out;
}

QJsonObject readJson(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object() : QJsonObject();
}

void writeJson(const QString &path, const QJsonObject &root)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QJsonDocument(root).toJson());
}

} // namespace

class TestSuggestedLabels : public QObject {
    Q_OBJECT
private slots:
    /** A clip shows the suggestion that covers more than half of its frames, however the cuts moved. */
    void dominantSuggestionByOverlap()
    {
        const SuggestedLabels s = threeSuggestions();
        QCOMPARE(dominantSuggestion(s, 0, 999)->label, QStringLiteral("walk"));
        QCOMPARE(dominantSuggestion(s, 900, 1999)->label, QStringLiteral("run"));   // 1000 of 1100 frames
        QCOMPARE(dominantSuggestion(s, 1500, 2700)->label, QStringLiteral("kick")); // 701 of 1201
        QCOMPARE(dominantSuggestion(s, 500, 1499), nullptr);                       // 500 / 500: no majority
        QCOMPARE(dominantSuggestion(s, 0, 2999), nullptr);                         // a third each
        QCOMPARE(dominantSuggestion({}, 0, 10), nullptr);
        QCOMPARE(dominantSuggestion(s, 10, 5), nullptr);
    }

    /** The proposal is one undo entry: candidates, suggestions and method before and after. */
    void proposalIsOneUndoEntry()
    {
        MotionDocument doc(syntheticTake(3000, {400}));
        QVERIFY(doc.setClipLabel(0, QStringLiteral("typed")).ok());
        QVERIFY(doc.suggestions().empty());
        QSignalSpy suggestions(&doc, &MotionDocument::suggestionsChanged);
        const int entries = doc.undoStack()->count();
        // Undo gives back the cuts, the (no) suggestions and the method before: the saved form.
        QVERIFY(testing::checkUndoRoundTrip(doc, [&] { return doc.applyProposal(libraryOutput({1000, 2000}), threeSuggestions(), libraryParams()); }).ok);
        QCOMPARE(doc.undoStack()->count(), entries + 1);
        QCOMPARE(suggestions.count(), 3);  // applied, undone, redone
        QCOMPARE(doc.detectionParams().method, QStringLiteral("library"));
        QCOMPARE(doc.cutList().cutFrames(), (std::vector<int>{400, 1000, 2000}));
        QCOMPARE(doc.suggestions(), threeSuggestions());
        QCOMPARE(doc.clip(0).label, QStringLiteral("typed")); // the confirmed cut and the typed label stay
        // Suggestions outside the take or overlapping are clipped, not trusted.
        QVERIFY(doc.applyProposal(libraryOutput({1000}), {{0, 1500, QStringLiteral("a"), 1.0}, {1200, 9000, QStringLiteral("b"), 0.5}},
                                  libraryParams()).ok());
        QCOMPARE(doc.suggestions(), (SuggestedLabels{{0, 1500, QStringLiteral("a"), 1.0}, {1501, 2999, QStringLiteral("b"), 0.5}}));
    }

    /** Accept one and accept all: exact undo/redo, one entry for all, a typed label never replaced. */
    void acceptOneAndAll()
    {
        MotionDocument doc(syntheticTake(3000));
        QVERIFY(doc.applyProposal(libraryOutput({1000, 2000}), threeSuggestions(), libraryParams()).ok());
        QCOMPARE(doc.pendingSuggestionCount(), 3);
        QCOMPARE(doc.suggestionFor(1)->label, QStringLiteral("run"));

        const int entries = doc.undoStack()->count();
        QVERIFY(testing::checkUndoRoundTrip(doc, [&] { return doc.acceptSuggestion(1); }).ok);
        QCOMPARE(doc.undoStack()->count(), entries + 1);
        QCOMPARE(labels(doc), (QStringList{QString(), QStringLiteral("run"), QString()}));
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Accept suggested label \u201crun\u201d for clip 2"));
        QCOMPARE(doc.pendingSuggestionCount(), 2);
        doc.undoStack()->undo();
        QCOMPARE(doc.pendingSuggestionCount(), 3); // the suggestion is back
        doc.undoStack()->redo();

        // A label the user typed: the suggestion is hidden and never applied over it.
        QVERIFY(doc.setClipLabel(2, QStringLiteral("my kick")).ok());
        const EditResult refused = doc.acceptSuggestion(2);
        QVERIFY(!refused.ok());
        QVERIFY2(refused.reason.contains(QStringLiteral("never replaces")), qPrintable(refused.reason));
        QVERIFY(!doc.acceptSuggestion(1).ok()); // accepted already: it has a label now
        const int beforeAll = doc.undoStack()->count();
        QVERIFY(testing::checkUndoRoundTrip(doc, [&] { return doc.acceptAllSuggestions(); }).ok);
        QCOMPARE(doc.undoStack()->count(), beforeAll + 1); // one entry
        QCOMPARE(labels(doc), (QStringList{QStringLiteral("walk"), QStringLiteral("run"), QStringLiteral("my kick")}));
        QCOMPARE(doc.pendingSuggestionCount(), 0);
        QVERIFY(!doc.acceptAllSuggestions().ok()); // nothing left: no entry
        QCOMPARE(doc.undoStack()->count(), beforeAll + 1);
        doc.undoStack()->undo();
        QCOMPARE(labels(doc), (QStringList{QString(), QStringLiteral("run"), QStringLiteral("my kick")}));
        doc.undoStack()->redo();
        QCOMPARE(labels(doc), (QStringList{QStringLiteral("walk"), QStringLiteral("run"), QStringLiteral("my kick")}));

        // Clearing a label shows the suggestion again.
        QVERIFY(doc.setClipLabel(2, QString()).ok());
        QCOMPARE(doc.pendingSuggestionCount(), 1);
        QCOMPARE(doc.suggestionFor(2)->label, QStringLiteral("kick"));
    }

    /** Suggestions are saved with the take (format version 4) and read back unchanged. */
    void projectRoundTrip()
    {
        ProjectFileFixture file(QStringLiteral("suggested.mocapcut"));
        MotionDocument *doc = file.doc;
        QVERIFY(doc->applyProposal(libraryOutput({1000, 2000}), threeSuggestions(), libraryParams()).ok());
        QVERIFY(doc->acceptSuggestion(0).ok());
        QString why;
        QVERIFY2(saveProject(file.project, file.path, &why), qPrintable(why));
        const QJsonObject root = readJson(file.path);
        QCOMPARE(root.value(QStringLiteral("formatVersion")).toInt(), ProjectFormat::kCurrentVersion);
        const QJsonArray saved = root.value(QStringLiteral("takes")).toArray().at(0).toObject().value(QStringLiteral("suggestions")).toArray();
        QCOMPARE(saved.size(), 3);
        QCOMPARE(saved.at(1).toObject().value(QStringLiteral("label")).toString(), QStringLiteral("run"));
        QCOMPARE(saved.at(1).toObject().value(QStringLiteral("confidence")).toDouble(), 0.75);

        ProjectData data;
        LoadError error;
        QVERIFY2(ProjectReader::readFile(file.path, data, error), qPrintable(error.toString()));
        const TakeData &back = data.takes.at(0);
        QCOMPARE(back.suggestions, threeSuggestions());
        QCOMPARE(back.params.method, QStringLiteral("library"));
        QCOMPARE(back.cuts, doc->cutList());
        MotionDocument reopened(back);
        QCOMPARE(reopened.pendingSuggestionCount(), 2); // clip 0 was accepted before saving
        QCOMPARE(reopened.suggestionFor(2)->label, QStringLiteral("kick"));
    }

    /** A version 3 file (before suggestions) opens with none; saving writes version 4. */
    void version3Migrates()
    {
        QJsonObject take{{"name", "t"},
                         {"source", QJsonObject{{"relative", "t.bvh"}, {"absolute", ""}, {"sha256", ""}, {"frameCount", 1000}}},
                         {"boneMap", QJsonValue::Null},
                         {"cuts", QJsonArray{QJsonObject{{"frame", 300}, {"state", "confirmed"}}}},
                         {"clips", QJsonArray{QJsonObject{{"label", "walk"}, {"excluded", false}},
                                              QJsonObject{{"label", ""}, {"excluded", false}}}},
                         {"rejected", QJsonArray{500}}};
        QJsonObject root{{"format", "mocapcut-project"}, {"formatVersion", 3}, {"generator", "MocapCut 0.1.0"},
                         {"labels", QJsonArray()}, {"takes", QJsonArray{take}}};
        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("v3.mocapcut"));
        writeJson(path, root);
        ProjectData data;
        LoadError error;
        QVERIFY2(ProjectReader::readFile(path, data, error), qPrintable(error.toString()));
        QCOMPARE(data.formatVersion, 3);
        QVERIFY(data.takes.at(0).suggestions.empty());
        QCOMPARE(data.takes.at(0).cuts.rejectedFrames(), std::vector<int>{500});
        QCOMPARE(data.takes.at(0).cuts.clip(0).label, QStringLiteral("walk"));
        QJsonObject migrated = root;
        QString why;
        QVERIFY2(ProjectFormat::migrate(migrated, 3, &why), qPrintable(why));
        QCOMPARE(migrated.value(QStringLiteral("formatVersion")).toInt(), ProjectFormat::kCurrentVersion);
        QCOMPARE(migrated.value(QStringLiteral("takes")).toArray().at(0).toObject().value(QStringLiteral("suggestions")).toArray(),
                 QJsonArray());
    }

    void badSuggestionsAreRefused_data()
    {
        QTest::addColumn<QJsonArray>("suggestions");
        QTest::addColumn<QString>("message");
        auto one = [](int first, int last, const QString &label, double confidence) {
            return QJsonObject{{"first", first}, {"last", last}, {"label", label}, {"confidence", confidence}};
        };
        QTest::newRow("beyond the take") << QJsonArray{one(0, 1000, "walk", 0.5)}
                                         << "t.bvh: label suggestion 1: frames 0\u20131000 are not a range inside the take (frames 0 to 999) (takes[0].suggestions[0])";
        QTest::newRow("reversed") << QJsonArray{one(500, 400, "walk", 0.5)} << "t.bvh: label suggestion 1: frames 500\u2013400";
        QTest::newRow("overlapping") << QJsonArray{one(0, 500, "walk", 0.5), one(400, 900, "run", 0.5)}
                                     << "t.bvh: label suggestion 2: frame 400 is not after the previous suggestion, which ends at frame 500 (takes[0].suggestions[1])";
        QTest::newRow("no label") << QJsonArray{one(0, 500, " ", 0.5)} << "t.bvh: label suggestion 1 label: a suggestion needs a label (takes[0].suggestions[0].label)";
        QTest::newRow("confidence") << QJsonArray{one(0, 500, "walk", 1.5)} << "t.bvh: label suggestion 1 confidence: 1.5 is not between 0 and 1 (takes[0].suggestions[0].confidence)";
        QTest::newRow("not an object") << QJsonArray{3} << "t.bvh: label suggestion 1: expected an object, found 3 (takes[0].suggestions[0])";
        QTest::newRow("frame text") << QJsonArray{QJsonObject{{"first", "0"}, {"last", 10}, {"label", "x"}, {"confidence", 0.5}}}
                                    << "t.bvh: label suggestion 1 first: expected a whole number, found \"0\" (takes[0].suggestions[0].first)";
    }
    void badSuggestionsAreRefused()
    {
        QFETCH(QJsonArray, suggestions);
        QFETCH(QString, message);
        QJsonObject take{{"name", "t"},
                         {"source", QJsonObject{{"relative", "t.bvh"}, {"absolute", ""}, {"sha256", ""}, {"frameCount", 1000}}},
                         {"boneMap", QJsonValue::Null},
                         {"cuts", QJsonArray()},
                         {"rejected", QJsonArray()},
                         {"suggestions", suggestions}};
        QJsonObject root{{"format", "mocapcut-project"}, {"formatVersion", 4}, {"generator", "MocapCut 0.1.0"},
                         {"labels", QJsonArray()}, {"takes", QJsonArray{take}}};
        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("bad.mocapcut"));
        writeJson(path, root);
        ProjectData data;
        LoadError error;
        QVERIFY(!ProjectReader::readFile(path, data, error));
        QVERIFY2(error.message.contains(message), qPrintable(error.toString()));
    }

    /**
     * A dismissed suggestion is not proposed again for its clip: a renewal leaves that label out
     * (the clip holding most of the dismissed frames after new cuts), other labels still come,
     * and labelling the clip or cutting inside it ends the dismissal. Each step undoes exactly.
     */
    void dismissedSuggestionIsNotProposedAgain()
    {
        MotionDocument doc(syntheticTake(3000));
        QVERIFY(doc.applyProposal(libraryOutput({1000, 2000}), threeSuggestions(), libraryParams()).ok());
        QVERIFY(doc.dismissedSuggestions().empty());
        QVERIFY(testing::checkUndoRoundTrip(doc, [&] { return doc.dismissSuggestion(1); }).ok);
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Dismiss suggested label \u201crun\u201d"));
        QCOMPARE(doc.suggestionFor(1), nullptr);
        QCOMPARE(doc.dismissedSuggestions(), (DismissedSuggestions{{1000, 1999, QStringLiteral("run")}}));

        // The renewal moves the candidate cut at 1000 to 1010 and suggests "run" again for the clip.
        const SuggestedLabels renewed{{0, 1009, QStringLiteral("walk"), 0.9}, {1010, 1999, QStringLiteral("run"), 0.8},
                                      {2000, 2999, QStringLiteral("kick"), 0.5}};
        QVERIFY(testing::checkUndoRoundTrip(doc, [&] { return doc.applyProposal(libraryOutput({1010, 2000}), renewed, libraryParams()); }).ok);
        QCOMPARE(doc.cutList().cutFrames(), (std::vector<int>{1010, 2000}));
        QCOMPARE(doc.suggestionFor(1), nullptr);
        QCOMPARE(doc.pendingSuggestionCount(), 2);
        QCOMPARE(doc.suggestionFor(0)->label, QStringLiteral("walk"));
        QCOMPARE(doc.dismissedSuggestions(), (DismissedSuggestions{{1010, 1999, QStringLiteral("run")}}));
        QCOMPARE(doc.proposal().labels.size(), size_t(2)); // the record holds what was shown

        // A suggestion spanning the clip and the next: it keeps the next clip, not this one.
        QVERIFY(doc.applyProposal(libraryOutput({1010, 2000}), {{1010, 2999, QStringLiteral("run"), 0.7}}, libraryParams()).ok());
        QCOMPARE(doc.suggestions(), (SuggestedLabels{{2000, 2999, QStringLiteral("run"), 0.7}}));
        QCOMPARE(doc.suggestionFor(1), nullptr);
        QCOMPARE(doc.suggestionFor(2)->label, QStringLiteral("run"));

        // Another label for the clip is suggested.
        QVERIFY(doc.applyProposal(libraryOutput({1010, 2000}), {{1010, 1999, QStringLiteral("jog"), 0.6}}, libraryParams()).ok());
        QCOMPARE(doc.suggestionFor(1)->label, QStringLiteral("jog"));
        doc.undoStack()->undo();

        // Undoing the dismissal forgets it: the next renewal suggests "run" again.
        MotionDocument undone(syntheticTake(3000));
        QVERIFY(undone.applyProposal(libraryOutput({1000, 2000}), threeSuggestions(), libraryParams()).ok());
        QVERIFY(undone.dismissSuggestion(1).ok());
        undone.undoStack()->undo();
        QVERIFY(undone.dismissedSuggestions().empty());
        QVERIFY(undone.applyProposal(libraryOutput({1010, 2000}), renewed, libraryParams()).ok());
        QCOMPARE(undone.suggestionFor(1)->label, QStringLiteral("run"));

        // Labelling the clip ends the dismissal: cleared again, the next renewal may suggest "run".
        {
            MotionDocument labelled(doc.data());
            QVERIFY(labelled.setClipLabel(1, QStringLiteral("mine")).ok());
            QVERIFY(labelled.applyProposal(libraryOutput({1010, 2000}), renewed, libraryParams()).ok());
            QVERIFY(labelled.dismissedSuggestions().empty());
            QVERIFY(labelled.setClipLabel(1, QString()).ok());
            QVERIFY(labelled.applyProposal(libraryOutput({1010, 2000}), renewed, libraryParams()).ok());
            QCOMPARE(labelled.suggestionFor(1)->label, QStringLiteral("run"));
        }
        // A cut inside the clip ends it too.
        {
            MotionDocument cut(doc.data());
            QVERIFY(cut.insertCut(1500).ok());
            QVERIFY(cut.applyProposal(libraryOutput({1010, 2000}), renewed, libraryParams()).ok());
            QVERIFY(cut.dismissedSuggestions().empty());
            QCOMPARE(cut.suggestionFor(cut.clipAt(1200))->label, QStringLiteral("run"));
        }
    }

    /** Dismissals are saved with the take ("dismissed") and read back identically; files without the key have none. */
    void dismissalRoundTripsThroughTheProjectFile()
    {
        ProjectFileFixture file(QStringLiteral("dismissed.mocapcut"));
        MotionDocument *doc = file.doc;
        QVERIFY(doc->applyProposal(libraryOutput({1000, 2000}), threeSuggestions(), libraryParams()).ok());
        QCOMPARE(ProjectWriter::takeToJson(doc->data(), QString()).contains(QStringLiteral("dismissed")), false);
        QVERIFY(doc->dismissSuggestion(2).ok());
        QVERIFY(doc->dismissSuggestion(1).ok());
        QString why;
        QVERIFY2(saveProject(file.project, file.path, &why), qPrintable(why));
        const QJsonArray saved =
            readJson(file.path).value(QStringLiteral("takes")).toArray().at(0).toObject().value(QStringLiteral("dismissed")).toArray();
        QCOMPARE(saved, (QJsonArray{QJsonObject{{"first", 1000}, {"last", 1999}, {"label", "run"}},
                                    QJsonObject{{"first", 2000}, {"last", 2999}, {"label", "kick"}}}));

        ProjectData data;
        LoadError error;
        QVERIFY2(ProjectReader::readFile(file.path, data, error), qPrintable(error.toString()));
        const TakeData &back = data.takes.at(0);
        QCOMPARE(back.dismissed, doc->dismissedSuggestions());
        QCOMPARE(ProjectWriter::takeToJson(back, QString()), ProjectWriter::takeToJson(doc->data(), QString()));
        // Reopened, a renewal still leaves the dismissed labels out.
        MotionDocument reopened(back);
        QVERIFY(reopened.applyProposal(libraryOutput({1000, 2000}), threeSuggestions(), libraryParams()).ok());
        QCOMPARE(reopened.pendingSuggestionCount(), 1);
        QCOMPARE(reopened.suggestionFor(0)->label, QStringLiteral("walk"));

        // A dismissal outside the take is refused with its position.
        QJsonObject root = readJson(file.path);
        QJsonArray takes = root.value(QStringLiteral("takes")).toArray();
        QJsonObject take = takes.at(0).toObject();
        take.insert(QStringLiteral("dismissed"), QJsonArray{QJsonObject{{"first", 2000}, {"last", 3000}, {"label", "kick"}}});
        takes[0] = take;
        root.insert(QStringLiteral("takes"), takes);
        writeJson(file.path, root);
        QVERIFY(!ProjectReader::readFile(file.path, data, error));
        QVERIFY2(error.message.contains(QStringLiteral("synthetic.bvh: dismissed suggestion 1: frames 2000\u20133000 are not a range inside the take")),
                 qPrintable(error.toString()));
    }

    /** The library method in the method list, named in words; a re-detect keeps its proposals. */
    void libraryMethodIsListed()
    {
        const std::vector<DetectionMethod> methods = detectionMethods();
        QCOMPARE(methods.size(), Detector::all().size() + 1);
        QCOMPARE(methods.back().id, QStringLiteral("library"));
        QVERIFY(methods.back().learnsFromProject);
        QCOMPARE(detectionMethodName(QStringLiteral("library")), QStringLiteral("Learned from this project"));
        QCOMPARE(minClipSeconds(libraryParams()), minClipSeconds([] { DetectionParams p; p.method = QStringLiteral("changepoint"); return p; }()));

        MotionDocument doc(syntheticTake(3000));
        QVERIFY(doc.applyProposal(libraryOutput({1000, 2000}), threeSuggestions(), libraryParams()).ok());
        // Without features there is nothing to re-detect on; the proposals stay.
        QVERIFY(!doc.applyDetection().ok());
        QCOMPARE(doc.cutList().cutFrames(), (std::vector<int>{1000, 2000}));
    }
};

QTEST_GUILESS_MAIN(TestSuggestedLabels)
#include "tst_suggestedlabels.moc"
