// SPDX-License-Identifier: GPL-3.0-or-later
// The take browser's rules on real CMU takes: a take's curation state and proposal confidence,
// the filter (name, source path, clip label, state words, quoted text, every word must match),
// "Next Take to Review" (uncurated, least confident first), the "last edited" time (set by the
// user's edits and their undo, not by the library's proposals; saved and read back) and
// `mocapcut-cli project show --filter`, which follows the same matcher.
#include "clirunner.h"
#include "documenttesthelpers.h"

#include "analysis/evaluation.h"
#include "library/curatedlibrary.h"
#include "document/project.h"
#include "project/projectio.h"
#include "library/takefilter.h"
#include "library/takesummary.h"
#include "io/projectreader.h"

#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using namespace mocapcut::testing;

namespace {

TakeData readTake(const QString &file, bool detect)
{
    TakeData d;
    LoadError error;
    DetectionParams params;
    params.method = QStringLiteral("changepoint");
    if (!loadNewTake(dataPath(QStringLiteral("cmu/bvh/") + file), d, error, detect, {}, params))
        qWarning("%s", qPrintable(error.toString()));
    return d;
}

QString curateFromTruth(MotionDocument &doc, const QString &truth)
{
    QString why;
    const std::optional<GroundTruth> gt = GroundTruth::readFile(dataPath(QStringLiteral("groundtruth/") + truth), &why);
    if (!gt)
        return why;
    CutList curated;
    if (const QString problem = curatedCutsFromTruth(*gt, doc.frameCount(), curated); !problem.isEmpty())
        return problem;
    return applyCuratedCuts(doc, curated);
}

std::vector<int> matching(const std::vector<TakeSummary> &takes, const QString &filterText)
{
    const TakeFilter filter(filterText);
    std::vector<int> rows;
    for (int i = 0; i < static_cast<int>(takes.size()); ++i)
        if (filter.matches(takes[static_cast<size_t>(i)]))
            rows.push_back(i);
    return rows;
}

} // namespace

class TestTakeFilter : public QObject {
    Q_OBJECT

    Project mProject;
    std::vector<TakeSummary> mTakes;

    void summarize()
    {
        mTakes.clear();
        for (const MotionDocument *d : mProject.takes())
            mTakes.push_back(summarizeTake(*d));
    }

private slots:
    /**
     * The project: 13_29 proposed by the change points (a proposal without labels), 13_30
     * curated from its ground truth, 14_14 read without detection (no proposal), and 14_20
     * with a library proposal whose labels are 80 % and 40 % sure.
     */
    void initTestCase()
    {
        mProject.addTake(readTake(QStringLiteral("13_29.bvh"), true));
        mProject.addTake(readTake(QStringLiteral("13_30.bvh"), true));
        mProject.addTake(readTake(QStringLiteral("14_14.bvh"), false));
        TakeData library = readTake(QStringLiteral("14_20.bvh"), true);
        library.proposal.method = QStringLiteral("library");
        library.proposal.labels = {{0, 400, QStringLiteral("Squat"), 0.8}, {401, 900, QStringLiteral("Jog"), 0.4}};
        mProject.addTake(std::move(library));
        for (const MotionDocument *d : mProject.takes())
            QVERIFY2(d->features(), qPrintable(d->name()));
        const QString why = curateFromTruth(*mProject.take(1), QStringLiteral("13_30.json"));
        QVERIFY2(why.isEmpty(), qPrintable(why));
        QVERIFY(isCurated(*mProject.take(1)));
        summarize();
    }

    void statesAndConfidence()
    {
        QCOMPARE(mTakes[0].curation, CurationState::Proposed);
        QCOMPARE(mTakes[1].curation, CurationState::Curated);
        QCOMPARE(mTakes[2].curation, CurationState::Uncurated);
        QCOMPARE(mTakes[3].curation, CurationState::Proposed);
        // The change points label nothing: nothing was recognised.
        QCOMPARE(mTakes[0].confidence, 0.0);
        QCOMPARE(mTakes[2].confidence, kNoConfidence);
        QCOMPARE(mTakes[2].reviewConfidence(), 0.0);
        // The least confident label of the proposal.
        QCOMPARE(mTakes[3].confidence, 0.4);
        // Each label once.
        QStringList labels = mTakes[1].labels;
        labels.sort();
        QCOMPARE(labels, (QStringList{QStringLiteral("Jog"), QStringLiteral("JumpJack"), QStringLiteral("KneeRaise"),
                                      QStringLiteral("Squat"), QStringLiteral("Twist")}));
        QCOMPARE(mTakes[0].frames, mProject.take(0)->frameCount());
        QCOMPARE(mTakes[1].clips, mProject.take(1)->clipCount());
    }

    void filterMatchesNameLabelPathAndState_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<std::vector<int>>("rows");
        QTest::newRow("empty") << QString() << std::vector<int>{0, 1, 2, 3};
        QTest::newRow("spaces only") << QStringLiteral("   ") << std::vector<int>{0, 1, 2, 3};
        QTest::newRow("name part") << QStringLiteral("13_") << std::vector<int>{0, 1};
        QTest::newRow("label, any case") << QStringLiteral("twist") << std::vector<int>{1};
        QTest::newRow("source folder") << QStringLiteral("cmu/bvh") << std::vector<int>{0, 1, 2, 3};
        QTest::newRow("curated is a whole word") << QStringLiteral("curated") << std::vector<int>{1};
        QTest::newRow("uncurated includes proposed") << QStringLiteral("Uncurated") << std::vector<int>{0, 2, 3};
        QTest::newRow("proposed") << QStringLiteral("proposed") << std::vector<int>{0, 3};
        QTest::newRow("every word must match") << QStringLiteral("uncurated 14_") << std::vector<int>{2, 3};
        QTest::newRow("state and label") << QStringLiteral("curated JumpJack") << std::vector<int>{1};
        QTest::newRow("no such take") << QStringLiteral("14_ curated") << std::vector<int>{};
        QTest::newRow("quoted state word is text") << QStringLiteral("\"curated\"") << std::vector<int>{};
        QTest::newRow("missing") << QStringLiteral("missing") << std::vector<int>{};
        QTest::newRow("modified") << QStringLiteral("modified") << std::vector<int>{1};
    }
    void filterMatchesNameLabelPathAndState()
    {
        QFETCH(QString, text);
        QFETCH(std::vector<int>, rows);
        QCOMPARE(matching(mTakes, text), rows);
    }

    /** A suggested label is not a clip label: the filter looks at what the clips are called. */
    void suggestionsAreNotLabels()
    {
        QCOMPARE(matching(mTakes, QStringLiteral("Squat")), std::vector<int>{1});
    }

    void quotedTextKeepsItsSpaces()
    {
        std::vector<TakeSummary> takes = mTakes;
        TakeData renamed = mProject.take(2)->data();
        renamed.name = QStringLiteral("curated walk 2");
        takes[2] = summarizeTake(renamed);
        QCOMPARE(matching(takes, QStringLiteral("\"curated walk\"")), std::vector<int>{2});
        QCOMPARE(matching(takes, QStringLiteral("\"d w")), std::vector<int>{2});  // an unclosed quote runs to the end
        // Unquoted, "curated" is the state: take 2 is not curated.
        QCOMPARE(matching(takes, QStringLiteral("curated walk")), std::vector<int>{});
    }

    void nextTakeToReviewGoesLeastConfidentFirst()
    {
        const auto take = [this](int i) -> const TakeSummary & { return mTakes[static_cast<size_t>(i)]; };
        const std::vector<int> all{0, 1, 2, 3};
        // 13_29 (0 %) and 14_14 (no proposal: 0 %) in project order, then 14_20 (40 %); 13_30 is curated.
        QCOMPARE(nextTakeToReview(take, all, -1), 0);
        QCOMPARE(nextTakeToReview(take, all, 0), 2);
        QCOMPARE(nextTakeToReview(take, all, 2), 3);
        QCOMPARE(nextTakeToReview(take, all, 3), 0);  // round again
        QCOMPARE(nextTakeToReview(take, all, 1), 0);  // from a curated take: the first
        // Only among the candidates (what the filter shows).
        QCOMPARE(nextTakeToReview(take, {1, 3}, 1), 3);
        QCOMPARE(nextTakeToReview(take, {1, 3}, 3), -1);  // the only one left is current
        QCOMPARE(nextTakeToReview(take, {1}, -1), -1);
        // A take whose file is missing cannot be reviewed.
        std::vector<TakeSummary> takes = mTakes;
        takes[0].source = SourceState::Missing;
        const auto withMissing = [&takes](int i) -> const TakeSummary & { return takes[static_cast<size_t>(i)]; };
        QCOMPARE(nextTakeToReview(withMissing, all, -1), 2);
    }

    void editedIsSetByEditsNotByProposals()
    {
        MotionDocument *doc = mProject.take(3);
        QCOMPARE(doc->editedMs(), 0);
        // The library's proposal is the machine's work, and so is its undo.
        const std::shared_ptr<const DetectionOutput> output = doc->runDetection(doc->detectionParams());
        QVERIFY(output);
        DetectionParams params = doc->detectionParams();
        params.method = QStringLiteral("library");
        QVERIFY(doc->applyProposal(output, {{0, 300, QStringLiteral("Squat"), 0.6}}, params).ok());
        QCOMPARE(doc->editedMs(), 0);
        doc->undoStack()->undo();
        QCOMPARE(doc->editedMs(), 0);
        const qint64 before = QDateTime::currentMSecsSinceEpoch();
        QVERIFY(doc->setClipLabel(0, QStringLiteral("Jog")).ok());
        const qint64 labelled = doc->editedMs();
        QVERIFY(labelled >= before && labelled <= QDateTime::currentMSecsSinceEpoch());
        QTest::qWait(5);
        doc->undoStack()->undo();
        QVERIFY(doc->editedMs() > labelled);
        summarize();
        QCOMPARE(mTakes[3].editedMs, doc->editedMs());
    }

    void editedIsSavedAndRead()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("p.mocapcut"));
        QString error;
        QVERIFY2(saveProject(mProject, path, &error), qPrintable(error));
        ProjectData read;
        LoadError loadError;
        QVERIFY2(ProjectReader::readFile(path, read, loadError), qPrintable(loadError.toString()));
        QCOMPARE(read.takes[3].editedMs, mProject.take(3)->editedMs());
        QCOMPARE(read.takes[0].editedMs, 0);  // never edited: no "edited" key
        // Opening the project (the takes re-read from their sources) keeps it.
        LoadedProject loaded;
        QVERIFY2(loadProject(path, loaded, loadError), qPrintable(loadError.toString()));
        QCOMPARE(loaded.data.takes[3].editedMs, mProject.take(3)->editedMs());
        QJsonObject root = QJsonDocument::fromJson(fileBytes(path)).object();
        QJsonArray takes = root.value(QStringLiteral("takes")).toArray();
        QVERIFY(!takes[0].toObject().contains(QStringLiteral("edited")));
        QVERIFY(takes[3].toObject().value(QStringLiteral("edited")).toString().endsWith(QLatin1Char('Z')));

        QJsonObject bad = takes[0].toObject();
        bad.insert(QStringLiteral("edited"), QStringLiteral("yesterday"));
        takes[0] = bad;
        root.insert(QStringLiteral("takes"), takes);
        QVERIFY(!ProjectReader::readData(QJsonDocument(root).toJson(), QStringLiteral("bad.mocapcut"), dir.path(), read, loadError));
        QVERIFY2(loadError.message.contains(QLatin1String("takes[0].edited")) && loadError.message.contains(QLatin1String("yesterday")),
                 qPrintable(loadError.toString()));
    }

    void cliShowFilters()
    {
        REQUIRE_CLI();
        QTemporaryDir dir;
        const QString p = dir.filePath(QStringLiteral("lib.mocapcut"));
        // 13_29 and 13_30 have ground truth (curated by import-truth), 14_20 has none.
        QVERIFY(makeCliProject(p, {dataPath(QStringLiteral("cmu/bvh/13_29.bvh")), dataPath(QStringLiteral("cmu/bvh/13_30.bvh")),
                                   dataPath(QStringLiteral("cmu/bvh/14_20.bvh"))}));
        // --no-detect: 14_20 keeps no proposal (curating would renew it, as in the editor).
        CliRun r = runCli({QStringLiteral("project"), QStringLiteral("import-truth"), p, QStringLiteral("--gt-dir"),
                           dataPath(QStringLiteral("groundtruth")), QStringLiteral("--no-detect")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        auto names = [&](const QString &filter) {
            const CliRun show = runCli({QStringLiteral("project"), QStringLiteral("show"), p, QStringLiteral("--filter"), filter});
            QStringList out;
            for (const QJsonValue &t : QJsonDocument::fromJson(show.out).object().value(QStringLiteral("takes")).toArray())
                out << t.toObject().value(QStringLiteral("name")).toString() + QLatin1Char(':')
                           + t.toObject().value(QStringLiteral("curation")).toString();
            return out;
        };
        QCOMPARE(names(QStringLiteral("curated")), (QStringList{QStringLiteral("13_29:curated"), QStringLiteral("13_30:curated")}));
        QCOMPARE(names(QStringLiteral("curated ArmCircle")), QStringList{QStringLiteral("13_29:curated")});
        QCOMPARE(names(QStringLiteral("uncurated")), QStringList{QStringLiteral("14_20:uncurated")});
        QCOMPARE(names(QStringLiteral("14_2 curated")), QStringList{});
        QCOMPARE(names(QString()).size(), 3);
        // import-truth edited the curated takes (as if by hand): `project show` says when.
        const QJsonArray takes = QJsonDocument::fromJson(runCli({QStringLiteral("project"), QStringLiteral("show"), p}).out)
                                     .object().value(QStringLiteral("takes")).toArray();
        QVERIFY(QDateTime::fromString(takes[0].toObject().value(QStringLiteral("edited")).toString(), Qt::ISODateWithMs).isValid());
        QVERIFY(!takes[2].toObject().contains(QStringLiteral("edited")));
    }
};

QTEST_GUILESS_MAIN(TestTakeFilter)
#include "tst_takefilter.moc"
