// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of mocapcut-cli: runs the built executable (clirunner.h) on real
// takes and checks exit codes, JSON/CSV structure and error reporting.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "clirunner.h"

using mocapcut::testing::CliRun;
using mocapcut::testing::runCli;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);

QJsonObject parseObject(const QByteArray &bytes)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        qWarning("not a JSON object: %s", qPrintable(error.errorString()));
    return doc.object();
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        REQUIRE_CLI();
    }

    void versionAndHelp()
    {
        CliRun r = runCli({QStringLiteral("--version")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(QRegularExpression(QStringLiteral("^mocapcut-cli \\d+\\.\\d+\\.\\d+ \\((?:[0-9a-f]{7,}(?:-modified)?|unknown), \\w+\\)\\n$")).match(QString::fromUtf8(r.out)).hasMatch());
        r = runCli({QStringLiteral("--help")});
        QCOMPARE(r.exitCode, 0);
        for (const char *command : {"info", "detect", "features"})
            QVERIFY2(r.out.contains(command), command);
        QVERIFY(r.out.contains("--lang"));
        r = runCli({QStringLiteral("detect"), QStringLiteral("--help")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("--cutoff"));
        QVERIFY(r.out.contains("--jsonl"));
        // --lang is accepted (and stored for translations) anywhere before the command.
        r = runCli({QStringLiteral("--lang"), QStringLiteral("zh_CN"), QStringLiteral("--version")});
        QCOMPARE(r.exitCode, 0);
    }

    void langSwitchesMessages()
    {
        // Same usage error in English (LANG=C) and with --lang zh_CN: same exit code, other text.
        const QStringList args{QStringLiteral("detect"), QStringLiteral("--param"), QStringLiteral("3"), QStringLiteral("x.bvh")};
        const CliRun en = runCli(args);
        const CliRun zh = runCli(QStringList{QStringLiteral("--lang"), QStringLiteral("zh_CN")} + args);
        QCOMPARE(en.exitCode, 1);
        QCOMPARE(zh.exitCode, 1);
        QVERIFY(en.err.contains("--param must be a number from 0 to 1"));
        QVERIFY(zh.err.contains("--param"));
        QVERIFY(zh.err != en.err);
    }

    void chineseTableColumnsLineUp()
    {
        // The candidate table's header is translated; in a terminal a Chinese character is
        // two columns wide, so the header must be padded by display width to stay above the numbers.
        const CliRun zh = runCli({QStringLiteral("--lang"), QStringLiteral("zh_CN"), QStringLiteral("detect"),
                                  kData + QStringLiteral("/cmu/bvh/13_29.bvh")});
        QCOMPARE(zh.exitCode, 0);
        const QStringList lines = QString::fromUtf8(zh.out).split(QLatin1Char('\n'));
        QVERIFY(lines.size() > 3);
        const QString header = lines.at(1);
        const QString firstRow = lines.at(2);
        QVERIFY2(header.contains(QRegularExpression(QStringLiteral("[\\x{4e00}-\\x{9fff}]"))), qPrintable(header));
        auto columns = [](const QString &s) {
            int w = 0;
            for (const QChar c : s)
                w += c.unicode() >= 0x2E80 ? 2 : 1;
            return w;
        };
        // Same field widths in the header and the rows, so the same display width.
        QCOMPARE(columns(header), columns(firstRow));
    }

    void badUsageExitsOne_data()
    {
        QTest::addColumn<QStringList>("args");
        const QString take = kData + QStringLiteral("/cmu/bvh/13_29.bvh");
        QTest::newRow("no command") << QStringList();
        QTest::newRow("unknown command") << QStringList{QStringLiteral("frobnicate"), take};
        QTest::newRow("unknown option") << QStringList{QStringLiteral("info"), QStringLiteral("--bogus"), take};
        QTest::newRow("info without file") << QStringList{QStringLiteral("info")};
        QTest::newRow("info with two files") << QStringList{QStringLiteral("info"), take, take};
        QTest::newRow("detect without file") << QStringList{QStringLiteral("detect"), QStringLiteral("--json")};
        QTest::newRow("param out of range") << QStringList{QStringLiteral("detect"), QStringLiteral("--param"), QStringLiteral("1.5"), take};
        QTest::newRow("param not a number") << QStringList{QStringLiteral("detect"), QStringLiteral("--param"), QStringLiteral("half"), take};
        QTest::newRow("negative cutoff") << QStringList{QStringLiteral("detect"), QStringLiteral("--cutoff"), QStringLiteral("-1"), take};
        QTest::newRow("unknown method") << QStringList{QStringLiteral("detect"), QStringLiteral("--method"), QStringLiteral("nope"), take};
        QTest::newRow("option without value") << QStringList{QStringLiteral("detect"), take, QStringLiteral("--cutoff")};
    }
    void badUsageExitsOne()
    {
        QFETCH(QStringList, args);
        const CliRun r = runCli(args);
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.out.isEmpty());
        QVERIFY(r.err.startsWith("mocapcut-cli: "));
    }

    void infoOnCmuTake()
    {
        const QString take = kData + QStringLiteral("/cmu/bvh/13_29.bvh");
        const CliRun r = runCli({QStringLiteral("info"), take});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = parseObject(r.out);
        QCOMPARE(o.value(QStringLiteral("file")).toString(), take);
        QCOMPARE(o.value(QStringLiteral("format")).toString(), QStringLiteral("BVH"));
        QCOMPARE(o.value(QStringLiteral("frames")).toInt(), 4593);
        QVERIFY(std::abs(o.value(QStringLiteral("frameTime")).toDouble() - 1.0 / 120) < 1e-6);
        QCOMPARE(o.value(QStringLiteral("upAxis")).toString(), QStringLiteral("Y"));
        QVERIFY(o.value(QStringLiteral("warnings")).isArray());
        const QJsonArray joints = o.value(QStringLiteral("joints")).toArray();
        int animated = 0, channels = 0;
        for (const QJsonValue &v : joints) {
            const QJsonObject j = v.toObject();
            QVERIFY(j.contains(QStringLiteral("name")));
            QVERIFY(j.contains(QStringLiteral("parent")));
            QCOMPARE(j.value(QStringLiteral("offset")).toArray().size(), 3);
            animated += j.value(QStringLiteral("endSite")).toBool() ? 0 : 1;
            channels += j.value(QStringLiteral("channels")).toArray().size();
        }
        QCOMPARE(animated, 31);
        QCOMPARE(joints.first().toObject().value(QStringLiteral("name")).toString(), QStringLiteral("Hips"));
        QVERIFY(joints.first().toObject().value(QStringLiteral("parent")).isNull());
        QCOMPARE(joints.first().toObject().value(QStringLiteral("channels")).toArray().size(), 6);
        QCOMPARE(o.value(QStringLiteral("channels")).toInt(), channels);
        const QJsonObject map = o.value(QStringLiteral("boneMap")).toObject();
        QVERIFY(map.value(QStringLiteral("ok")).toBool());
        const QJsonObject bones = map.value(QStringLiteral("bones")).toObject();
        QCOMPARE(bones.size(), 9);
        QCOMPARE(bones.value(QStringLiteral("leftThigh")).toObject().value(QStringLiteral("from")).toString(), QStringLiteral("LeftUpLeg"));
        QCOMPARE(bones.value(QStringLiteral("leftThigh")).toObject().value(QStringLiteral("to")).toString(), QStringLiteral("LeftLeg"));
    }

    void infoOnAsfAmc()
    {
        const CliRun r = runCli({QStringLiteral("info"), kData + QStringLiteral("/cmu/asf_amc/02_01.amc")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = parseObject(r.out);
        QCOMPARE(o.value(QStringLiteral("format")).toString(), QStringLiteral("ASF/AMC"));
        QCOMPARE(o.value(QStringLiteral("frames")).toInt(), 343);
        QCOMPARE(o.value(QStringLiteral("channels")).toInt(), 90);
        const QJsonObject bones = o.value(QStringLiteral("boneMap")).toObject().value(QStringLiteral("bones")).toObject();
        QCOMPARE(bones.value(QStringLiteral("rightUpperArm")).toObject().value(QStringLiteral("from")).toString(), QStringLiteral("rhumerus"));
    }

    void infoReportsMissingBones()
    {
        // A Z-up single-frame skeleton: whatever the bone map finds, every bone has from/to or an error.
        const CliRun r = runCli({QStringLiteral("info"), kData + QStringLiteral("/bvh/threejs_pirouette_first3frames.bvh")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject bones = parseObject(r.out).value(QStringLiteral("boneMap")).toObject().value(QStringLiteral("bones")).toObject();
        QCOMPARE(bones.size(), 9);
        for (const QJsonValue &v : bones) {
            const QJsonObject b = v.toObject();
            QVERIFY((b.contains(QStringLiteral("from")) && b.contains(QStringLiteral("to"))) || b.contains(QStringLiteral("error")));
        }
    }

    /** --bone-map FILE.json (info's own output, edited) changes the map for info, features, detect and export. */
    void boneMapFile()
    {
        const QString take = kData + QStringLiteral("/cmu/bvh/13_29.bvh");
        const CliRun info = runCli({QStringLiteral("info"), take});
        QCOMPARE(info.exitCode, 0);
        QJsonObject map = parseObject(info.out).value(QStringLiteral("boneMap")).toObject();
        QJsonObject bones = map.value(QStringLiteral("bones")).toObject();
        bones.insert(QStringLiteral("central"), QJsonObject{{QStringLiteral("from"), QStringLiteral("Hips")}, {QStringLiteral("to"), QStringLiteral("Neck1")}});
        map.insert(QStringLiteral("bones"), bones);
        QTemporaryDir dir;
        QFile file(dir.filePath(QStringLiteral("neck.json")));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(QJsonDocument(QJsonObject{{QStringLiteral("boneMap"), map}}).toJson());
        file.close();
        const QStringList mapArgs{QStringLiteral("--bone-map"), file.fileName()};

        const CliRun mapped = runCli(QStringList{QStringLiteral("info"), take} + mapArgs);
        QCOMPARE(mapped.exitCode, 0);
        const QJsonObject central = parseObject(mapped.out).value(QStringLiteral("boneMap")).toObject()
                                        .value(QStringLiteral("bones")).toObject().value(QStringLiteral("central")).toObject();
        QCOMPARE(central.value(QStringLiteral("to")).toString(), QStringLiteral("Neck1"));
        QCOMPARE(parseObject(mapped.out).value(QStringLiteral("boneMap")).toObject().value(QStringLiteral("style")).toString(), QStringLiteral("override"));

        const CliRun plain = runCli({QStringLiteral("detect"), take, QStringLiteral("--json")});
        const CliRun byHand = runCli(QStringList{QStringLiteral("detect"), take, QStringLiteral("--json")} + mapArgs);
        QCOMPARE(byHand.exitCode, 0);
        QVERIFY(parseObject(plain.out).value(QStringLiteral("candidates")) != parseObject(byHand.out).value(QStringLiteral("candidates")));
        const CliRun features = runCli(QStringList{QStringLiteral("features"), take} + mapArgs);
        QCOMPARE(features.exitCode, 0);
        QVERIFY(features.out != runCli({QStringLiteral("features"), take}).out);
        const CliRun exported = runCli(QStringList{QStringLiteral("export"), take, QStringLiteral("--out"), dir.filePath(QStringLiteral("clips"))} + mapArgs);
        QCOMPARE(exported.exitCode, 0);

        // A broken file stops every verb with its name; a joint the take lacks is named too.
        QFile broken(dir.filePath(QStringLiteral("broken.json")));
        QVERIFY(broken.open(QIODevice::WriteOnly));
        broken.write("{ \"central\": ");
        broken.close();
        for (const QString &verb : {QStringLiteral("info"), QStringLiteral("detect"), QStringLiteral("features"), QStringLiteral("export")}) {
            QStringList args{verb, take, QStringLiteral("--bone-map"), broken.fileName()};
            if (verb == QLatin1String("export"))
                args << QStringLiteral("--out") << dir.filePath(QStringLiteral("x"));
            const CliRun r = runCli(args);
            QVERIFY2(r.exitCode == 2, qPrintable(verb));
            QVERIFY2(r.err.contains("broken.json"), r.err.constData());
        }
        bones.insert(QStringLiteral("leftShin"), QJsonObject{{QStringLiteral("from"), QStringLiteral("LeftLeg")}, {QStringLiteral("to"), QStringLiteral("LeftAnkle")}});
        map.insert(QStringLiteral("bones"), bones);
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(QJsonDocument(QJsonObject{{QStringLiteral("boneMap"), map}}).toJson());
        file.close();
        const CliRun missing = runCli(QStringList{QStringLiteral("detect"), take} + mapArgs);
        QCOMPARE(missing.exitCode, 2);
        QVERIFY2(missing.err.contains("LeftAnkle"), missing.err.constData());
    }

    void detectJson()
    {
        const QString take = kData + QStringLiteral("/cmu/bvh/13_29.bvh");
        const CliRun r = runCli({QStringLiteral("detect"), take, QStringLiteral("--method"), QStringLiteral("swing"), QStringLiteral("--json"),
                                 QStringLiteral("--param"), QStringLiteral("0.4"), QStringLiteral("--cutoff"), QStringLiteral("1.5")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.err.isEmpty());
        const QJsonObject o = parseObject(r.out);
        for (const char *key : {"file", "frames", "frameTime", "method", "params", "candidates", "timing"})
            QVERIFY2(o.contains(QLatin1String(key)), key);
        QCOMPARE(o.value(QStringLiteral("file")).toString(), take);
        QCOMPARE(o.value(QStringLiteral("method")).toString(), QStringLiteral("swing"));
        const int frames = o.value(QStringLiteral("frames")).toInt();
        QCOMPARE(frames, 4593);
        const QJsonObject params = o.value(QStringLiteral("params")).toObject();
        QCOMPARE(params.value(QStringLiteral("param")).toDouble(), 0.4);
        QCOMPARE(params.value(QStringLiteral("cutoffHz")).toDouble(), 1.5);
        const QJsonObject timing = o.value(QStringLiteral("timing")).toObject();
        QVERIFY(timing.value(QStringLiteral("loadMs")).toDouble() > 0);
        QVERIFY(timing.value(QStringLiteral("analysisMs")).toDouble() > 0);
        const QJsonArray candidates = o.value(QStringLiteral("candidates")).toArray();
        QVERIFY(candidates.size() >= 5);
        int previous = -1;
        for (const QJsonValue &v : candidates) {
            const QJsonObject c = v.toObject();
            for (const char *key : {"frame", "kind", "swingLeft", "swingRight", "ratio"})
                QVERIFY2(c.contains(QLatin1String(key)), key);
            const int frame = c.value(QStringLiteral("frame")).toInt();
            QVERIFY(frame > previous);
            QVERIFY(frame >= 0 && frame < frames);
            previous = frame;
            const QString kind = c.value(QStringLiteral("kind")).toString();
            QVERIFY(kind == QLatin1String("max") || kind == QLatin1String("min"));
            const double l = c.value(QStringLiteral("swingLeft")).toDouble(), rr = c.value(QStringLiteral("swingRight")).toDouble();
            const double ratio = c.value(QStringLiteral("ratio")).toDouble();
            // The swing rule: ratio = min/max <= param.
            QVERIFY(std::abs(ratio - std::min(l, rr) / std::max(l, rr)) < 1e-4);
            QVERIFY(ratio <= 0.4 + 1e-6);
        }
        // A smaller param proposes no more candidates (the rule only gets stricter).
        const CliRun strict = runCli({QStringLiteral("detect"), take, QStringLiteral("--json"), QStringLiteral("--param"), QStringLiteral("0.1"),
                                      QStringLiteral("--cutoff"), QStringLiteral("1.5")});
        QCOMPARE(strict.exitCode, 0);
        QVERIFY(parseObject(strict.out).value(QStringLiteral("candidates")).toArray().size() < candidates.size());
    }

    /**
     * Swings belong to the swing rule's extrema: the other detectors' scored cuts have none, so
     * the table shows a dash and the JSON leaves them out; the kind column is in the language of
     * the messages (the JSON keeps its ids).
     */
    void detectSwingsOnlyForTheSwingRule()
    {
        const QString take = kData + QStringLiteral("/cmu/bvh/13_29.bvh");
        CliRun r = runCli({QStringLiteral("detect"), take, QStringLiteral("--method"), QStringLiteral("changepoint"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray candidates = parseObject(r.out).value(QStringLiteral("candidates")).toArray();
        QVERIFY(candidates.size() >= 3);
        for (const QJsonValue &v : candidates) {
            const QJsonObject c = v.toObject();
            QCOMPARE(c.value(QStringLiteral("kind")).toString(), QStringLiteral("score"));
            QVERIFY(!c.contains(QStringLiteral("swingLeft")) && !c.contains(QStringLiteral("swingRight")));
            QVERIFY(c.value(QStringLiteral("score")).isDouble() && c.value(QStringLiteral("ratio")).isDouble());
        }
        r = runCli({QStringLiteral("detect"), take, QStringLiteral("--method"), QStringLiteral("changepoint")});
        QCOMPARE(r.exitCode, 0);
        const QList<QByteArray> rows = r.out.split('\n');
        QVERIFY(rows.size() > 3);
        QVERIFY2(rows[2].contains("score") && rows[2].count("\u2014") == 2 && !rows[2].contains("0.000"), r.out.constData());
        r = runCli({QStringLiteral("detect"), take, QStringLiteral("--method"), QStringLiteral("swing")});
        QVERIFY2(!r.out.contains("\u2014") && r.out.split('\n')[2].contains('.'), r.out.constData());

        const CliRun zh = runCli({QStringLiteral("--lang"), QStringLiteral("zh_CN"), QStringLiteral("detect"), take,
                                  QStringLiteral("--method"), QStringLiteral("changepoint")});
        QCOMPARE(zh.exitCode, 0);
        const QString row = QString::fromUtf8(zh.out.split('\n')[2]);
        QVERIFY2(!row.contains(QStringLiteral("score")) && row.contains(QStringLiteral("\u5f97\u5206")), qPrintable(row));
    }

    void detectTable()
    {
        const CliRun r = runCli({QStringLiteral("detect"), kData + QStringLiteral("/cmu/bvh/13_29.bvh")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.startsWith("13_29.bvh: 4593 frames"));
        QVERIFY(r.out.count('\n') > 5);
    }

    void detectSeveralFilesSkipsBrokenOne()
    {
        const QString good1 = kData + QStringLiteral("/cmu/bvh/13_29.bvh");
        const QString good2 = kData + QStringLiteral("/cmu/asf_amc/02_05.amc");
        const QString broken = kData + QStringLiteral("/broken/amc_nan.amc");
        const CliRun r = runCli({QStringLiteral("detect"), QStringLiteral("--jsonl"), good1, broken, good2});
        QCOMPARE(r.exitCode, 2);
        const QList<QByteArray> lines = r.out.trimmed().split('\n');
        QCOMPARE(lines.size(), 2);
        QCOMPARE(parseObject(lines[0]).value(QStringLiteral("file")).toString(), good1);
        QCOMPARE(parseObject(lines[1]).value(QStringLiteral("file")).toString(), good2);
        QCOMPARE(parseObject(lines[1]).value(QStringLiteral("frames")).toInt(), 1854);
        QVERIFY(r.err.startsWith(broken.toUtf8() + ':'));
        QCOMPARE(r.err.count('\n'), 1);
    }

    void featuresCsv()
    {
        const CliRun r = runCli({QStringLiteral("features"), kData + QStringLiteral("/cmu/bvh/13_29.bvh"), QStringLiteral("--csv")});
        QCOMPARE(r.exitCode, 0);
        const QList<QByteArray> lines = r.out.trimmed().split('\n');
        QCOMPARE(lines.size(), 4593 + 1);
        QCOMPARE(lines[0], QByteArray("frame,leftUpperArm,leftForearm,rightUpperArm,rightForearm,leftThigh,leftShin,rightThigh,rightShin,Q,filteredQ"));
        for (int i = 1; i < lines.size(); ++i) {
            const QList<QByteArray> cells = lines[i].split(',');
            QCOMPARE(cells.size(), 11);
            QCOMPARE(cells[0].toInt(), i - 1);
            double sumSquares = 0;
            for (int k = 1; k <= 8; ++k) {
                bool ok = false;
                const double angle = cells[k].toDouble(&ok);
                QVERIFY(ok && angle >= 0.0 && angle <= 180.0);
                sumSquares += angle * angle;
            }
            // Q = ||theta||, in degrees like the angles.
            QVERIFY(std::abs(std::sqrt(sumSquares) - cells[9].toDouble()) < 1e-3 * std::max(1.0, cells[9].toDouble()));
            bool ok = false;
            cells[10].toDouble(&ok);
            QVERIFY(ok);
        }
    }

    void brokenFileExitsTwo_data()
    {
        QTest::addColumn<QString>("command");
        QTest::addColumn<int>("line");
        QTest::addColumn<int>("column");
        QTest::newRow("info, letters in a number") << "info" << 57 << 8;
        QTest::newRow("detect, letters in a number") << "detect" << 57 << 8;
        QTest::newRow("features, letters in a number") << "features" << 57 << 8;
    }
    void brokenFileExitsTwo()
    {
        QFETCH(QString, command);
        QFETCH(int, line);
        QFETCH(int, column);
        // An AMC needs its .asf beside it: copy a broken AMC next to a good skeleton.
        QTemporaryDir dir;
        QVERIFY(QFile::copy(kData + QStringLiteral("/cmu/asf_amc/02.asf"), dir.filePath(QStringLiteral("02.asf"))));
        const QString amc = dir.filePath(QStringLiteral("02_99.amc"));
        QVERIFY(QFile::copy(kData + QStringLiteral("/broken/amc_letters_in_number.amc"), amc));
        const CliRun r = runCli({command, amc});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.out.isEmpty());
        const QString expected = QStringLiteral("%1:%2:%3: ").arg(amc).arg(line).arg(column);
        QVERIFY2(QString::fromUtf8(r.err).startsWith(expected), r.err.constData());
    }

    /** FBX and glTF go through every verb that reads a take; broken ones exit 2 with Assimp's reason. */
    void fbxAndGltfTakes()
    {
        const QString fbx = kData + QStringLiteral("/formats/cmu_13_29_first6s_blender.fbx");
        const QString glb = kData + QStringLiteral("/formats/cmu_13_29_first6s_blender.glb");
        CliRun r = runCli({QStringLiteral("info"), fbx});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject info = parseObject(r.out);
        QCOMPARE(info.value(QStringLiteral("format")).toString(), QStringLiteral("FBX"));
        QCOMPARE(info.value(QStringLiteral("frames")).toInt(), 721);
        QVERIFY(info.value(QStringLiteral("boneMap")).toObject().value(QStringLiteral("ok")).toBool());
        r = runCli({QStringLiteral("detect"), QStringLiteral("--json"), glb});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(!parseObject(r.out).isEmpty());
        r = runCli({QStringLiteral("features"), glb});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out.count('\n'), 721); // header + 720 frames

        QTemporaryDir dir;
        r = runCli({QStringLiteral("export"), glb, QStringLiteral("--out"), dir.path(), QStringLiteral("--cuts"), QStringLiteral("240,480"),
                    QStringLiteral("--format"), QStringLiteral("glb"), QStringLiteral("--one-file"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject manifest = parseObject(r.out);
        QCOMPARE(manifest.value(QStringLiteral("format")).toString(), QStringLiteral("glb"));
        QCOMPARE(manifest.value(QStringLiteral("clips")).toArray().size(), 3);
        QVERIFY(QFile::exists(dir.filePath(QStringLiteral("cmu_13_29_first6s_blender.glb"))));
        QCOMPARE(runCli({QStringLiteral("export"), glb, QStringLiteral("--out"), dir.path(), QStringLiteral("--one-file")}).exitCode, 1);
        r = runCli({QStringLiteral("export"), glb, QStringLiteral("--out"), dir.path(), QStringLiteral("--format"), QStringLiteral("obj")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--format must be one of bvh, glb (or gltf), fbx, not 'obj'"), r.err.constData());
        // FBX: the same clips, one file, an animation stack per clip named after the clip.
        QTemporaryDir fbxDir;
        r = runCli({QStringLiteral("export"), glb, QStringLiteral("--out"), fbxDir.path(), QStringLiteral("--cuts"), QStringLiteral("240,480"),
                    QStringLiteral("--format"), QStringLiteral("fbx"), QStringLiteral("--one-file"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject fbxManifest = parseObject(r.out);
        QCOMPARE(fbxManifest.value(QStringLiteral("format")).toString(), QStringLiteral("fbx"));
        QCOMPARE(fbxManifest.value(QStringLiteral("clips")).toArray().size(), 3);
        QCOMPARE(fbxManifest.value(QStringLiteral("clips")).toArray().at(1).toObject().value(QStringLiteral("animation")).toString(),
                 QStringLiteral("clip_2"));
        const QString oneFbx = fbxDir.filePath(QStringLiteral("cmu_13_29_first6s_blender.fbx"));
        r = runCli({QStringLiteral("info"), oneFbx, QStringLiteral("--animation"), QStringLiteral("2")});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(parseObject(r.out).value(QStringLiteral("frames")).toInt(), 240);
        r = runCli({QStringLiteral("export"), QStringLiteral("--help")});
        QVERIFY2(r.out.simplified().contains("bvh, glb (binary glTF 2.0; gltf means the same) or fbx (binary FBX 7.4)"), r.out.constData()); // the help lists the format

        const QString project = dir.filePath(QStringLiteral("p.mocapcut"));
        QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("new"), project}).exitCode, 0);
        QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("add"), project, fbx}).exitCode, 0);
        // The GLB copy of the same take is told apart from the FBX one by its format.
        r = runCli({QStringLiteral("project"), QStringLiteral("add"), project, glb, QStringLiteral("--no-detect")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.startsWith("cmu_13_29_first6s_blender (GLB): "), r.out.constData());

        const QString broken = kData + QStringLiteral("/broken/glb_bad_json.glb");
        r = runCli({QStringLiteral("info"), broken});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.startsWith(broken.toUtf8() + ": not a readable glTF file (cut short or damaged?): GLTF: JSON parse error"), r.err.constData());
        r = runCli({QStringLiteral("info"), kData + QStringLiteral("/formats/no_animation.gltf")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("no animation in no_animation.gltf"), r.err.constData());
    }

    void brokenBvhExitsTwoWithLocation()
    {
        // Whatever the BVH corpus holds, a truncated real take must fail with file:line:col.
        QTemporaryDir dir;
        QFile in(kData + QStringLiteral("/cmu/bvh/13_29.bvh"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QByteArray text = in.read(200000);
        text.chop(text.size() - text.lastIndexOf(' ')); // cut mid-row
        const QString path = dir.filePath(QStringLiteral("cut.bvh"));
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(text);
        out.close();
        const CliRun r = runCli({QStringLiteral("info"), path});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(QRegularExpression(QStringLiteral("^%1:\\d+:\\d+: .+\\n$").arg(QRegularExpression::escape(path)))
                     .match(QString::fromUtf8(r.err)).hasMatch(),
                 r.err.constData());
    }

    void missingFileExitsTwo()
    {
        const CliRun r = runCli({QStringLiteral("info"), kData + QStringLiteral("/does_not_exist.bvh")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.startsWith((kData + QStringLiteral("/does_not_exist.bvh: ")).toUtf8()));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
