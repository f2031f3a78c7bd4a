// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's detector on real takes: golden candidates of CMU 13_29 with the
// default parameters, 30 vs 120 fps of the same take, and the candidate JSON of the
// annotated takes for ../shared/tools/score_cuts.py (written to the build dir).
#include "analysis/featureextractor.h"
#include "analysis/swingdetector.h"
#include "io/takereader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using namespace mocapcut;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);
const QString kGolden = kData + QStringLiteral("/golden/13_29_swing_default.json");

FeatureSignal features(const Take &take)
{
    FeatureSignal s;
    const BoneMapResult map = detectBoneMap(take.skeleton);
    if (!map.ok() || !computeFeatures(take, map.map, s))
        qFatal("features failed: %s", qPrintable(map.message));
    return s;
}

Take load(const QString &path)
{
    Take take;
    LoadError error;
    if (!readTake(path, take, error))
        qFatal("%s", qPrintable(error.toString()));
    return take;
}

QString kindName(Candidate::Kind k)
{
    return k == Candidate::Kind::Maximum ? QStringLiteral("max") : k == Candidate::Kind::Minimum ? QStringLiteral("min") : QStringLiteral("score");
}

/** The JSON `mocapcut-cli detect --json` prints (the subset score_cuts.py and the golden file need). */
QJsonObject toJson(const QString &file, const FeatureSignal &s, const DetectionParams &p, const CandidateList &cands)
{
    QJsonArray list;
    for (const Candidate &c : cands)
        list.append(QJsonObject{{QStringLiteral("frame"), c.frame}, {QStringLiteral("kind"), kindName(c.kind)},
                                {QStringLiteral("swingLeft"), double(c.swingLeft)}, {QStringLiteral("swingRight"), double(c.swingRight)},
                                {QStringLiteral("ratio"), double(c.ratio)}});
    return QJsonObject{{QStringLiteral("file"), file}, {QStringLiteral("frames"), s.frameCount},
                       {QStringLiteral("frameTime"), s.frameTime}, {QStringLiteral("method"), QStringLiteral("swing")},
                       {QStringLiteral("params"), QJsonObject{{QStringLiteral("param"), p.param}, {QStringLiteral("cutoffHz"), p.cutoffHz}}},
                       {QStringLiteral("candidates"), list}};
}

/** Every 4th row, 4x the frame time: the same motion as a 30 fps take. */
Take downsampled(const Take &t, int step)
{
    Take out = t;
    const int ch = t.motion.channelCount();
    const int n = (t.motion.frameCount() + step - 1) / step;
    std::vector<float> data(size_t(n) * size_t(ch));
    for (int f = 0; f < n; ++f)
        std::copy(t.motion.row(f * step), t.motion.row(f * step) + ch, data.begin() + std::ptrdiff_t(f) * ch);
    out.motion.assign(std::move(data), n, ch, t.motion.frameTime() * step);
    return out;
}

} // namespace

class TestSwingGolden : public QObject {
    Q_OBJECT
private slots:
    void golden()
    {
        const Take take = load(kData + QStringLiteral("/cmu/bvh/13_29.bvh"));
        const FeatureSignal s = features(take);
        const DetectionParams defaults;
        const DetectionOutput out = SwingDetector().detect(s, defaults);
        QVERIFY(!out.candidates.empty());
        if (qEnvironmentVariableIsSet("MOCAPCUT_UPDATE_GOLDEN")) {
            QFile f(kGolden);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write(QJsonDocument(toJson(QStringLiteral("cmu/bvh/13_29.bvh"), s, defaults, out.candidates)).toJson());
            QSKIP("golden file rewritten");
        }
        QFile f(kGolden);
        QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(kGolden));
        const QJsonObject golden = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(golden.value(QStringLiteral("params")).toObject().value(QStringLiteral("cutoffHz")).toDouble(), defaults.cutoffHz);
        QCOMPARE(golden.value(QStringLiteral("params")).toObject().value(QStringLiteral("param")).toDouble(), defaults.param);
        const QJsonArray expected = golden.value(QStringLiteral("candidates")).toArray();
        QCOMPARE(int(out.candidates.size()), int(expected.size()));
        for (int i = 0; i < expected.size(); ++i) {
            const QJsonObject e = expected[i].toObject();
            const Candidate &c = out.candidates[size_t(i)];
            QCOMPARE(c.frame, e.value(QStringLiteral("frame")).toInt());
            QCOMPARE(kindName(c.kind), e.value(QStringLiteral("kind")).toString());
            QVERIFY(std::abs(c.swingLeft - e.value(QStringLiteral("swingLeft")).toDouble()) < 1e-4);
            QVERIFY(std::abs(c.swingRight - e.value(QStringLiteral("swingRight")).toDouble()) < 1e-4);
            QVERIFY(std::abs(c.ratio - e.value(QStringLiteral("ratio")).toDouble()) < 1e-4);
            QVERIFY(c.ratio <= defaults.param);
            QCOMPARE(c.detector, QStringLiteral("swing"));
        }
        // The T-pose at frame 0 proposes nothing: no candidate in the first half second.
        QVERIFY(out.candidates.front().frame * s.frameTime > 0.5);
    }

    void sameTakeAt30And120Fps()
    {
        const Take take = load(kData + QStringLiteral("/cmu/bvh/13_29.bvh"));
        const DetectionParams p;
        const DetectionOutput a = SwingDetector().detect(features(take), p);
        const Take slow = downsampled(take, 4);
        QVERIFY(std::abs(slow.motion.frameTime() - 1 / 30.0) < 1e-4);
        const FeatureSignal s30 = features(slow);
        QCOMPARE(leadingReferenceFrames(s30), 1);
        const DetectionOutput b = SwingDetector().detect(s30, p);
        auto matched = [](const CandidateList &x, double tx, const CandidateList &y, double ty) {
            int n = 0;
            for (const Candidate &c : x) {
                bool found = false;
                for (const Candidate &d : y)
                    found = found || std::abs(c.frame * tx - d.frame * ty) <= 0.1;
                n += found ? 1 : 0;
            }
            return n;
        };
        const int ab = matched(a.candidates, take.motion.frameTime(), b.candidates, slow.motion.frameTime());
        const int ba = matched(b.candidates, slow.motion.frameTime(), a.candidates, take.motion.frameTime());
        qInfo("120 fps: %d candidates, 30 fps: %d; within 0.1 s: %d and %d", int(a.candidates.size()),
              int(b.candidates.size()), ab, ba);
        QVERIFY(ab >= 0.8 * double(a.candidates.size()));
        QVERIFY(ba >= 0.8 * double(b.candidates.size()));
    }

    void writeAnnotatedTakesForScoring()
    {
        // Candidates with default parameters for every annotated take; score with
        // python3 ../shared/tools/score_cuts.py --gt-dir tests/data/groundtruth --det-dir <build>/analysis-accuracy
        const QString outDir = QStringLiteral(MOCAPCUT_BINARY_DIR) + QStringLiteral("/analysis-accuracy");
        QVERIFY(QDir().mkpath(outDir));
        const QStringList truths = QDir(kData + QStringLiteral("/groundtruth")).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
        QVERIFY(truths.size() >= 3);
        for (const QString &g : truths) {
            const QString take = QFileInfo(g).completeBaseName();
            const QString bvh = kData + QStringLiteral("/cmu/bvh/") + take + QStringLiteral(".bvh");
            QVERIFY2(QFile::exists(bvh), qPrintable(bvh));
            const FeatureSignal s = features(load(bvh));
            const DetectionParams p;
            const DetectionOutput out = SwingDetector().detect(s, p);
            QFile f(outDir + QLatin1Char('/') + take + QStringLiteral(".json"));
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write(QJsonDocument(toJson(bvh, s, p, out.candidates)).toJson());
            qInfo("%s: %d candidates -> %s", qPrintable(take), int(out.candidates.size()), qPrintable(f.fileName()));
        }
    }
};

QTEST_GUILESS_MAIN(TestSwingGolden)
#include "tst_swinggolden.moc"
