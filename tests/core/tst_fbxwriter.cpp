// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the FBX clip export: files written by FbxWriter (directly and through ClipExporter)
// are read back by Assimp (readTake, and the mocapcut-import helper) and must give the source
// take's joint positions and bone angles at every frame (bone angles within 0.01°, after the
// writer's key reduction), for every take in tests/data, in both layouts, with loop ranges and
// seam blends; their size is compared with the GLB of the same clips, and they name their
// animation stacks as the file names are sanitised.
#include "analysis/bonemap.h"
#include "analysis/featureextractor.h"
#include "analysis/forwardkinematics.h"
#include "io/assimpimportprocess.h"
#include "io/assimpreader.h"
#include "io/clipexporter.h"
#include "io/fbxwriter.h"
#include "io/gltfwriter.h"
#include "io/seamblend.h"
#include "io/takereader.h"
#include "takecomparison.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <QtEndian>
#include <cmath>
#include <cstring>
#include <vector>

using namespace mocapcut;
using mocapcut::testing::compareTakes;
using mocapcut::testing::pose;
using mocapcut::testing::TakeDifference;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);
const QString kShortTake = kData + QStringLiteral("/formats/cmu_13_29_first6s.bvh");
/** Round trips export at most this many frames of a take (the longest CMU takes have 4000+). */
constexpr int kMaxFrames = 1500;

/** The size the FBX export is held to, next to the GLB of the same clips. */
constexpr double kTargetRatio = 1.2;

/**
 * The files that stay above kTargetRatio times their GLB, and the bound each is held to
 * instead: its measured ratio rounded up by about 1 %. An FBX is its key arrays (KeyTime
 * and KeyValueFloat, zlib-compressed) and records around them that the GLB has no
 * counterpart of: per joint a model, a node attribute and their connections (about 400
 * bytes), per clip and keyed joint a curve node (276 bytes, 96 of connections) and per curve
 * 340 bytes of records beside its keys (Default, KeyVer, KeyAttrFlags, KeyAttrDataFloat,
 * KeyAttrRefCount: the FBX SDK's and Blender's own writers write every one) and a 47-byte
 * connection, and per file 4.3 KB (header, global settings, definitions, documents): 63 KB
 * for a 38-joint CMU skeleton with one clip, 43 KB more for each further clip, against a few
 * hundred bytes of JSON per joint in the GLB. A take stays above kTargetRatio when those
 * records weigh more than 1.2 minus its key ratio times the GLB.
 *
 * The key arrays of these short takes cannot shrink enough to make room: their angles stray
 * from the line through their neighbouring frames by a median 0.05-0.09 degrees (0.009-0.015
 * for the tenth of the frames straying least), far beyond the 0.002 degrees a dropped key may
 * be off, so their moving curves keep 97-98 % of the frames; every key costs 5.1-5.3 bytes
 * of 64-bit time (frame ticks, which zlib barely shrinks at any level or strategy) and 2.5-2.8
 * of value, where the GLB stores 16 bytes of quaternion per joint and frame and one shared
 * time. tests/tools/fbx_size_breakdown.py shows both (--keys, --objects) on the files
 * MOCAPCUT_FBX_KEEP_DIR keeps; docs/FORMATS.md has the figures.
 */
const QHash<QString, double> kMeasuredBounds{
    // 2-4 frames of 3-25 joints: 10-44 KB of records, the GLB 1.7-9.2 KB in all.
    {QStringLiteral("bvh/biovision_spec_example__bvhio.bvh"), 5.26},
    {QStringLiteral("bvh/full_precision_frame_time__pybvh.bvh"), 6.82},
    {QStringLiteral("bvh/rotation_first_root__pybvh.bvh"), 6.12},
    {QStringLiteral("bvh/threejs_pirouette_first3frames.bvh"), 4.96},
    {QStringLiteral("formats/partial_keys.gltf"), 5.01},
    {QStringLiteral("formats/partial_keys_external.gltf"), 5.01},
    {QStringLiteral("formats/z_up_cm.dae"), 4.68},
    // One frame of 29 joints: 36 KB of records, a 9.9 KB GLB.
    {QStringLiteral("bvh/single_frame__pybvh_standard_skeleton.bvh"), 3.74},
    // 21 and 40 frames of 17 and 11 joints: 24 and 23 KB of records, 12 and 11 KB GLBs.
    {QStringLiteral("formats/animation_with_skeleton.fbx"), 2.06},
    {QStringLiteral("formats/huesitos.fbx"), 2.63},
    // 69 frames of 70 joints: 119 KB of records, an 85 KB GLB.
    {QStringLiteral("bvh/mixamo_style__bvh-python_test_freebvh.bvh"), 1.92},
    // 270 frames, 30 joints: key arrays 0.89x the GLB (90 % of the frames kept), so 1.2x would
    // leave 38 KB for 50 KB of records; without even the records Blender's importer does not
    // read (Default, KeyVer, the curve nodes' d|X/Y/Z, the models' Version, the scene info:
    // 10 KB) the file would still be 1.21x.
    {QStringLiteral("bvh/sfu_0005_Walking001__bvhtodeepmimic.bvh"), 1.31},
    // 343 and 173 frames of CMU ASF/AMC: key arrays 1.06x the GLB (90-91 % of the frames kept),
    // so 1.2x would leave 25 and 14 KB for the 64 KB of records.
    {QStringLiteral("cmu/asf_amc/02_01.amc"), 1.44},
    {QStringLiteral("cmu/asf_amc/02_03.amc"), 1.74},
};

/** Checks ratio against kTargetRatio, or the measured bound of what does not meet it (which must still not meet it). */
bool withinSizeBound(const QString &what, double ratio, double measuredBound, QString *why)
{
    if (measuredBound <= 0) {
        *why = QStringLiteral("%1: %2 x GLB, above %3").arg(what).arg(ratio).arg(kTargetRatio);
        return ratio < kTargetRatio;
    }
    if (ratio < kTargetRatio) {
        *why = QStringLiteral("%1 now meets %2 x GLB (%3): take its measured bound out").arg(what).arg(kTargetRatio).arg(ratio);
        return false;
    }
    *why = QStringLiteral("%1: %2 x GLB, above its measured %3").arg(what).arg(ratio).arg(measuredBound);
    return ratio < measuredBound;
}

/** The FBX bytes of the same skeleton with clips of one frame each: what the clips cost before their keys. */
qint64 fixedOverhead(const Take &take, int clips = 1)
{
    QList<AnimationClip> oneFrame;
    for (int i = 0; i < clips; ++i)
        oneFrame.append(AnimationClip{QStringLiteral("clip"), 0, 0});
    return FbxWriter::toFbx(take.skeleton, take.motion, oneFrame).size();
}

/**
 * With MOCAPCUT_FBX_KEEP_DIR set, the FBX written from a take and the GLB of the same clip are
 * copied there (named after the take), for tests/tools/fbx_size_breakdown.py to show where
 * their bytes go.
 */
void keepForInspection(const QString &fbx, const QString &take, const QByteArray &glb)
{
    const QString dir = qEnvironmentVariable("MOCAPCUT_FBX_KEEP_DIR");
    if (dir.isEmpty() || !QDir().mkpath(dir))
        return;
    const QString base = QDir(dir).filePath(QString(take).replace(QLatin1Char('/'), QLatin1Char('_')));
    QFile::remove(base + QStringLiteral(".fbx"));
    QFile::copy(fbx, base + QStringLiteral(".fbx"));
    QFile out(base + QStringLiteral(".glb"));
    if (out.open(QIODevice::WriteOnly))
        out.write(glb);
}

/** The largest distance of a joint from the first root in frame 0: the tolerance's yardstick. */
double sizeOf(const Take &take)
{
    const std::vector<Eigen::Vector3d> p = pose(take, 0);
    double size = 0;
    for (const Eigen::Vector3d &q : p)
        size = std::max(size, (q - p.front()).norm());
    return size > 0 ? size : 1.0;
}

/** Every take in tests/data that MocapCut reads, by path relative to it. */
QStringList everyTake()
{
    QStringList out;
    QDirIterator it(kData, {QStringLiteral("*.bvh"), QStringLiteral("*.amc"), QStringLiteral("*.fbx"), QStringLiteral("*.glb"),
                            QStringLiteral("*.gltf"), QStringLiteral("*.dae")},
                    QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = QDir(kData).relativeFilePath(it.next());
        if (!path.startsWith(QLatin1String("broken/")))
            out << path;
    }
    out.sort();
    return out;
}

/** "twist/turn" and "twist:turn" are sanitised to the same name: the stacks still get distinct names. */
CutList threeClips(int frames)
{
    return testing::threeClips(frames, {QStringLiteral("jumping jacks"), QStringLiteral("twist/turn"), QStringLiteral("twist:turn")});
}

/**
 * Walks the records of a binary FBX 7.4 file in [begin, end), checking that every record's
 * end offset lies inside its parent and that a parent's children end with a null record
 * exactly at its end. Collects the top-level record names; false with *why.
 */
bool walkRecords(const QByteArray &data, qsizetype begin, qsizetype end, int depth, QStringList *names, QString *why)
{
    qsizetype pos = begin;
    while (pos + 13 <= end) {
        quint32 header[3];
        std::memcpy(header, data.constData() + pos, 12);
        const quint32 recordEnd = qFromLittleEndian(header[0]);
        const quint32 propertyBytes = qFromLittleEndian(header[2]);
        const int nameLength = quint8(data[pos + 12]);
        if (recordEnd == 0 && nameLength == 0) {
            if (pos + 13 == end && depth > 0)
                return true; // the null record that closes a list of children
            *why = QStringLiteral("null record at %1, inside %2..%3").arg(pos).arg(begin).arg(end);
            return false;
        }
        const qsizetype children = pos + 13 + nameLength + propertyBytes;
        if (recordEnd > quint32(end) || qsizetype(recordEnd) < children) {
            *why = QStringLiteral("record at %1 ends at %2, outside %3..%4").arg(pos).arg(recordEnd).arg(children).arg(end);
            return false;
        }
        if (depth == 0 && names)
            names->append(QString::fromLatin1(data.mid(pos + 13, nameLength)));
        if (qsizetype(recordEnd) > children && !walkRecords(data, children, recordEnd, depth + 1, nullptr, why))
            return false;
        pos = recordEnd;
    }
    if (pos != end || depth > 0) {
        *why = QStringLiteral("records stop at %1 without a null record, not at %2").arg(pos).arg(end);
        return false;
    }
    return true;
}

/** The KeyTime arrays of every record in [begin, end) and below, in file order. */
void collectKeyTimes(const QByteArray &data, qsizetype begin, qsizetype end, std::vector<std::vector<qint64>> &out)
{
    qsizetype pos = begin;
    while (pos + 13 <= end) {
        quint32 header[3];
        std::memcpy(header, data.constData() + pos, 12);
        const qsizetype recordEnd = qFromLittleEndian(header[0]);
        const int nameLength = quint8(data[pos + 12]);
        if (recordEnd == 0 && nameLength == 0)
            return;
        const qsizetype properties = pos + 13 + nameLength;
        if (data.mid(pos + 13, nameLength) == "KeyTime" && data[properties] == 'l') {
            quint32 array[3]; // count, encoding, stored length
            std::memcpy(array, data.constData() + properties + 1, 12);
            const quint32 count = qFromLittleEndian(array[0]);
            QByteArray bytes = data.mid(properties + 13, qFromLittleEndian(array[2]));
            if (qFromLittleEndian(array[1]) == 1) {
                QByteArray sized(4, '\0'); // qUncompress() wants the length first, big-endian
                qToBigEndian(quint32(count * 8), sized.data());
                bytes = qUncompress(sized + bytes);
            }
            std::vector<qint64> times(count);
            if (bytes.size() == qsizetype(count * 8))
                std::memcpy(times.data(), bytes.constData(), bytes.size());
            for (qint64 &t : times)
                t = qFromLittleEndian(t);
            out.push_back(std::move(times));
        }
        const qsizetype children = properties + qFromLittleEndian(header[2]);
        if (recordEnd > children)
            collectKeyTimes(data, children, recordEnd, out);
        pos = recordEnd;
    }
}

} // namespace

class TestFbxWriter : public QObject {
    Q_OBJECT

private slots:
    void roundTripEveryTake_data()
    {
        QTest::addColumn<QString>("file");
        const QStringList takes = everyTake();
        QVERIFY2(takes.size() >= 25, qPrintable(takes.join(QLatin1Char(' '))));
        for (const QString &t : takes)
            QTest::newRow(qPrintable(t)) << t;
    }

    void roundTripEveryTake()
    {
        QFETCH(QString, file);
        Take source;
        LoadError error;
        if (!readTake(kData + QLatin1Char('/') + file, source, error)) {
            // Only the files made to have nothing to read are allowed to fail.
            QVERIFY2(file.endsWith(QLatin1String("no_animation.gltf")), qPrintable(error.toString()));
            QSKIP("no animation to export");
        }
        const int last = std::min(source.motion.frameCount(), kMaxFrames) - 1;
        const QList<AnimationClip> clips{AnimationClip{QStringLiteral("take"), 0, last}};
        QTemporaryDir tmp;
        const QString fbx = tmp.filePath(QStringLiteral("take.fbx"));
        QString why;
        QVERIFY2(FbxWriter::writeFile(fbx, source.skeleton, source.motion, clips, &why), qPrintable(why));

        Take back;
        QVERIFY2(readTake(fbx, back, error), qPrintable(error.toString()));
        QCOMPARE(back.formatName, QStringLiteral("FBX"));
        QCOMPARE(back.motion.frameCount(), last + 1);
        QVERIFY2(std::abs(back.motion.frameTime() - source.motion.frameTime()) < 1e-4 * source.motion.frameTime(),
                 qPrintable(QString::number(back.motion.frameTime())));
        // Every joint is keyed, so no "joints have no keys" warning; one animation, so no "holds N animations".
        QVERIFY2(back.warnings.isEmpty(), qPrintable(back.warnings.join(QLatin1Char('|'))));
        const TakeDifference d = compareTakes(source, 0, back);
        QVERIFY2(d.missingJoint.isEmpty(), qPrintable(d.missingJoint));
        const double size = sizeOf(source);
        const qint64 fbxBytes = QFileInfo(fbx).size();
        const qint64 glbBytes = GltfWriter::toGlb(source.skeleton, source.motion, clips).size();
        const qint64 fixedBytes = fixedOverhead(source);
        keepForInspection(fbx, file, GltfWriter::toGlb(source.skeleton, source.motion, clips));
        const double ratio = double(fbxBytes) / double(glbBytes);
        const double perFrameRatio = double(fbxBytes - fixedBytes) / double(glbBytes);
        qInfo("%s: %d joints, %d frames, FBX %lld bytes = %.3f x GLB (%lld bytes fixed, the rest %.3f x GLB); "
              "max joint distance %.3g of %.3g, max bone-angle difference %s",
              qPrintable(file), source.skeleton.jointCount(), last + 1, fbxBytes, ratio, fixedBytes, perFrameRatio, d.distance, size,
              d.anglesCompared ? qPrintable(QStringLiteral("%1 deg").arg(d.angle, 0, 'f', 5)) : "(no bone map)");
        QVERIFY2(d.distance < 1e-4 * size, qPrintable(QString::number(d.distance)));
        QVERIFY2(d.angle < 0.01, qPrintable(QString::number(d.angle)));
        QVERIFY2(perFrameRatio < kTargetRatio, qPrintable(QStringLiteral("%1 (%2 fixed) vs %3: %4").arg(fbxBytes).arg(fixedBytes).arg(glbBytes).arg(perFrameRatio)));
        QVERIFY2(withinSizeBound(file, ratio, kMeasuredBounds.value(file), &why), qPrintable(why));
    }

    /** Takes cut where the detector cuts them, every clip a stack of one file, next to the GLB of the same clips. */
    void severalClipsInOneFile_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QList<int>>("cuts");
        QTest::addColumn<double>("measuredBound");
        QTest::newRow("13_29, 6 clips") << QStringLiteral("cmu/bvh/13_29.bvh") << QList<int>{505, 1345, 1897, 2749, 3781} << 0.0;
        QTest::newRow("13_30, 5 clips") << QStringLiteral("cmu/bvh/13_30.bvh") << QList<int>{253, 853, 1429, 1969} << 0.0;
        // Each clip pays its curves' records (43 KB of the 64 KB above): 1854 frames in three clips, 1.225x.
        QTest::newRow("02_05, 3 clips") << QStringLiteral("cmu/asf_amc/02_05.amc") << QList<int>{1080, 1644} << 1.24;
        // 720 frames in two clips, 1.267x.
        QTest::newRow("13_29 first 6 s, 2 clips") << QStringLiteral("formats/cmu_13_29_first6s.bvh") << QList<int>{469} << 1.28;
    }

    void severalClipsInOneFile()
    {
        QFETCH(QString, file);
        QFETCH(QList<int>, cuts);
        QFETCH(double, measuredBound);
        Take source;
        LoadError error;
        QVERIFY2(readTake(kData + QLatin1Char('/') + file, source, error), qPrintable(error.toString()));
        QList<AnimationClip> clips;
        int first = 0;
        for (int cut : cuts + QList<int>{source.motion.frameCount()}) {
            clips.append(AnimationClip{QStringLiteral("clip"), first, cut - 1});
            first = cut;
        }
        QString why;
        const QByteArray fbx = FbxWriter::toFbx(source.skeleton, source.motion, clips, &why);
        QVERIFY2(!fbx.isEmpty(), qPrintable(why));
        QTemporaryDir tmp;
        QFile out(tmp.filePath(QStringLiteral("clips.fbx")));
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(fbx);
        out.close();
        QStringList names;
        QVERIFY2(AssimpReader::animationNames(out.fileName(), names, error), qPrintable(error.toString()));
        QCOMPARE(names.size(), clips.size());
        const qint64 glb = GltfWriter::toGlb(source.skeleton, source.motion, clips).size();
        const double ratio = double(fbx.size()) / double(glb);
        qInfo("%s: %lld clips, FBX %lld bytes, GLB %lld: %.3f x", qPrintable(file), qint64(clips.size()), qint64(fbx.size()), glb, ratio);
        QVERIFY2(withinSizeBound(QString::fromLatin1(QTest::currentDataTag()), ratio, measuredBound, &why), qPrintable(why));
    }

    void jointNamesAreKept()
    {
        Take source;
        LoadError error;
        QVERIFY(readTake(kData + QStringLiteral("/bvh/mixamo_style__bvh-python_test_freebvh.bvh"), source, error));
        QVERIFY(source.skeleton.indexOf(QStringLiteral("mixamorig:Hips")) >= 0);
        QTemporaryDir tmp;
        const QString fbx = tmp.filePath(QStringLiteral("m.fbx"));
        QString why;
        QVERIFY2(FbxWriter::writeFile(fbx, source.skeleton, source.motion, {AnimationClip{QString(), 0, 9}}, &why), qPrintable(why));
        Take back;
        QVERIFY2(readTake(fbx, back, error), qPrintable(error.toString()));
        for (const Joint &j : source.skeleton.joints())
            QVERIFY2(back.skeleton.indexOf(j.name) >= 0, qPrintable(j.name));
        QStringList names;
        QVERIFY(AssimpReader::animationNames(fbx, names, error));
        QCOMPARE(names, QStringList{QStringLiteral("clip_1")}); // an unnamed clip
    }

    void readByTheImportHelper()
    {
#ifdef MOCAPCUT_IMPORT_PATH
        Take source;
        LoadError error;
        QVERIFY(readTake(kShortTake, source, error));
        QTemporaryDir tmp;
        const QString fbx = tmp.filePath(QStringLiteral("h.fbx"));
        QString why;
        QVERIFY2(FbxWriter::writeFile(fbx, source.skeleton, source.motion, {AnimationClip{QStringLiteral("all"), 100, 399}}, &why),
                 qPrintable(why));
        Take back;
        QVERIFY2(AssimpImportProcess::readFile(QStringLiteral(MOCAPCUT_IMPORT_PATH), fbx, back, error), qPrintable(error.toString()));
        QCOMPARE(back.motion.frameCount(), 300);
        const TakeDifference d = compareTakes(source, 100, back);
        QVERIFY(d.anglesCompared);
        QVERIFY2(d.angle < 0.01, qPrintable(QString::number(d.angle)));
#else
        QSKIP("built without the import helper");
#endif
    }

    void oneFilePerTake()
    {
        Take source;
        LoadError error;
        QVERIFY(readTake(kShortTake, source, error));
        QTemporaryDir tmp;
        ExportOptions options;
        options.format = ExportFormat::Fbx;
        options.oneFilePerTake = true;
        const ExportResult r = ClipExporter::exportTake(source, QStringLiteral("13_29"), threeClips(source.motion.frameCount()),
                                                        tmp.path(), options);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.clips.size(), 3);
        for (const ExportedClip &c : r.clips) {
            QCOMPARE(c.file, QStringLiteral("13_29.fbx"));
            QCOMPARE(c.format, QStringLiteral("fbx"));
        }
        // Labels sanitised as in the file names; repeats made distinct.
        const QStringList expected{QStringLiteral("jumping_jacks"), QStringLiteral("twist_turn"), QStringLiteral("twist_turn_2")};
        const QString file = tmp.filePath(QStringLiteral("13_29.fbx"));
        QStringList names;
        QVERIFY2(AssimpReader::animationNames(file, names, error), qPrintable(error.toString()));
        QCOMPARE(names, expected);
        for (int i = 0; i < r.clips.size(); ++i) {
            QCOMPARE(r.clips[i].animation, expected[i]);
            Take back;
            QVERIFY2(readTake(file, back, error, {}, {}, nullptr, i), qPrintable(error.toString()));
            QCOMPARE(back.motion.frameCount(), r.clips[i].frames);
            const TakeDifference d = compareTakes(source, r.clips[i].start, back);
            QVERIFY(d.anglesCompared);
            QVERIFY2(d.distance < 1e-4 * sizeOf(source), qPrintable(QString::number(d.distance)));
            QVERIFY2(d.angle < 0.01, qPrintable(QString::number(d.angle)));
        }
        QFile json(r.manifestJson);
        QVERIFY(json.open(QIODevice::ReadOnly));
        const QJsonObject manifest = QJsonDocument::fromJson(json.readAll()).object();
        QCOMPARE(manifest.value(QStringLiteral("format")).toString(), QStringLiteral("fbx"));
        QCOMPARE(manifest.value(QStringLiteral("clips")).toArray().at(2).toObject().value(QStringLiteral("animation")).toString(),
                 QStringLiteral("twist_turn_2"));
        // One file holding the three clips, next to the GLB holding them.
        QList<AnimationClip> clips;
        for (const ExportedClip &c : r.clips)
            clips.append(AnimationClip{c.animation, c.start, c.end});
        // Three stacks of 240 frames, each paying its curves' records (43 KB, see kMeasuredBounds)
        // against the 132 KB of GLB a clip: 1.380x. What is not those records (the keys of 240
        // frames a clip) is already 1.13x the GLB, so no encoding of the records brings this to 1.2x.
        const qint64 glb = GltfWriter::toGlb(source.skeleton, source.motion, clips).size();
        const qint64 fbx = QFileInfo(file).size();
        const qint64 fixed = fixedOverhead(source, 3);
        qInfo("three clips in one file: FBX %lld bytes (%lld fixed), GLB %lld: %.3f x, beyond the fixed overhead %.3f x", fbx, fixed, glb,
              double(fbx) / double(glb), double(fbx - fixed) / double(glb));
        QVERIFY2(double(fbx - fixed) < kTargetRatio * double(glb), qPrintable(QStringLiteral("%1 vs %2").arg(fbx).arg(glb)));
        QString why;
        QVERIFY2(withinSizeBound(QStringLiteral("three clips"), double(fbx) / double(glb), 1.40, &why), qPrintable(why));
    }

    void loopsAndSeamBlend_data()
    {
        QTest::addColumn<bool>("oneFile");
        QTest::addColumn<int>("blend");
        QTest::newRow("file per clip") << false << 0;
        QTest::newRow("file per clip, seam blend") << false << 12;
        QTest::newRow("one file, seam blend") << true << 12;
    }

    void loopsAndSeamBlend()
    {
        QFETCH(bool, oneFile);
        QFETCH(int, blend);
        Take take;
        LoadError error;
        QVERIFY(readTake(kData + QStringLiteral("/cmu/bvh/13_29.bvh"), take, error));
        // The jumping jacks (frames 0-468) loop over 272-404; the twists after them do not.
        CutList cuts(take.motion.frameCount());
        for (int f : {469, 1213}) {
            Cut cut;
            cut.frame = f;
            cuts.insert(cut);
        }
        cuts.setClipLabel(0, QStringLiteral("jumping jacks"));
        cuts.setClipLoop(0, {272, 404});
        QTemporaryDir out;
        ExportOptions options;
        options.format = ExportFormat::Fbx;
        options.oneFilePerTake = oneFile;
        options.seamBlendFrames = blend;
        const ExportResult r = ClipExporter::exportTake(take, QStringLiteral("13_29"), cuts, out.path(), options);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.clips.size(), 3);
        QVERIFY(r.clips[0].loop);
        QCOMPARE(r.clips[0].start, 272);
        QCOMPARE(r.clips[0].frames, 133);
        QCOMPARE(r.clips[0].seamBlendFrames, blend);
        // The loop as written: its frames, the last ones eased into those before its first.
        Take expected;
        expected.skeleton = take.skeleton;
        expected.motion = loopWithSeamBlend(take, 272, 404, blend);
        Take back;
        QVERIFY2(readTake(out.filePath(r.clips[0].file), back, error, {}, {}, nullptr, 0), qPrintable(error.toString()));
        QCOMPARE(back.motion.frameCount(), 133);
        const TakeDifference d = compareTakes(expected, 0, back);
        QVERIFY(d.anglesCompared);
        QVERIFY2(d.distance < 1e-4 * sizeOf(take), qPrintable(QString::number(d.distance)));
        QVERIFY2(d.angle < 0.01, qPrintable(QString::number(d.angle)));
        // With a blend the last frame is no longer the take's frame 404.
        const TakeDifference raw = compareTakes(take, 272, back);
        QCOMPARE(raw.angle > 0.5, blend > 0);
        // The clip after it is the take's own frames.
        Take second;
        QVERIFY2(readTake(out.filePath(r.clips[1].file), second, error, {}, {}, nullptr, oneFile ? 1 : 0), qPrintable(error.toString()));
        QCOMPARE(second.motion.frameCount(), r.clips[1].frames);
        QVERIFY2(compareTakes(take, r.clips[1].start, second).angle < 0.01, "second clip");
    }

    void recordsAreWellFormed()
    {
        Take source;
        LoadError error;
        QVERIFY(readTake(kShortTake, source, error));
        const QList<AnimationClip> clips{AnimationClip{QStringLiteral("a"), 0, 99}, AnimationClip{QStringLiteral("b"), 100, 100}};
        QString why;
        const QByteArray data = FbxWriter::toFbx(source.skeleton, source.motion, clips, &why);
        QVERIFY2(!data.isEmpty(), qPrintable(why));
        QVERIFY(data.startsWith(QByteArray("Kaydara FBX Binary  \0\x1a\0", 23)));
        quint32 version = 0;
        std::memcpy(&version, data.constData() + 23, 4);
        QCOMPARE(qFromLittleEndian(version), 7400u);
        QVERIFY(data.endsWith(QByteArray::fromHex("f85a8c6adef5d97eece90ce3758f290b")));
        // The records end with a null record, followed by the 160-odd byte footer.
        const qsizetype footer = data.indexOf(QByteArray::fromHex("fabcab09d0c8d466b176fb831cf7267e"));
        QVERIFY(footer > 27);
        QStringList top;
        QVERIFY2(walkRecords(data, 27, footer - 13, 0, &top, &why), qPrintable(why));
        QCOMPARE(top, (QStringList{QStringLiteral("FBXHeaderExtension"), QStringLiteral("FileId"), QStringLiteral("CreationTime"),
                                   QStringLiteral("Creator"), QStringLiteral("GlobalSettings"), QStringLiteral("Documents"),
                                   QStringLiteral("References"), QStringLiteral("Definitions"), QStringLiteral("Objects"),
                                   QStringLiteral("Connections"), QStringLiteral("Takes")}));
        // The same input gives the same bytes (no clock in the file).
        QCOMPARE(FbxWriter::toFbx(source.skeleton, source.motion, clips), data);
        // A single-frame clip is still a stack of its own.
        QTemporaryDir tmp;
        QFile f(tmp.filePath(QStringLiteral("two.fbx")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(data);
        f.close();
        QStringList names;
        QVERIFY2(AssimpReader::animationNames(f.fileName(), names, error), qPrintable(error.toString()));
        QCOMPARE(names, (QStringList{QStringLiteral("a"), QStringLiteral("b")}));
    }

    /**
     * Every key lies exactly on a frame of its stack, from 0: importers keep key times as
     * they are (Blender makes keyframes at the frames ticks * rate / 46186158000 gives, so a
     * key a few ticks off its frame would be a sub-frame keyframe and the action a fraction
     * of a frame longer), even though key times rounded to multiples of 2^16 ticks would
     * compress to 3 bytes a key instead of 5.
     */
    void keyTimesLieOnFrames()
    {
        Take source;
        LoadError error;
        QVERIFY(readTake(kShortTake, source, error));
        const QList<AnimationClip> clips{AnimationClip{QStringLiteral("a"), 0, 468}, AnimationClip{QStringLiteral("b"), 469, 719}};
        QString why;
        const QByteArray data = FbxWriter::toFbx(source.skeleton, source.motion, clips, &why);
        QVERIFY2(!data.isEmpty(), qPrintable(why));
        std::vector<std::vector<qint64>> curves;
        collectKeyTimes(data, 27, data.size(), curves);
        QVERIFY(curves.size() > 100);
        constexpr qint64 kTicksPerFrame = 46186158000 / 120; // the take is at 120 fps, FBX time mode 1
        int inFirst = 0;
        for (const std::vector<qint64> &times : curves) {
            QVERIFY(!times.empty());
            QCOMPARE(times.front(), qint64(0));
            for (qint64 t : times)
                QVERIFY2(t % kTicksPerFrame == 0, qPrintable(QString::number(t)));
            // Each curve spans its clip: the last frame is a key.
            const qint64 last = times.back() / kTicksPerFrame;
            QVERIFY2(last == 468 || last == 250, qPrintable(QString::number(last)));
            inFirst += last == 468;
        }
        QCOMPARE(inFirst * 2, int(curves.size()));
    }

    void badInputGivesAClearError()
    {
        Take source;
        LoadError error;
        QVERIFY(readTake(kShortTake, source, error));
        QTemporaryDir tmp;
        QString why;
        // A folder that does not exist.
        QVERIFY(!FbxWriter::writeFile(tmp.filePath(QStringLiteral("no/such/folder/x.fbx")), source.skeleton, source.motion,
                                      {AnimationClip{QStringLiteral("a"), 0, 9}}, &why));
        QVERIFY(!why.isEmpty());
        QVERIFY(!QFileInfo::exists(tmp.filePath(QStringLiteral("no"))));
        // Frames outside the take.
        QVERIFY(!FbxWriter::writeFile(tmp.filePath(QStringLiteral("x.fbx")), source.skeleton, source.motion,
                                      {AnimationClip{QStringLiteral("a"), 700, 800}}, &why));
        QCOMPARE(why, QStringLiteral("frames 700 to 800 are outside the take (0 to 719)"));
        QVERIFY(!QFileInfo::exists(tmp.filePath(QStringLiteral("x.fbx"))));
        // Through the exporter: a folder in the way of the clip file is named in the error.
        QVERIFY(QDir(tmp.path()).mkpath(QStringLiteral("out/13_29_01_jumping_jacks.fbx")));
        ExportOptions options;
        options.format = ExportFormat::Fbx;
        options.overwrite = true;
        const ExportResult r = ClipExporter::exportTake(source, QStringLiteral("13_29"), threeClips(source.motion.frameCount()),
                                                        tmp.filePath(QStringLiteral("out")), options);
        QVERIFY(!r.ok());
        const QString path = QDir::toNativeSeparators(tmp.filePath(QStringLiteral("out/13_29_01_jumping_jacks.fbx")));
        QVERIFY2(r.error.startsWith(QStringLiteral("Cannot write %1: ").arg(path)), qPrintable(r.error));
    }
};

QTEST_GUILESS_MAIN(TestFbxWriter)
#include "tst_fbxwriter.moc"
