// SPDX-License-Identifier: GPL-3.0-or-later
// Bone-map detection for the naming conventions of real skeletons, on every file in
// tests/data and on skeletons built in code; the override and the failure message.
#include "analysis/bonemap.h"
#include "analysis/bonemappresets.h"
#include "io/bonemapjson.h"
#include "io/takereader.h"

#include "analysistesthelpers.h"

#include <QDir>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using mocapcut::testing::JointSpec;

namespace {

const QString kData = QStringLiteral(MOCAPCUT_TEST_DATA_DIR);

/** Joint names of one humanoid convention; right names are given explicitly. */
struct Convention {
    QString root, spine, chest, neck;
    QString lClav, lShoulder, lElbow, lWrist, lPelvis, lHip, lKnee, lAnkle;
    QString rClav, rShoulder, rElbow, rWrist, rPelvis, rHip, rKnee, rAnkle;
    QString top; ///< optional joint above root (floor-level "root" of game rigs)
};

/** Builds a T-pose skeleton from a convention (clavicles / pelvis joints optional). */
Skeleton build(const Convention &c)
{
    std::vector<QByteArray> keep; // JointSpec holds const char *
    std::vector<JointSpec> spec;
    auto add = [&](const QString &name, const QString &parent, double x, double y, double z, bool end = false) {
        if (name.isEmpty())
            return;
        keep.push_back(name.toUtf8());
        const char *n = keep.back().constData();
        keep.push_back(parent.toUtf8());
        spec.push_back({n, keep.back().constData(), x, y, z, end});
    };
    keep.reserve(200);
    add(c.top, QString(), 0, 0, 0);
    add(c.root, c.top, 0, 17, 0);
    add(c.spine, c.root, 0, 2, 0);
    const QString belowChest = c.spine.isEmpty() ? c.root : c.spine;
    add(c.chest, belowChest, 0, 2, 0);
    add(c.neck, c.chest.isEmpty() ? belowChest : c.chest, 0, 1.5, 0);
    for (int side = 0; side < 2; ++side) {
        const double s = side == 0 ? 1 : -1;
        const QString &clav = side == 0 ? c.lClav : c.rClav;
        const QString &sh = side == 0 ? c.lShoulder : c.rShoulder;
        const QString &el = side == 0 ? c.lElbow : c.rElbow;
        const QString &wr = side == 0 ? c.lWrist : c.rWrist;
        const QString &pel = side == 0 ? c.lPelvis : c.rPelvis;
        const QString &hip = side == 0 ? c.lHip : c.rHip;
        const QString &kn = side == 0 ? c.lKnee : c.rKnee;
        const QString &an = side == 0 ? c.lAnkle : c.rAnkle;
        const QString armParent = c.chest.isEmpty() ? c.neck : c.chest;
        add(clav, armParent, s * 1, 0.5, 0);
        add(sh, clav.isEmpty() ? armParent : clav, s * 2, 0, 0);
        add(el, sh, s * 5, 0, 0);
        add(wr, el, s * 3.5, 0, 0);
        add(wr + QStringLiteral("_End"), wr, s * 1, 0, 0, true);
        add(pel, c.root, s * 0.5, -0.5, 0);
        add(hip, pel.isEmpty() ? c.root : pel, s * 1, -0.5, 0);
        add(kn, hip, 0, -7.5, 0);
        add(an, kn, 0, -7.5, 0);
        add(an + QStringLiteral("_End"), an, 0, -0.5, 2, true);
    }
    return testing::makeSkeleton(spec);
}

QString nameOf(const Skeleton &s, int j)
{
    return j >= 0 ? s.joint(j).name : QStringLiteral("-");
}

/** "from>to" for every feature bone, in FeatureBone order. */
QStringList describe(const Skeleton &s, const BoneMap &m)
{
    QStringList out;
    for (const BoneRef &b : m.bones)
        out << nameOf(s, b.from) + QLatin1Char('>') + nameOf(s, b.to);
    return out;
}

QStringList expectedFrom(const Convention &c)
{
    return {c.lShoulder + '>' + c.lElbow, c.lElbow + '>' + c.lWrist, c.rShoulder + '>' + c.rElbow,
            c.rElbow + '>' + c.rWrist, c.lHip + '>' + c.lKnee, c.lKnee + '>' + c.lAnkle,
            c.rHip + '>' + c.rKnee, c.rKnee + '>' + c.rAnkle,
            c.root + '>' + (c.chest.isEmpty() ? c.neck : c.chest)};
}

/** Expected map of a file whose left/right names differ by a prefix ("Left"/"Right", "l"/"r"). */
QStringList mirrored(const QString &l, const QString &r, const QStringList &left, const QString &central)
{
    // left: upper-arm from, elbow, wrist, hip, knee, ankle (without the side prefix)
    return {l + left[0] + '>' + l + left[1], l + left[1] + '>' + l + left[2],
            r + left[0] + '>' + r + left[1], r + left[1] + '>' + r + left[2],
            l + left[3] + '>' + l + left[4], l + left[4] + '>' + l + left[5],
            r + left[3] + '>' + r + left[4], r + left[4] + '>' + r + left[5], central};
}

bool loadAny(const QString &path, Take &take)
{
    LoadError error;
    const bool ok = readTake(path, take, error);
    if (!ok)
        qWarning("%s", qPrintable(error.toString()));
    return ok;
}

} // namespace

Q_DECLARE_METATYPE(Convention)

class TestBoneMap : public QObject {
    Q_OBJECT
private slots:
    void conventions_data()
    {
        QTest::addColumn<Convention>("c");
        QTest::addColumn<QString>("style");
        // 3ds Max Biped: clavicles hang off the neck, names with spaces.
        QTest::newRow("3ds Max Biped") << Convention{
            "Bip01 Pelvis", "Bip01 Spine", "", "Bip01 Neck",
            "Bip01 L Clavicle", "Bip01 L UpperArm", "Bip01 L Forearm", "Bip01 L Hand", "", "Bip01 L Thigh", "Bip01 L Calf", "Bip01 L Foot",
            "Bip01 R Clavicle", "Bip01 R UpperArm", "Bip01 R Forearm", "Bip01 R Hand", "", "Bip01 R Thigh", "Bip01 R Calf", "Bip01 R Foot",
            "Bip01"} << "3ds Max Biped";
        QTest::newRow("Poser") << Convention{
            "hip", "abdomen", "chest", "neck",
            "lCollar", "lShldr", "lForeArm", "lHand", "lButtock", "lThigh", "lShin", "lFoot",
            "rCollar", "rShldr", "rForeArm", "rHand", "rButtock", "rThigh", "rShin", "rFoot", ""} << "Poser";
        QTest::newRow("Motion Analysis") << Convention{
            "Hips", "", "Chest", "Neck",
            "LeftCollar", "LeftUpArm", "LeftLowArm", "LeftHand", "", "LeftUpLeg", "LeftLowLeg", "LeftFoot",
            "RightCollar", "RightUpArm", "RightLowArm", "RightHand", "", "RightUpLeg", "RightLowLeg", "RightFoot", ""} << "Motion Analysis";
        QTest::newRow("Mixamo") << Convention{
            "mixamorig:Hips", "mixamorig:Spine", "mixamorig:Spine1", "mixamorig:Neck",
            "mixamorig:LeftShoulder", "mixamorig:LeftArm", "mixamorig:LeftForeArm", "mixamorig:LeftHand", "", "mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot",
            "mixamorig:RightShoulder", "mixamorig:RightArm", "mixamorig:RightForeArm", "mixamorig:RightHand", "", "mixamorig:RightUpLeg", "mixamorig:RightLeg", "mixamorig:RightFoot", ""} << "Mixamo";
        QTest::newRow("CMU ASF") << Convention{
            "root", "lowerback", "thorax", "lowerneck",
            "lclavicle", "lhumerus", "lradius", "lwrist", "lhipjoint", "lfemur", "ltibia", "lfoot",
            "rclavicle", "rhumerus", "rradius", "rwrist", "rhipjoint", "rfemur", "rtibia", "rfoot", ""} << "CMU ASF/AMC";
        QTest::newRow("CMU/cgspeed") << Convention{
            "Hips", "Spine", "Spine1", "Neck",
            "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot",
            "RightShoulder", "RightArm", "RightForeArm", "RightHand", "RHipJoint", "RightUpLeg", "RightLeg", "RightFoot", ""} << "CMU/cgspeed";
        // LaFAN1 / Bandai Namco: LeftShoulder is the clavicle, LeftArm the shoulder.
        QTest::newRow("LaFAN1") << Convention{
            "Hips", "Spine", "Spine2", "Neck",
            "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "", "LeftUpLeg", "LeftLeg", "LeftFoot",
            "RightShoulder", "RightArm", "RightForeArm", "RightHand", "", "RightUpLeg", "RightLeg", "RightFoot", ""} << "CMU-like (LeftArm/LeftUpLeg)";
        // Unreal-style suffixes and a floor-level "root" above the pelvis.
        QTest::newRow("Unreal") << Convention{
            "pelvis", "spine_01", "spine_03", "neck_01",
            "clavicle_l", "upperarm_l", "lowerarm_l", "hand_l", "", "thigh_l", "calf_l", "foot_l",
            "clavicle_r", "upperarm_r", "lowerarm_r", "hand_r", "", "thigh_r", "calf_r", "foot_r", "root"} << "generic";
        // Kinect-like: side as a suffix word, "Shoulder" is the shoulder joint here.
        QTest::newRow("Kinect") << Convention{
            "SpineBase", "SpineMid", "SpineShoulder", "Neck",
            "", "ShoulderLeft", "ElbowLeft", "WristLeft", "", "HipLeft", "KneeLeft", "AnkleLeft",
            "", "ShoulderRight", "ElbowRight", "WristRight", "", "HipRight", "KneeRight", "AnkleRight", ""} << "generic";
    }
    void conventions()
    {
        QFETCH(Convention, c);
        QFETCH(QString, style);
        const Skeleton s = build(c);
        const BoneMapResult r = detectBoneMap(s);
        QVERIFY2(r.ok(), qPrintable(r.message));
        QVERIFY(r.map.isComplete());
        QStringList expected = expectedFrom(c);
        if (c.root == QLatin1String("SpineBase")) // no hips-like name: the top of the hierarchy
            expected.last() = QStringLiteral("SpineBase>SpineShoulder");
        QCOMPARE(describe(s, r.map), expected);
        QCOMPARE(r.map.style, style);
    }

    void everyFileInTestData_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<QStringList>("expected"); // empty: must fail
        const QStringList cmu{"Arm", "ForeArm", "Hand", "UpLeg", "Leg", "Foot"};
        const QString bvh = kData + QStringLiteral("/bvh/");
        QTest::newRow("biovision") << bvh + "biovision_spec_example__bvhio.bvh"
                                   << mirrored("Left", "Right", {"UpArm", "LowArm", "Hand", "UpLeg", "LowLeg", "Foot"}, "Hips>Chest");
        QTest::newRow("cgspeed 01_01") << bvh + "cgspeed_cmu_01_01__assimp.bvh" << mirrored("Left", "Right", cmu, "Hips>Spine1");
        QTest::newRow("cgspeed 12_01") << bvh + "cgspeed_cmu_12_01_walk__pybvh.bvh" << mirrored("Left", "Right", cmu, "Hips>Spine1");
        QTest::newRow("mixamo") << bvh + "mixamo_style__bvh-python_test_freebvh.bvh"
                                << mirrored("mixamorig:Left", "mixamorig:Right", cmu, "mixamorig:Hips>mixamorig:Spine2");
        QTest::newRow("sfu") << bvh + "sfu_0005_Walking001__bvhtodeepmimic.bvh" << mirrored("Left", "Right", cmu, "Hips>Spine1");
        QTest::newRow("standard skeleton") << bvh + "single_frame__pybvh_standard_skeleton.bvh" << mirrored("Left", "Right", cmu, "Hips>Spine3");
        QTest::newRow("three.js poser") << bvh + "threejs_pirouette_first3frames.bvh"
                                        << mirrored("l", "r", {"shldr", "forearm", "hand", "thigh", "shin", "foot"}, "hip>chest");
        QTest::newRow("xia") << bvh + "xia_style_neutral_01_000__deep-motion-editing.bvh" << mirrored("Left", "Right", cmu, "Hips>Spine1");
        QTest::newRow("fixture Hips/Head") << bvh + "full_precision_frame_time__pybvh.bvh" << QStringList();
        QTest::newRow("fixture four joints") << bvh + "rotation_first_root__pybvh.bvh" << QStringList();
        for (const QString &f : QDir(kData + QStringLiteral("/cmu/bvh")).entryList({QStringLiteral("*.bvh")}, QDir::Files, QDir::Name))
            QTest::newRow(qPrintable(f)) << kData + QStringLiteral("/cmu/bvh/") + f << mirrored("Left", "Right", cmu, "Hips>Spine1");
        for (const QString &f : QDir(kData + QStringLiteral("/cmu/asf_amc")).entryList({QStringLiteral("*.amc")}, QDir::Files, QDir::Name))
            QTest::newRow(qPrintable(f)) << kData + QStringLiteral("/cmu/asf_amc/") + f
                                         << mirrored("l", "r", {"humerus", "radius", "wrist", "femur", "tibia", "foot"}, "root>thorax");
        // Every file in these folders must be listed above.
        const int listed = 10 + QDir(kData + QStringLiteral("/cmu/bvh")).entryList({QStringLiteral("*.bvh")}).size();
        QCOMPARE(QDir(bvh).entryList({QStringLiteral("*.bvh")}).size() + QDir(kData + QStringLiteral("/cmu/bvh")).entryList({QStringLiteral("*.bvh")}).size(), listed);
    }
    void everyFileInTestData()
    {
        QFETCH(QString, path);
        QFETCH(QStringList, expected);
        Take take;
        if (path.endsWith(QLatin1String(".amc"))) {
            LoadError error;
            if (!readTake(path, take, error))
                QSKIP(qPrintable(QStringLiteral("ASF/AMC reader not available: ") + error.toString()));
        } else {
            QVERIFY(loadAny(path, take));
        }
        const BoneMapResult r = detectBoneMap(take.skeleton);
        if (expected.isEmpty()) {
            QVERIFY(!r.ok());
            QVERIFY(!r.map.isComplete());
            QVERIFY(r.missing.contains(featureBoneName(FeatureBone::LeftUpperArm)));
            QVERIFY(r.message.contains(featureBoneName(FeatureBone::Central)));
            return;
        }
        QVERIFY2(r.ok(), qPrintable(r.message));
        QCOMPARE(describe(take.skeleton, r.map), expected);
        // Verified structure: every bone's far joint is a descendant of its near joint.
        for (const BoneRef &b : r.map.bones) {
            int k = b.to;
            while (k >= 0 && k != b.from)
                k = take.skeleton.joint(k).parent;
            QCOMPARE(k, b.from);
        }
    }

    void missingBonesAreNamed()
    {
        // Right arm absent: the message names exactly those two bones and how to map them.
        Convention c{"Hips", "Spine", "Chest", "Neck",
                     "", "LeftArm", "LeftForeArm", "LeftHand", "", "LeftUpLeg", "LeftLeg", "LeftFoot",
                     "", "", "", "", "", "RightUpLeg", "RightLeg", "RightFoot", ""};
        const BoneMapResult r = detectBoneMap(build(c));
        QVERIFY(!r.ok());
        QCOMPARE(r.missing, (QStringList{featureBoneName(FeatureBone::RightUpperArm), featureBoneName(FeatureBone::RightForearm)}));
        QVERIFY(r.message.contains(QStringLiteral("right upper arm")));
        QVERIFY(r.message.contains(QStringLiteral("RightArm"))); // example names for that side
        QVERIFY(!r.message.contains(QStringLiteral("left thigh")));
        QVERIFY(r.map.bone(FeatureBone::LeftUpperArm).isValid());
        QVERIFY(r.map.bone(FeatureBone::Central).isValid()); // "Chest" carries the left arm
    }

    void sideMarkersAreNotConfused()
    {
        // "LowerBack" starts with an l but is no left joint; "LHipJoint" is the pelvis bone.
        Take take;
        QVERIFY(loadAny(kData + QStringLiteral("/cmu/bvh/13_29.bvh"), take));
        const BoneMapResult r = detectBoneMap(take.skeleton);
        QCOMPARE(take.skeleton.joint(r.map.bone(FeatureBone::LeftThigh).from).name, QStringLiteral("LeftUpLeg"));
        // Rest pose of cgspeed: left limbs on +X.
        QVERIFY(take.skeleton.joint(r.map.bone(FeatureBone::LeftUpperArm).to).offset.x() > 0);
    }

    void overrideByNames()
    {
        Take take;
        QVERIFY(loadAny(kData + QStringLiteral("/cmu/bvh/13_29.bvh"), take));
        const BoneMapResult detected = detectBoneMap(take.skeleton);
        std::array<std::pair<QString, QString>, kFeatureBoneCount> names;
        for (int b = 0; b < kFeatureBoneCount; ++b) {
            const BoneRef &ref = detected.map.bones[size_t(b)];
            names[size_t(b)] = {take.skeleton.joint(ref.from).name, take.skeleton.joint(ref.to).name};
        }
        BoneMapResult r = boneMapFromNames(take.skeleton, names);
        QVERIFY2(r.ok(), qPrintable(r.message));
        QVERIFY(r.map == detected.map);
        QCOMPARE(r.map.style, QStringLiteral("override"));
        // Another choice is honoured even if detection would not pick it.
        names[size_t(FeatureBone::Central)] = {QStringLiteral("Hips"), QStringLiteral("Neck1")};
        r = boneMapFromNames(take.skeleton, names);
        QVERIFY(r.ok());
        QCOMPARE(r.map.bone(FeatureBone::Central).to, take.skeleton.indexOf(QStringLiteral("Neck1")));
        // Unknown names are reported with the bone they were meant for.
        names[size_t(FeatureBone::LeftShin)].second = QStringLiteral("LeftAnkle");
        r = boneMapFromNames(take.skeleton, names);
        QVERIFY(!r.ok());
        QCOMPARE(r.missing, QStringList{featureBoneName(FeatureBone::LeftShin)});
        QVERIFY(r.message.contains(QStringLiteral("\"LeftAnkle\"")));
    }

    /** Each preset maps the real files of its convention completely; Mixamo's namespace prefix does not matter. */
    void presetsMapTheirConventions_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("preset");
        QTest::newRow("CMU/cgspeed") << QStringLiteral("/cmu/bvh/13_29.bvh") << QStringLiteral("cmu");
        QTest::newRow("Mixamo") << QStringLiteral("/bvh/mixamo_style__bvh-python_test_freebvh.bvh") << QStringLiteral("mixamo");
        QTest::newRow("Biovision") << QStringLiteral("/bvh/biovision_spec_example__bvhio.bvh") << QStringLiteral("biovision");
        QTest::newRow("Poser") << QStringLiteral("/bvh/threejs_pirouette_first3frames.bvh") << QStringLiteral("poser");
    }
    void presetsMapTheirConventions()
    {
        QFETCH(QString, file);
        QFETCH(QString, preset);
        Take take;
        QVERIFY(loadAny(kData + file, take));
        const auto &presets = boneMapPresets();
        const auto it = std::find_if(presets.begin(), presets.end(), [&](const BoneMapPreset &p) { return p.id == preset; });
        QVERIFY(it != presets.end());
        const BoneMapNames names = resolvePreset(take.skeleton, *it);
        const BoneMapResult r = boneMapFromNames(take.skeleton, names);
        QVERIFY2(r.ok(), qPrintable(r.message));
        // The limbs agree with the automatic map (the chest joint is the preset's own choice).
        const BoneMapResult automatic = detectBoneMap(take.skeleton);
        for (int b = 0; b < kLimbBoneCount; ++b)
            QVERIFY2(r.map.bones[size_t(b)] == automatic.map.bones[size_t(b)], qPrintable(featureBoneId(FeatureBone(b))));
        // Another convention's preset names joints this skeleton lacks, and says which.
        const BoneMapPreset &other = presets[(size_t(it - presets.begin()) + 2) % presets.size()];
        QVERIFY(!boneMapFromNames(take.skeleton, resolvePreset(take.skeleton, other)).ok());
    }

    /** The JSON of a bone-map file round-trips, reads `info`'s output shape, and bad files name the problem. */
    void boneMapJson()
    {
        Take take;
        QVERIFY(loadAny(kData + QStringLiteral("/cmu/bvh/13_29.bvh"), take));
        const BoneMapNames names = boneMapNames(take.skeleton, detectBoneMap(take.skeleton).map);
        BoneMapNames back;
        QString problem;
        QVERIFY(boneMapFromJson(boneMapToJson(names), back, &problem));
        QVERIFY(back == names);
        QCOMPARE(back[size_t(FeatureBone::Central)], std::make_pair(QStringLiteral("Hips"), QStringLiteral("Spine1")));

        QTemporaryDir dir;
        auto write = [&](const QString &name, const QByteArray &bytes) {
            QFile f(dir.filePath(name));
            if (!f.open(QIODevice::WriteOnly))
                return QString();
            f.write(bytes);
            return f.fileName();
        };
        LoadError error;
        QVERIFY(readBoneMapFile(write(QStringLiteral("ok.json"), QJsonDocument(boneMapToJson(names)).toJson()), back, error));
        QVERIFY(back == names);
        QVERIFY(!readBoneMapFile(write(QStringLiteral("broken.json"), "{\n  \"leftUpperArm\": [\"a\",\n}"), back, error));
        QCOMPARE(error.line, 3);
        QVERIFY(error.toString().contains(QStringLiteral("broken.json:3")));
        QVERIFY(!readBoneMapFile(write(QStringLiteral("short.json"), "{\"leftUpperArm\": [\"LeftArm\"]}"), back, error));
        QVERIFY2(error.message.contains(QStringLiteral("leftUpperArm")), qPrintable(error.message));
        QVERIFY(!readBoneMapFile(dir.filePath(QStringLiteral("missing.json")), back, error));
        QVERIFY(error.toString().contains(QStringLiteral("missing.json")));
    }

    void idsAndNames()
    {
        QStringList ids;
        for (int b = 0; b < kFeatureBoneCount; ++b) {
            ids << featureBoneId(FeatureBone(b));
            QVERIFY(!featureBoneName(FeatureBone(b)).isEmpty());
        }
        QCOMPARE(ids.first(), QStringLiteral("leftUpperArm"));
        QCOMPARE(ids.last(), QStringLiteral("central"));
        QCOMPARE(int(ids.removeDuplicates()), 0);
    }
};

QTEST_GUILESS_MAIN(TestBoneMap)
#include "tst_bonemap.moc"
