// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the FBX / glTF / Collada reader (Assimp): the Blender exports of a CMU BVH must
// reproduce that BVH's bone angles and joint positions at every frame; other files open
// with the right messages; broken files give Assimp's message and the file name.
#include "analysis/bonemap.h"
#include "analysis/featureextractor.h"
#include "analysis/forwardkinematics.h"
#include "io/assimpreader.h"
#include "io/assimpsceneconverter.h"
#include "i18n/translationmanager.h"
#include "io/takereader.h"

#include <assimp/scene.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QTest>
#include <cmath>

using namespace mocapcut;

namespace {

const QString kFormats = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/formats/");
const QString kBroken = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/broken/");
constexpr int kBvhFrames = 720;
constexpr double kRadToDeg = 180.0 / M_PI;

Take load(const QString &path)
{
    Take take;
    LoadError error;
    if (!readTake(path, take, error))
        qWarning("%s", qPrintable(error.toString()));
    return take;
}

/** Joint positions of one frame, by joint name (End Sites left out: FBX has none). */
QHash<QString, Eigen::Vector3d> positions(const Take &take, int frame)
{
    const ForwardKinematics fk(take.skeleton);
    std::vector<Eigen::Vector3d> p(static_cast<size_t>(take.skeleton.jointCount()));
    fk.pose(take.motion.row(frame), p.data());
    QHash<QString, Eigen::Vector3d> out;
    for (int j = 0; j < take.skeleton.jointCount(); ++j)
        if (!take.skeleton.joint(j).isEndSite)
            out.insert(take.skeleton.joint(j).name, p[static_cast<size_t>(j)]);
    return out;
}

/** Height of the body in the BVH's T-pose frame: the span of its joints along Y. */
double bodyHeight(const Take &take)
{
    double lo = 1e300, hi = -1e300;
    for (const Eigen::Vector3d &p : positions(take, 0)) {
        lo = std::min(lo, p.y());
        hi = std::max(hi, p.y());
    }
    return hi - lo;
}

/**
 * A two-node scene (Root > Tip) whose root turns about Y by 1 degree per key, keys every
 * keyStep ticks at ticksPerSecond; the scene owns what is allocated here.
 */
std::unique_ptr<aiScene> turningScene(double ticksPerSecond, double keyStep, int keys)
{
    auto scene = std::make_unique<aiScene>();
    scene->mRootNode = new aiNode("Root");
    auto *tip = new aiNode("Tip");
    tip->mTransformation = aiMatrix4x4(aiVector3D(1, 1, 1), aiQuaternion(), aiVector3D(1, 0, 0));
    scene->mRootNode->addChildren(1, &tip);
    auto *channel = new aiNodeAnim;
    channel->mNodeName = aiString("Root");
    channel->mNumRotationKeys = static_cast<unsigned>(keys);
    channel->mRotationKeys = new aiQuatKey[keys];
    for (int k = 0; k < keys; ++k)
        channel->mRotationKeys[k] = aiQuatKey(k * keyStep, aiQuaternion(aiVector3D(0, 1, 0), float(k * M_PI / 180.0)));
    auto *animation = new aiAnimation;
    animation->mName = aiString("turn");
    animation->mTicksPerSecond = ticksPerSecond;
    animation->mNumChannels = 1;
    animation->mChannels = new aiNodeAnim *[1]{channel};
    scene->mNumAnimations = 1;
    scene->mAnimations = new aiAnimation *[1]{animation};
    return scene;
}

} // namespace

class TestAssimpReader : public QObject {
    Q_OBJECT

private slots:
    void matchesBvh_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("frames");
        QTest::addColumn<QString>("format");
        // Blender's FBX exporter keys frames 1-721 for the 720 rows: the reader keeps every
        // key, so the FBX take has one row more, a copy of the last (checked below).
        QTest::newRow("fbx") << QStringLiteral("cmu_13_29_first6s_blender.fbx") << 721 << QStringLiteral("FBX");
        QTest::newRow("glb") << QStringLiteral("cmu_13_29_first6s_blender.glb") << 720 << QStringLiteral("glTF");
        // Z up and centimetres (UpAxis 2, UnitScaleFactor 100): the same take once normalised.
        QTest::newRow("fbx z-up cm") << QStringLiteral("cmu_13_29_first6s_blender_zup.fbx") << 721 << QStringLiteral("FBX");
    }

    void matchesBvh()
    {
        QFETCH(QString, file);
        QFETCH(int, frames);
        QFETCH(QString, format);
        const Take bvh = load(kFormats + QStringLiteral("cmu_13_29_first6s.bvh"));
        const Take take = load(kFormats + file);
        QCOMPARE(bvh.motion.frameCount(), kBvhFrames);
        QCOMPARE(take.motion.frameCount(), frames);
        QCOMPARE(take.formatName, format);
        QCOMPARE(take.upAxis, UpAxis::Y);
        QVERIFY(std::abs(take.motion.frameTime() - 1.0 / 120.0) < 1e-9);
        QVERIFY2(take.warnings.isEmpty(), qPrintable(take.warnings.join(QLatin1Char('\n'))));

        const BoneMapResult bvhMap = detectBoneMap(bvh.skeleton);
        const BoneMapResult map = detectBoneMap(take.skeleton);
        QVERIFY2(map.ok(), qPrintable(map.message));
        FeatureSignal expected, actual;
        QVERIFY(computeFeatures(bvh, bvhMap.map, expected));
        QVERIFY(computeFeatures(take, map.map, actual));
        double maxAngle = 0;
        for (int f = 0; f < kBvhFrames; ++f)
            for (int k = 0; k < kLimbBoneCount; ++k)
                maxAngle = std::max(maxAngle, std::abs(double(actual.angle(f, k)) - expected.angle(f, k)) * kRadToDeg);

        const double height = bodyHeight(bvh);
        QVERIFY(height > 10); // CMU units: the body is about 30 tall
        double maxDistance = 0;
        int compared = 0;
        for (int f = 0; f < kBvhFrames; ++f) {
            const QHash<QString, Eigen::Vector3d> want = positions(bvh, f);
            const QHash<QString, Eigen::Vector3d> got = positions(take, f);
            for (auto it = want.cbegin(); it != want.cend(); ++it) {
                QVERIFY2(got.contains(it.key()), qPrintable(it.key()));
                maxDistance = std::max(maxDistance, (got.value(it.key()) - it.value()).norm());
                ++compared;
            }
        }
        qInfo("%s: max bone-angle error %.5f deg, max joint distance %.3g (%.5f %% of body height %.2f), %d joint positions",
              qPrintable(file), maxAngle, maxDistance, 100.0 * maxDistance / height, height, compared);
        QVERIFY2(maxAngle < 0.5, qPrintable(QString::number(maxAngle)));
        QVERIFY2(maxDistance < 0.001 * height, qPrintable(QString::number(maxDistance)));

        if (frames > kBvhFrames) {
            // The extra key repeats the last row.
            const QHash<QString, Eigen::Vector3d> last = positions(take, kBvhFrames - 1);
            const QHash<QString, Eigen::Vector3d> extra = positions(take, kBvhFrames);
            for (auto it = last.cbegin(); it != last.cend(); ++it)
                QVERIFY((extra.value(it.key()) - it.value()).norm() < 1e-4 * height);
        }
    }

    void nonHumanFilesOpen_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("minJoints");
        QTest::newRow("animation_with_skeleton") << QStringLiteral("animation_with_skeleton.fbx") << 13;
        QTest::newRow("huesitos") << QStringLiteral("huesitos.fbx") << 9;
    }

    void nonHumanFilesOpen()
    {
        QFETCH(QString, file);
        QFETCH(int, minJoints);
        Take take;
        LoadError error;
        QVERIFY2(readTake(kFormats + file, take, error), qPrintable(error.toString()));
        QVERIFY(take.skeleton.animatedJointCount() >= minJoints);
        QVERIFY(take.motion.frameCount() > 1);
        QVERIFY(take.motion.frameTime() > 0);
        // It moves: some channel changes over the take.
        bool moves = false;
        for (int f = 1; f < take.motion.frameCount() && !moves; ++f)
            for (int c = 0; c < take.motion.channelCount() && !moves; ++c)
                moves = std::abs(take.motion.value(f, c) - take.motion.value(0, c)) > 1e-3f;
        QVERIFY(moves);
        const BoneMapResult map = detectBoneMap(take.skeleton);
        QVERIFY(!map.ok());
        QVERIFY(!map.missing.isEmpty());
        for (const QString &bone : map.missing)
            QVERIFY2(map.message.contains(bone), qPrintable(map.message));
    }

    void skinnedMeshBonesBecomeJoints()
    {
        const Take take = load(kFormats + QStringLiteral("animation_with_skeleton.fbx"));
        // The armature object has two bone chains, so it stays the root; the mesh, the
        // camera and the light are not joints; Blender's "_end" leaves are End Sites.
        QCOMPARE(take.skeleton.joint(0).name, QStringLiteral("Armature"));
        QVERIFY(take.skeleton.indexOf(QStringLiteral("Bone.013")) > 0);
        QCOMPARE(take.skeleton.indexOf(QStringLiteral("Cube")), -1);
        QCOMPARE(take.skeleton.indexOf(QStringLiteral("Camera")), -1);
        const int end = take.skeleton.indexOf(QStringLiteral("Bone.006_end"));
        QVERIFY(end > 0);
        QVERIFY(take.skeleton.joint(end).isEndSite);
        QVERIFY(std::abs(take.motion.fps() - 24.0) < 1e-9);
        QCOMPARE(take.motion.frameCount(), 21); // keys at frames 0..20
    }

    void partialKeysKeepRestPose()
    {
        Take take;
        LoadError error;
        QVERIFY2(readTake(kFormats + QStringLiteral("partial_keys.gltf"), take, error), qPrintable(error.toString()));
        QCOMPARE(take.motion.frameCount(), 3);
        QVERIFY(std::abs(take.motion.fps() - 30.0) < 1e-9);
        QCOMPARE(take.warnings.size(), 1);
        QVERIFY2(take.warnings.first().contains(QStringLiteral("Spine")), qPrintable(take.warnings.first()));
        QVERIFY(!take.warnings.first().contains(QStringLiteral("Head")));
        const int spine = take.skeleton.indexOf(QStringLiteral("Spine"));
        const int head = take.skeleton.indexOf(QStringLiteral("Head"));
        QVERIFY(spine > 0 && head > spine);
        const int spineZ = take.skeleton.joint(spine).firstChannel; // Zrotation comes first
        const int headZ = take.skeleton.joint(head).firstChannel;
        QCOMPARE(take.skeleton.joint(spine).channels.front(), Channel::Zrotation);
        for (int f = 0; f < 3; ++f) {
            QVERIFY(std::abs(take.motion.value(f, spineZ)) < 1e-4f);
            QVERIFY(std::abs(take.motion.value(f, headZ) - 10.0f * f) < 1e-3f);
        }
        // The root translates along X, metres as in the file.
        QVERIFY(std::abs(take.motion.value(2, 0) - 0.2f) < 1e-5f);
    }

    void colladaUnitsAndUpAxis()
    {
        // Centimetres and Z up in the file; metres and Y up in the take.
        Take take;
        LoadError error;
        QVERIFY2(readTake(kFormats + QStringLiteral("z_up_cm.dae"), take, error), qPrintable(error.toString()));
        QCOMPARE(take.formatName, QStringLiteral("Collada"));
        QCOMPARE(take.motion.frameCount(), 3);
        QVERIFY(std::abs(take.motion.fps() - 30.0) < 1e-9);
        const QHash<QString, Eigen::Vector3d> p = positions(take, 2);
        const double a = 20.0 * M_PI / 180.0; // two frames of 10 degrees about the up axis
        QVERIFY((p.value(QStringLiteral("Hips")) - Eigen::Vector3d(0.2, 1.0, 0.0)).norm() < 1e-6);
        QVERIFY((p.value(QStringLiteral("Spine")) - Eigen::Vector3d(0.2 + 0.1 * std::cos(a), 1.2, -0.1 * std::sin(a))).norm() < 1e-6);
        QVERIFY((p.value(QStringLiteral("Head")) - p.value(QStringLiteral("Spine")) - Eigen::Vector3d(0, 0.3, 0)).norm() < 1e-6);
    }

    void fbxKeysDenserThanTimeMode()
    {
        // A 24 fps FBX time mode with keys every 1/120 s: every key becomes a frame, with a warning.
        const std::unique_ptr<aiScene> scene = turningScene(24.0, 0.2, 11);
        AssimpConversion conversion;
        conversion.ticksAreFrames = true;
        conversion.formatName = QStringLiteral("FBX");
        Take take;
        LoadError error;
        QVERIFY2(AssimpSceneConverter::convert(*scene, QStringLiteral("/x/dense.fbx"), conversion, {}, take, error),
                 qPrintable(error.toString()));
        QCOMPARE(take.motion.frameCount(), 11);
        QVERIFY(std::abs(take.motion.fps() - 120.0) < 1e-9);
        QCOMPARE(take.warnings.size(), 1);
        QVERIFY2(take.warnings.first().contains(QStringLiteral("24")), qPrintable(take.warnings.first()));
        // Root Yrotation (the last of Z X Y) follows the keys, one degree per frame.
        for (int f = 0; f < 11; ++f)
            QVERIFY(std::abs(take.motion.value(f, 5) - float(f)) < 1e-3f);
        // The same keys in a 120 fps time mode: one frame per tick, no warning.
        const std::unique_ptr<aiScene> plain = turningScene(120.0, 1.0, 11);
        QVERIFY(AssimpSceneConverter::convert(*plain, QStringLiteral("/x/plain.fbx"), conversion, {}, take, error));
        QCOMPARE(take.motion.frameCount(), 11);
        QVERIFY(take.warnings.isEmpty());
    }

    void limitsAreEnforced()
    {
        const std::unique_ptr<aiScene> scene = turningScene(1000.0, 1.0, 3);
        scene->mAnimations[0]->mChannels[0]->mRotationKeys[2].mTime = 1e12; // a corrupt key time: 1e9 s at 1000 fps
        AssimpConversion conversion;
        Take take;
        LoadError error;
        QVERIFY(!AssimpSceneConverter::convert(*scene, QStringLiteral("/x/long.gltf"), conversion, {}, take, error));
        QVERIFY2(error.message.contains(QStringLiteral("too long")), qPrintable(error.message));
        scene->mAnimations[0]->mChannels[0]->mRotationKeys[2].mTime = std::nan("");
        QVERIFY(!AssimpSceneConverter::convert(*scene, QStringLiteral("/x/nan.gltf"), conversion, {}, take, error));
        QVERIFY2(error.message.contains(QStringLiteral("not numbers")), qPrintable(error.message));
        ReadLimits limits;
        limits.maxJoints = 1;
        scene->mAnimations[0]->mChannels[0]->mRotationKeys[2].mTime = 2.0;
        QVERIFY(!AssimpSceneConverter::convert(*scene, QStringLiteral("/x/big.gltf"), conversion, limits, take, error));
        QVERIFY2(error.message.contains(QStringLiteral("more than 1 joints")), qPrintable(error.message));
    }

    void gltfWithExternalBuffer()
    {
        // A .gltf whose buffer is a .bin beside it reads like the one with the buffer inline.
        Take inline_, external;
        LoadError error;
        QVERIFY(readTake(kFormats + QStringLiteral("partial_keys.gltf"), inline_, error));
        QVERIFY2(readTake(kFormats + QStringLiteral("partial_keys_external.gltf"), external, error), qPrintable(error.toString()));
        QCOMPARE(external.skeleton, inline_.skeleton);
        QCOMPARE(external.motion, inline_.motion);
    }

    void noAnimation()
    {
        Take take;
        LoadError error;
        QVERIFY(!readTake(kFormats + QStringLiteral("no_animation.gltf"), take, error));
        QCOMPARE(error.message, QStringLiteral("no animation in no_animation.gltf"));
        QVERIFY(error.toString().contains(QStringLiteral("no_animation.gltf")));
    }

    void messagesInChinese()
    {
        TranslationManager tm;
        QVERIFY(tm.setLanguage(QStringLiteral("zh_CN")));
        Take take;
        LoadError error;
        QVERIFY(!readTake(kFormats + QStringLiteral("no_animation.gltf"), take, error));
        QCOMPARE(error.message, QStringLiteral("no_animation.gltf 中没有动画"));
        QVERIFY(readTake(kFormats + QStringLiteral("partial_keys.gltf"), take, error));
        QVERIFY2(take.warnings.value(0).startsWith(QStringLiteral("1 个关节在动画中没有关键帧")), qPrintable(take.warnings.value(0)));
        QVERIFY(tm.setLanguage(QStringLiteral("en")));
    }

    void animationPicker()
    {
        QStringList names;
        LoadError error;
        QVERIFY(AssimpReader::animationNames(kFormats + QStringLiteral("huesitos.fbx"), names, error));
        QCOMPARE(names, QStringList{QStringLiteral("Armature|Action")});
        Take take;
        AssimpReadOptions options;
        options.animationIndex = 1;
        QVERIFY(!AssimpReader::readFile(kFormats + QStringLiteral("huesitos.fbx"), take, error, options));
        QVERIFY2(error.message.contains(QStringLiteral("no animation number 2")), qPrintable(error.message));
    }

    void brokenFiles_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("fbx_truncated_half.fbx") << QStringLiteral("fbx_truncated_half.fbx");
        QTest::newRow("fbx_truncated_header.fbx") << QStringLiteral("fbx_truncated_header.fbx");
        QTest::newRow("fbx_empty.fbx") << QStringLiteral("fbx_empty.fbx");
        QTest::newRow("fbx_garbage.fbx") << QStringLiteral("fbx_garbage.fbx");
        QTest::newRow("glb_truncated_half.glb") << QStringLiteral("glb_truncated_half.glb");
        QTest::newRow("glb_truncated_header.glb") << QStringLiteral("glb_truncated_header.glb");
        QTest::newRow("glb_bad_json.glb") << QStringLiteral("glb_bad_json.glb");
        QTest::newRow("gltf_not_json.gltf") << QStringLiteral("gltf_not_json.gltf");
    }

    void brokenFiles()
    {
        QFETCH(QString, file);
        Take take;
        LoadError error;
        QVERIFY(!readTake(kBroken + file, take, error));
        qInfo("%s", qPrintable(error.toString()));
        QCOMPARE(error.file, kBroken + file);
        QVERIFY2(error.toString().contains(file), qPrintable(error.toString()));
        // Assimp's own explanation follows what kind of file it is not (an empty file is caught before Assimp).
        if (QFileInfo(kBroken + file).size() > 0)
            QVERIFY2(error.message.contains(QStringLiteral("not a readable ")) && error.message.size() > 50,
                     qPrintable(error.message));
    }

    /** Files Assimp reads that MocapCut refuses, with its own reason. */
    void refusedAfterAssimp_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("reason");
        QTest::newRow("fuzz_sparse_keys.gltf") << QStringLiteral("fuzz_sparse_keys.gltf")
                                               << QStringLiteral("would be 10356445 frames sampled from only 3 keys per channel");
    }

    void refusedAfterAssimp()
    {
        QFETCH(QString, file);
        QFETCH(QString, reason);
        QElapsedTimer clock;
        clock.start();
        Take take;
        LoadError error;
        QVERIFY(!readTake(kBroken + file, take, error));
        QVERIFY2(error.message.contains(reason), qPrintable(error.message));
        QVERIFY2(clock.elapsed() < 2000, "refused before sampling a frame");
    }

    void everyBrokenFileHasARow()
    {
        const QDir dir(kBroken);
        const QStringList files = dir.entryList({QStringLiteral("*.fbx"), QStringLiteral("*.glb"),
                                                 QStringLiteral("*.gltf"), QStringLiteral("*.dae")}, QDir::Files);
        QVERIFY(files.size() >= 8);
        QFile readme(dir.filePath(QStringLiteral("README.md")));
        QVERIFY(readme.open(QIODevice::ReadOnly));
        const QString table = QString::fromUtf8(readme.readAll());
        QFile self(QStringLiteral(MOCAPCUT_SOURCE_DIR "/tests/core/tst_assimpreader.cpp"));
        QVERIFY(self.open(QIODevice::ReadOnly));
        const QString source = QString::fromUtf8(self.readAll());
        for (const QString &f : files) {
            QVERIFY2(table.contains(QStringLiteral("| ") + f + QStringLiteral(" |")), qPrintable(f));
            QVERIFY2(source.contains(QStringLiteral("QTest::newRow(\"") + f + QLatin1Char('"')), qPrintable(f));
        }
    }
};

QTEST_GUILESS_MAIN(TestAssimpReader)
#include "tst_assimpreader.moc"
