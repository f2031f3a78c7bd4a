// SPDX-License-Identifier: GPL-3.0-or-later
// The library detector ("Learned from this project"): leave-one-take-out on the annotated takes
// against the reference numbers of the Python research implementation, and the CLI around it
// (project import-truth, detect --method library, project detect --method library, evaluate
// --method library --cross-validate), bad input included.
#include "analysis/changepointdetector.h"
#include "analysis/detector.h"
#include "clirunner.h"
#include "concatenatedtakes.h"
#include "curatedtakes.h"
#include "retrieval/labellibrary.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using mocapcut::testing::curatedFromTruth;
using mocapcut::testing::runCli;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);

/** The library of every annotated take but held, curated from its ground truth. */
template<typename Takes>
LabelLibrary libraryWithout(const Takes &takes, const QString &held)
{
    std::vector<CuratedTake> curated;
    for (const auto &[name, other] : takes)
        if (name != held)
            curated.push_back(curatedFromTruth(other));
    return LabelLibrary::build(curated);
}

QString joined(const std::vector<int> &v)
{
    QStringList s;
    for (int x : v)
        s << QString::number(x);
    return s.join(QLatin1Char(' '));
}

QString take(const char *name) { return kData + QStringLiteral("/cmu/bvh/") + QLatin1String(name) + QStringLiteral(".bvh"); }

/** A project of 13_29, 13_30, 14_14 (no detection) in dir; returns its path. */
QString makeProject(const QTemporaryDir &dir, const QStringList &takes)
{
    const QString p = dir.filePath(QStringLiteral("lib.mocapcut"));
    if (runCli({QStringLiteral("project"), QStringLiteral("new"), p}).exitCode != 0)
        return {};
    QStringList args{QStringLiteral("project"), QStringLiteral("add"), p};
    args << takes << QStringLiteral("--no-detect");
    if (runCli(args).exitCode != 0)
        return {};
    return p;
}

QJsonObject projectShow(const QString &p)
{
    return QJsonDocument::fromJson(runCli({QStringLiteral("project"), QStringLiteral("show"), p}).out).object();
}

} // namespace

class TestLibrary : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QCOMPARE(testing::annotatedTakes(kData).size(), size_t(3)); }

    /**
     * Leave-one-take-out, library = the other two annotated takes: the cuts the Python reference
     * (fast path) proposes, frame for frame, and its pooled scores: 14/14 cuts at +-0.5 s, 10
     * edits, known-frame label accuracy 0.918, every frame of the exercise no library knows
     * (13_29's ToeTouchOneHand) left unlabelled. The cuts are the change points' but one: in
     * 13_29 the recognition cut at 1165 (Twist -> ArmCircle, true 1213) replaces the change point
     * at 1345, 1.1 s late. 13_29 and 13_30 find their performer in the library, 14_14 and a take
     * without bone lengths do not.
     */
    void leaveOneTakeOut()
    {
        const auto &takes = testing::annotatedTakes(kData);
        const std::map<QString, QString> expectedCuts{{QStringLiteral("13_29"), QStringLiteral("505 1165 1897 2749 3781")},
                                                      {QStringLiteral("13_30"), QStringLiteral("253 853 1429 1969")},
                                                      {QStringLiteral("14_14"), QStringLiteral("493 1033 1633 2281 3589")}};
        MatchCounts cuts;
        EditCount edits;
        int knownRight = 0, known = 0, unknownLeft = 0, unknown = 0;
        QString log;
        for (const auto &[held, t] : takes) {
            const LabelLibrary library = libraryWithout(takes, held);
            QVERIFY(!library.isEmpty());
            const LibraryProposal p = library.propose(t.features, t.directions, t.boneLengths);
            QCOMPARE(p.clips.size(), p.cuts.size() + 1);
            QCOMPARE(p.clips.front().first, 1);
            QCOMPARE(p.clips.back().last, t.features.frameCount - 1);
            const MatchResult r = matchCuts(t.truth, p.cuts, 0.5);
            cuts += r.counts;
            edits += r.editsFromCandidates(kDefaultDragToleranceSeconds);
            std::vector<QString> truth(static_cast<size_t>(t.features.frameCount));
            for (const auto &s : t.truth.segments)
                for (int f = s.start; f <= s.end; ++f)
                    truth[static_cast<size_t>(f)] = s.label;
            for (const ProposedClip &c : p.clips) {
                QVERIFY(c.label.isEmpty() ? c.confidence == 0.0 : (c.confidence > 0.0 && c.confidence <= 1.0));
                for (int f = c.first; f <= c.last; ++f) {
                    const QString &l = truth[static_cast<size_t>(f)];
                    if (library.vocabulary().contains(l)) {
                        ++known;
                        knownRight += c.label == l;
                    } else if (!l.isEmpty()) {
                        ++unknown;
                        unknownLeft += c.label.isEmpty();
                    }
                }
            }
            log += QStringLiteral("%1: cuts %2; ").arg(held).arg(joined(p.cuts));
            QCOMPARE(joined(p.cuts), expectedCuts.at(held));
            QCOMPARE(p.samePerformer, held != QLatin1String("14_14"));
            if (held == QLatin1String("14_14")) {
                // Its last clip, Twist, ends in 1.1 s of another motion: the least confident label.
                const auto least = std::min_element(p.clips.begin(), p.clips.end(), [](const ProposedClip &a, const ProposedClip &b) {
                    return (a.label.isEmpty() ? 2.0 : a.confidence) < (b.label.isEmpty() ? 2.0 : b.confidence);
                });
                QVERIFY2(least == p.clips.end() - 1 && least->label == QLatin1String("Twist"), qPrintable(least->label));
            }
            // Each change point keeps its ratio as the cut's evidence; 13_29's recognition cut
            // (1165, where the change point 1345 was) has none, and the change point before its
            // unknown toe touches (1897) gets the change points' confidence in the review.
            QCOMPARE(p.cutRatios.size(), p.cuts.size());
            const CandidateList candidates = libraryCandidates(p);
            for (size_t i = 0; i < p.cuts.size(); ++i) {
                const bool recognised = held == QLatin1String("13_29") && p.cuts[i] == 1165;
                QVERIFY2(recognised ? p.cutRatios[i] == 0.0f : p.cutRatios[i] >= 1.0f, qPrintable(QString::number(p.cuts[i])));
                QCOMPARE(candidates[i].ratio, p.cutRatios[i]);
                if (p.clips[i + 1].label.isEmpty())
                    QVERIFY2(candidateConfidence(candidates[i]) > 0.0, qPrintable(QString::number(p.cuts[i])));
                else
                    QCOMPARE(candidateConfidence(candidates[i]), double(static_cast<float>(p.clips[i + 1].confidence)));
            }
            const LibraryProposal anonymous = library.propose(t.features, t.directions, {});
            QVERIFY(!anonymous.samePerformer);
        }
        const double accuracy = double(knownRight) / known;
        log += QStringLiteral("cuts %1/%2/%3, edits %4, labels %5/%6, unknown left %7/%8")
                   .arg(cuts.matched).arg(cuts.detected).arg(cuts.truth).arg(edits.total()).arg(knownRight).arg(known).arg(unknownLeft).arg(unknown);
        qInfo("%s", qPrintable(log));
        QCOMPARE(cuts.matched, 14);
        QCOMPARE(cuts.detected, 14);
        QVERIFY2(edits.total() == 10, qPrintable(log));
        QVERIFY2(accuracy >= 0.90, qPrintable(log));
        QCOMPARE(knownRight, 10037);
        QCOMPARE(unknownLeft, unknown);
        QCOMPARE(unknown, 780);
    }

    /**
     * A cut the change points miss at the full penalty is still proposed where the library knows
     * the exercises on both sides: each held-out take's change point nearest a true cut (within
     * 1 s) is removed in turn. With the split step 10 of the 13 come back within 0.5 s, at the
     * frames the Python reference gives (/usr/bin/python3 tests/tools/libraryref/evaluate.py
     * missed --fast); the three that do not border 13_29's unknown toe touches (split parts must
     * both be known) or are another motion by the recognition. Without the split step the
     * recognition cuts alone bring back 3, all in 13_30, whose performer's 13_29 is in the library.
     */
    void missedChangePointIsSplit()
    {
        const auto &takes = testing::annotatedTakes(kData);
        QStringList recovered, recoveredWithout;
        int removed = 0;
        for (const auto &[held, t] : takes) {
            const LabelLibrary library = libraryWithout(takes, held);
            const LabelSamples full = LabelLibrary::samplesOf(t.features, t.directions, t.boneLengths);
            QVERIFY(full.hasSplitPoints);
            QVERIFY(full.splitPoints.size() >= full.changePoints.size());
            const int fps = static_cast<int>(std::lround(1.0 / t.features.frameTime));
            for (int cut : t.truth.cuts) {
                auto near = std::min_element(full.changePoints.begin(), full.changePoints.end(),
                                             [cut](int a, int b) { return std::abs(a - cut) < std::abs(b - cut); });
                if (near == full.changePoints.end() || std::abs(*near - cut) > fps)
                    continue;
                ++removed;
                LabelSamples s = full;
                s.changePoints.erase(s.changePoints.begin() + (near - full.changePoints.begin()));
                for (const bool split : {true, false}) {
                    s.hasSplitPoints = split;
                    const LibraryProposal p = library.propose(s);
                    QCOMPARE(p.clips.size(), p.cuts.size() + 1);
                    for (int x : p.cuts)
                        if (std::abs(x - cut) <= fps / 2) {
                            if (split)
                                recovered << QStringLiteral("%1:%2").arg(held).arg(x);
                            else
                                recoveredWithout << QStringLiteral("%1:%2").arg(held).arg(x);
                        }
                }
            }
        }
        qInfo("removed %d change points; recovered %s; without the split step %s", removed, qPrintable(recovered.join(QLatin1Char(' '))),
              qPrintable(recoveredWithout.join(QLatin1Char(' '))));
        QCOMPARE(removed, 13);
        QCOMPARE(recovered.join(QLatin1Char(' ')), QStringLiteral("13_29:505 13_29:3793 13_30:253 13_30:853 13_30:1429 "
                                                                   "14_14:493 14_14:1033 14_14:1633 14_14:2257 14_14:3529"));
        QCOMPARE(recoveredWithout.join(QLatin1Char(' ')), QStringLiteral("13_30:241 13_30:781 13_30:1381"));
    }

    /**
     * Exercises the library does not know: every label of each held-out take that the other two
     * takes know is dropped from the library in turn (16 runs). The dropped frames left
     * unlabelled, pooled, and the known-frame accuracy: the Python reference's 9001/10930 and
     * 0.932, 45082/48373 (evaluate.py unknown --fast). The confidence of a labelled clip tells right
     * labels (the true label of most of its frames) from wrong ones: a right clip is more
     * confident than a wrong one in most pairs (0.87; the share of votes as confidence gave 0.51).
     */
    void dropOneLabel()
    {
        const auto &takes = testing::annotatedTakes(kData);
        int droppedLeft = 0, dropped = 0, knownRight = 0, known = 0, runs = 0;
        std::vector<double> rightConfidence, wrongConfidence;
        QString log;
        for (const auto &[held, t] : takes) {
            QSet<QString> libraryLabels;
            for (const auto &[name, other] : takes)
                if (name != held)
                    for (const auto &s : other.truth.segments)
                        libraryLabels.insert(s.label);
            QSet<QString> heldLabels;
            for (const auto &s : t.truth.segments)
                heldLabels.insert(s.label);
            std::vector<QString> truth(static_cast<size_t>(t.features.frameCount));
            for (const auto &s : t.truth.segments)
                for (int f = s.start; f <= s.end; ++f)
                    truth[static_cast<size_t>(f)] = s.label;
            for (const QString &drop : heldLabels & libraryLabels) {
                std::vector<CuratedTake> curated;
                for (const auto &[name, other] : takes)
                    if (name != held)
                        curated.push_back(curatedFromTruth(other, drop));
                const LabelLibrary library = LabelLibrary::build(curated);
                QVERIFY(!library.vocabulary().contains(drop));
                const LibraryProposal p = library.propose(t.features, t.directions, t.boneLengths);
                int left = 0, all = 0;
                for (const ProposedClip &c : p.clips) {
                    std::map<QString, int> frames;
                    for (int f = c.first; f <= c.last; ++f)
                        ++frames[truth[static_cast<size_t>(f)]];
                    const auto most = std::max_element(frames.begin(), frames.end(), [](const auto &a, const auto &b) { return a.second < b.second; });
                    if (!c.label.isEmpty())
                        (most->first == c.label ? rightConfidence : wrongConfidence).push_back(c.confidence);
                    for (int f = c.first; f <= c.last; ++f) {
                        const QString &l = truth[static_cast<size_t>(f)];
                        if (l == drop) {
                            ++all;
                            left += c.label.isEmpty();
                        } else if (library.vocabulary().contains(l)) {
                            ++known;
                            knownRight += c.label == l;
                        }
                    }
                }
                droppedLeft += left;
                dropped += all;
                ++runs;
                log += QStringLiteral("%1 without %2: %3/%4; ").arg(held, drop).arg(left).arg(all);
            }
        }
        double pairs = 0.0;
        for (double r : rightConfidence)
            for (double w : wrongConfidence)
                pairs += r > w ? 1.0 : r == w ? 0.5 : 0.0;
        const double auc = pairs / double(rightConfidence.size() * wrongConfidence.size());
        log += QStringLiteral("pooled %1/%2, known %3/%4, labelled clips right %5 wrong %6, right more confident in %7 of the pairs")
                   .arg(droppedLeft).arg(dropped).arg(knownRight).arg(known).arg(rightConfidence.size()).arg(wrongConfidence.size()).arg(auc, 0, 'f', 3);
        qInfo("%s", qPrintable(log));
        QVERIFY2(!wrongConfidence.empty() && auc > 0.7, qPrintable(log));
        QCOMPARE(runs, 16);
        QVERIFY2(double(droppedLeft) / dropped >= 0.8, qPrintable(log));
        QVERIFY2(double(knownRight) / known >= 0.93, qPrintable(log));
        QCOMPARE(droppedLeft, 9001);
        QCOMPARE(knownRight, 45082);
        QCOMPARE(dropped, 10930);
    }

    /** A library without a labelled clip has nothing to learn from. */
    void emptyLibrary()
    {
        const auto &takes = testing::annotatedTakes(kData);
        CuratedTake c = curatedFromTruth(takes.at(QStringLiteral("13_30")));
        for (QString &l : c.clipLabels)
            l.clear();
        QVERIFY(LabelLibrary::build({c}).isEmpty());
        QVERIFY(LabelLibrary::build({}).isEmpty());
        QVERIFY(!LabelLibrary::build({curatedFromTruth(takes.at(QStringLiteral("13_30")))}).isEmpty());
    }

    void importTruth()
    {
        REQUIRE_CLI();
        QTemporaryDir dir;
        const QString p = makeProject(dir, {take("13_29"), take("13_30")});
        QVERIFY(!p.isEmpty());
        const testing::CliRun r = runCli({QStringLiteral("project"), QStringLiteral("import-truth"), p, QStringLiteral("--gt-dir"), kData + QStringLiteral("/groundtruth")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonArray takes = projectShow(p).value(QStringLiteral("takes")).toArray();
        QCOMPARE(takes.size(), 2);
        const QJsonObject t = takes.at(1).toObject(); // 13_30
        QCOMPARE(t.value(QStringLiteral("confirmedCuts")).toInt(), 4);
        QStringList frames, labels;
        for (const QJsonValue &c : t.value(QStringLiteral("cuts")).toArray())
            frames << QString::number(c.toObject().value(QStringLiteral("frame")).toInt());
        for (const QJsonValue &c : t.value(QStringLiteral("clips")).toArray())
            labels << c.toObject().value(QStringLiteral("label")).toString();
        QCOMPARE(frames.join(QLatin1Char(' ')), QStringLiteral("217 805 1417 1933"));
        QCOMPARE(labels.join(QLatin1Char(' ')), QStringLiteral("JumpJack Twist KneeRaise Squat Jog"));
    }

    /** A ground-truth file that does not fit its take: exit 2 naming the file, the project untouched. */
    void importTruthBadFiles_data()
    {
        QTest::addColumn<QByteArray>("segments");
        QTest::addColumn<int>("frames"); // the file's "frames" (0: not given)
        QTest::addColumn<QString>("reason");
        QTest::newRow("beyond the take") << QByteArray(R"([{"start": 1, "end": 900, "label": "A"}, {"start": 901, "end": 9000, "label": "B"}])")
                                         << 0 << QStringLiteral("beyond the take");
        QTest::newRow("unsorted") << QByteArray(R"([{"start": 901, "end": 2000, "label": "B"}, {"start": 1, "end": 900, "label": "A"}])")
                                  << 0 << QStringLiteral("sorted");
        QTest::newRow("no labels") << QByteArray(R"([{"start": 1, "end": 900}, {"start": 901, "end": 2000}])") << 0 << QStringLiteral("no label");
        QTest::newRow("no segments") << QByteArray("[]") << 0 << QStringLiteral("segments");
        // Segments that fit 13_30 (2466 frames), in a file made for another version of the take.
        QTest::newRow("another frame count") << QByteArray(R"([{"start": 1, "end": 900, "label": "A"}, {"start": 901, "end": 2000, "label": "B"}])")
                                             << 3000 << QStringLiteral("it describes a take of 3000 frames, the take has 2466");
    }
    void importTruthBadFiles()
    {
        REQUIRE_CLI();
        QFETCH(QByteArray, segments);
        QFETCH(int, frames);
        QFETCH(QString, reason);
        QTemporaryDir dir;
        const QString p = makeProject(dir, {take("13_30")});
        QVERIFY(!p.isEmpty());
        QDir(dir.path()).mkdir(QStringLiteral("gt"));
        const QString gt = dir.filePath(QStringLiteral("gt/13_30.json"));
        QFile f(gt);
        QVERIFY(f.open(QIODevice::WriteOnly));
        const QByteArray frameCount = frames > 0 ? R"("frames": )" + QByteArray::number(frames) + ", " : QByteArray();
        f.write(R"({"take": "13_30", "fps": 120, )" + frameCount + R"("cuts": [901], "segments": )" + segments + "}");
        f.close();
        QFile before(p);
        QVERIFY(before.open(QIODevice::ReadOnly));
        const QByteArray saved = before.readAll();
        before.close();
        const testing::CliRun r = runCli({QStringLiteral("project"), QStringLiteral("import-truth"), p, QStringLiteral("--gt-dir"), dir.filePath(QStringLiteral("gt"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(gt), r.err.constData());
        QVERIFY2(QString::fromUtf8(r.err).contains(reason), r.err.constData());
        QVERIFY(before.open(QIODevice::ReadOnly));
        QCOMPARE(before.readAll(), saved);
    }

    /** detect --method library --json: candidates and labelled clips; project detect labels the uncurated take. */
    void detectWithLibrary()
    {
        REQUIRE_CLI();
        QTemporaryDir dir;
        const QString p = makeProject(dir, {take("13_29"), take("14_14"), take("13_30")});
        QVERIFY(!p.isEmpty());
        // Only 13_29 and 14_14 curated: ground truth for them alone.
        QDir(dir.path()).mkdir(QStringLiteral("gt"));
        for (const char *t : {"13_29", "14_14"})
            QVERIFY(QFile::copy(kData + QStringLiteral("/groundtruth/") + QLatin1String(t) + QStringLiteral(".json"),
                                dir.filePath(QStringLiteral("gt/") + QLatin1String(t) + QStringLiteral(".json"))));
        testing::CliRun r = runCli({QStringLiteral("project"), QStringLiteral("import-truth"), p, QStringLiteral("--gt-dir"), dir.filePath(QStringLiteral("gt"))});
        QVERIFY2(r.exitCode == 0, r.err.constData());

        r = runCli({QStringLiteral("detect"), take("13_30"), QStringLiteral("--method"), QStringLiteral("library"), QStringLiteral("--library"), p,
                    QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QStringLiteral("method")).toString(), QStringLiteral("library"));
        const QJsonArray candidates = o.value(QStringLiteral("candidates")).toArray();
        const QJsonArray clips = o.value(QStringLiteral("clips")).toArray();
        QCOMPARE(clips.size(), candidates.size() + 1);
        QStringList labels;
        for (int i = 0; i < clips.size(); ++i) {
            const QJsonObject c = clips.at(i).toObject();
            QVERIFY(c.contains(QStringLiteral("first")) && c.contains(QStringLiteral("last")) && c.contains(QStringLiteral("confidence")));
            QVERIFY(c.value(QStringLiteral("label")).isString() || c.value(QStringLiteral("label")).isNull());
            if (i > 0)
                QCOMPARE(c.value(QStringLiteral("first")).toInt(), candidates.at(i - 1).toObject().value(QStringLiteral("frame")).toInt());
            labels << c.value(QStringLiteral("label")).toString();
        }
        QVERIFY2(labels.contains(QStringLiteral("Twist")) && labels.contains(QStringLiteral("Squat")), qPrintable(labels.join(QLatin1Char(' '))));

        r = runCli({QStringLiteral("project"), QStringLiteral("detect"), p, QStringLiteral("--method"), QStringLiteral("library")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonArray takes = projectShow(p).value(QStringLiteral("takes")).toArray();
        // The curated takes keep their cuts; 13_30 gets candidates and labels.
        QCOMPARE(takes.at(0).toObject().value(QStringLiteral("confirmedCuts")).toInt(), 5);
        const QJsonObject t = takes.at(2).toObject();
        QCOMPARE(t.value(QStringLiteral("confirmedCuts")).toInt(), 0);
        QCOMPARE(t.value(QStringLiteral("cuts")).toArray().size(), candidates.size());
        int labelled = 0, suggested = 0;
        for (const QJsonValue &v : t.value(QStringLiteral("clips")).toArray()) {
            const QJsonObject c = v.toObject();
            const QString label = c.value(QStringLiteral("label")).toString();
            labelled += label.isEmpty() ? 0 : 1;
            // project show names each clip's suggestion; the label project detect set is it.
            if (c.contains(QStringLiteral("suggestion"))) {
                const QJsonObject s = c.value(QStringLiteral("suggestion")).toObject();
                QCOMPARE(s.value(QStringLiteral("label")).toString(), label);
                const double confidence = s.value(QStringLiteral("confidence")).toDouble(-1);
                QVERIFY2(confidence > 0 && confidence <= 1, qPrintable(QString::number(confidence)));
                ++suggested;
            }
        }
        QVERIFY(labelled >= 3);
        QCOMPARE(suggested, labelled);
        // Curated takes: labels typed (imported), never suggested.
        for (const QJsonValue &v : takes.at(0).toObject().value(QStringLiteral("clips")).toArray())
            QVERIFY(!v.toObject().contains(QStringLiteral("suggestion")));
    }

    /**
     * A clip keeps a label only when the label is its own (a window votes for it, and it is
     * distinctly nearer than any other): on the unlabelled 14_20 (never annotated), against the
     * three annotated takes, the clips of its middle (frames 1753-3624) are near none of their
     * labels distinctly enough and stay unknown, with confidence 0; every labelled clip has
     * confidence > 0.
     */
    void unsupportedLabelIsUnknown()
    {
        REQUIRE_CLI();
        QTemporaryDir dir;
        const QString p = makeProject(dir, {take("13_29"), take("13_30"), take("14_14")});
        QVERIFY(!p.isEmpty());
        testing::CliRun r = runCli({QStringLiteral("project"), QStringLiteral("import-truth"), p, QStringLiteral("--gt-dir"), kData + QStringLiteral("/groundtruth")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        r = runCli({QStringLiteral("detect"), take("14_20"), QStringLiteral("--method"), QStringLiteral("library"), QStringLiteral("--library"), p,
                    QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonArray clips = QJsonDocument::fromJson(r.out).object().value(QStringLiteral("clips")).toArray();
        QVERIFY(clips.size() >= 4);
        int unknownMiddle = 0;
        for (const QJsonValue &v : clips) {
            const QJsonObject c = v.toObject();
            const bool labelled = c.value(QStringLiteral("label")).isString();
            QCOMPARE(c.value(QStringLiteral("confidence")).toDouble() > 0, labelled);
            if (c.value(QStringLiteral("first")).toInt() >= 1753 && c.value(QStringLiteral("last")).toInt() <= 3624 && !labelled)
                ++unknownMiddle;
        }
        QCOMPARE(unknownMiddle, 3);
    }

    /**
     * A performer the library knows, doing exercises it does not: 86_09 cut at its cut 2160 (the
     * one nearest its middle, as loso.py --folds half), one half curated with the three mocap6
     * takes, the other proposed: its exercises the curated half lacks stay unlabelled and its
     * walk keeps its label.
     * - Curated first half (walk, look_around), proposed second (clap, stand_and_clap, walk): the
     *   clapping is nearer other performers' squats and jogs than anything of this performer's,
     *   and more than half the take. The threshold is measured on the samples the performer's own
     *   takes match best (the walk): 1476 of 1510 frames stay unlabelled (with the median over
     *   every sample, none).
     * - Curated second half, proposed first: the look-around is nearest the performer's own clap
     *   and more than half the take, so it moves even that median (threshold 44, 336 of 1140
     *   frames left); the separation of the curated half's own exercises (18) bounds it: 1140.
     */
    void knownPerformerKeepsUnknownExercisesUnknown_data()
    {
        QTest::addColumn<int>("curated");
        QTest::addColumn<QByteArray>("curatedTruth");
        QTest::addColumn<int>("unknownFirst");
        QTest::addColumn<int>("unknownEnd");
        QTest::addColumn<int>("walkFirst");
        QTest::addColumn<int>("walkEnd");
        // Each half's truth in its own frames: walk 0-1019, look_around 1020-2159 | clap 0-669, stand_and_clap 670-1509, walk 1510-2633.
        QTest::newRow("second half, first curated")
            << 1
            << QByteArray(R"({"take": "86_09_1", "fps": 120, "frames": 2160, "cuts": [1020],
                "segments": [{"start": 0, "end": 1019, "label": "walk"}, {"start": 1020, "end": 2159, "label": "look_around"}]})")
            << 0 << 1510 << 1510 << 2634;
        QTest::newRow("first half, second curated")
            << 2
            << QByteArray(R"({"take": "86_09_2", "fps": 120, "frames": 2634, "cuts": [670, 1510],
                "segments": [{"start": 0, "end": 669, "label": "clap"}, {"start": 670, "end": 1509, "label": "stand_and_clap"},
                             {"start": 1510, "end": 2633, "label": "walk"}]})")
            << 1020 << 2160 << 0 << 1020;
    }

    void knownPerformerKeepsUnknownExercisesUnknown()
    {
        REQUIRE_CLI();
        QFETCH(int, curated);
        QFETCH(QByteArray, curatedTruth);
        QFETCH(int, unknownFirst);
        QFETCH(int, unknownEnd);
        QFETCH(int, walkFirst);
        QFETCH(int, walkEnd);
        QTemporaryDir dir;
        const QString halves = dir.filePath(QStringLiteral("halves"));
        testing::CliRun r = runCli({QStringLiteral("export"), kData + QStringLiteral("/cmu/asf_amc/86_09.amc"), QStringLiteral("--cuts"), QStringLiteral("2160"),
                                    QStringLiteral("--out"), halves, QStringLiteral("--template"), QStringLiteral("{take}_{index}")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QString curatedName = QStringLiteral("86_09_%1").arg(curated), proposedName = QStringLiteral("86_09_%1").arg(3 - curated);
        const QString p = makeProject(dir, {take("13_29"), take("13_30"), take("14_14"), halves + QLatin1Char('/') + curatedName + QStringLiteral(".bvh")});
        QVERIFY(!p.isEmpty());
        const QString gt = dir.filePath(QStringLiteral("gt"));
        QVERIFY(QDir().mkpath(gt));
        for (const char *t : {"13_29", "13_30", "14_14"})
            QVERIFY(QFile::copy(kData + QStringLiteral("/groundtruth/") + QLatin1String(t) + QStringLiteral(".json"),
                                gt + QLatin1Char('/') + QLatin1String(t) + QStringLiteral(".json")));
        QFile half(gt + QLatin1Char('/') + curatedName + QStringLiteral(".json"));
        QVERIFY(half.open(QIODevice::WriteOnly));
        half.write(curatedTruth);
        half.close();
        r = runCli({QStringLiteral("project"), QStringLiteral("import-truth"), p, QStringLiteral("--gt-dir"), gt});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        r = runCli({QStringLiteral("detect"), halves + QLatin1Char('/') + proposedName + QStringLiteral(".bvh"), QStringLiteral("--method"),
                    QStringLiteral("library"), QStringLiteral("--library"), p, QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        int unknownLeft = 0, walkRight = 0;
        QString clips;
        for (const QJsonValue &v : QJsonDocument::fromJson(r.out).object().value(QStringLiteral("clips")).toArray()) {
            const QJsonObject c = v.toObject();
            const QString label = c.value(QStringLiteral("label")).toString();
            const int a = c.value(QStringLiteral("first")).toInt(), b = c.value(QStringLiteral("last")).toInt();
            clips += QStringLiteral("%1-%2 %3; ").arg(a).arg(b).arg(label.isEmpty() ? QStringLiteral("unknown") : label);
            for (int f = a; f <= b; ++f) {
                unknownLeft += f >= unknownFirst && f < unknownEnd && label.isEmpty();
                walkRight += f >= walkFirst && f < walkEnd && label == QLatin1String("walk");
            }
        }
        QVERIFY2(unknownLeft >= 0.9 * (unknownEnd - unknownFirst), qPrintable(clips));
        QVERIFY2(walkRight >= 0.9 * (walkEnd - walkFirst), qPrintable(clips));
    }

    /** A library without a curated take: a clear message and the change-point detector's cuts. */
    void libraryWithoutCuratedTake()
    {
        REQUIRE_CLI();
        QTemporaryDir dir;
        const QString p = makeProject(dir, {take("13_29")});
        QVERIFY(!p.isEmpty());
        testing::CliRun r = runCli({QStringLiteral("detect"), take("13_30"), QStringLiteral("--method"), QStringLiteral("library"), QStringLiteral("--library"), p,
                                    QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(r.err.contains("no curated take") && r.err.contains("change-point detector"), r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QStringLiteral("method")).toString(), QStringLiteral("changepoint"));
        QCOMPARE(o.value(QStringLiteral("candidates")).toArray().size(), 4);
        QVERIFY(!o.contains(QStringLiteral("clips")));

        r = runCli({QStringLiteral("detect"), take("13_30"), QStringLiteral("--method"), QStringLiteral("library")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("--library"));
        r = runCli({QStringLiteral("project"), QStringLiteral("detect"), p, QStringLiteral("--method"), QStringLiteral("library")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(r.err.contains("no curated take"));
    }

    /** evaluate --method library --cross-validate prints the library and changepoint rows per take and pooled. */
    void evaluateCrossValidate()
    {
        REQUIRE_CLI();
        const testing::CliRun r = runCli({QStringLiteral("evaluate"), QStringLiteral("--gt-dir"), kData + QStringLiteral("/groundtruth"), QStringLiteral("--take-dir"),
                                          kData + QStringLiteral("/cmu/bvh"), QStringLiteral("--method"), QStringLiteral("library"),
                                          QStringLiteral("--cross-validate"), QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QStringLiteral("takes")).toArray().size(), 3);
        const QJsonObject lib = o.value(QStringLiteral("pooled")).toObject().value(QStringLiteral("library")).toObject();
        QCOMPARE(lib.value(QStringLiteral("tol0.5")).toObject().value(QStringLiteral("matched")).toInt(), 14);
        QVERIFY(lib.value(QStringLiteral("knownFrameAccuracy")).toDouble() >= 0.90);
        QCOMPARE(lib.value(QStringLiteral("unknownFramesUnlabelledShare")).toDouble(), 1.0);
        QVERIFY(o.value(QStringLiteral("pooled")).toObject().contains(QStringLiteral("changepoint")));
        const testing::CliRun bad = runCli({QStringLiteral("evaluate"), QStringLiteral("--gt-dir"), kData + QStringLiteral("/groundtruth"), QStringLiteral("--take-dir"),
                                            kData + QStringLiteral("/cmu/bvh"), QStringLiteral("--method"), QStringLiteral("library")});
        QCOMPARE(bad.exitCode, 1);
        QVERIFY(bad.err.contains("--cross-validate"));
    }
};

QTEST_GUILESS_MAIN(TestLibrary)
#include "tst_library.moc"
