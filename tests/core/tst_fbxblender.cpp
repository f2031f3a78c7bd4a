// SPDX-License-Identifier: GPL-3.0-or-later
// FBX export read by Blender's own importer (Blender 3.4's io_scene_fbx), through
// tests/tools/fbx_blender_import.py: one action per clip with the clip's frame count, the
// joints as bones of one armature, and the bone heads where MocapCut's forward kinematics
// puts the joints. Skipped, with a message, when blender is not on PATH (it is not part of
// scripts/setup-deps.sh: several hundred MB for one test).
#include "analysis/forwardkinematics.h"
#include "io/clipexporter.h"
#include "io/fbxwriter.h"
#include "io/takereader.h"
#include "takecomparison.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;

namespace {

const QString kTake = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/formats/cmu_13_29_first6s.bvh");
const QString kScript = QStringLiteral(MOCAPCUT_SOURCE_DIR "/tests/tools/fbx_blender_import.py");

/** Blender's view of file (see the script), or an empty object with *why. */
QJsonObject importWithBlender(const QString &blender, const QString &file, const QStringList &frames, QString *why)
{
    QProcess p;
    p.start(blender, QStringList{QStringLiteral("-b"), QStringLiteral("--factory-startup"), QStringLiteral("--python-exit-code"),
                                 QStringLiteral("3"), QStringLiteral("--python"), kScript, QStringLiteral("--"), file}
                         + frames);
    if (!p.waitForFinished(300000)) {
        *why = QStringLiteral("blender did not finish: %1").arg(p.errorString());
        p.kill();
        return {};
    }
    const QByteArray out = p.readAllStandardOutput();
    const qsizetype at = out.indexOf("MOCAPCUT-JSON ");
    if (p.exitCode() != 0 || at < 0) {
        *why = QStringLiteral("blender exited with %1:\n%2\n%3").arg(p.exitCode()).arg(QString::fromUtf8(out), QString::fromUtf8(p.readAllStandardError()));
        return {};
    }
    const qsizetype end = out.indexOf('\n', at);
    return QJsonDocument::fromJson(out.mid(at + 14, end < 0 ? -1 : end - at - 14)).object();
}

CutList threeClips(int frames)
{
    return testing::threeClips(frames, {QStringLiteral("jumping jacks"), QStringLiteral("twist"), QStringLiteral("twist")});
}

} // namespace

class TestFbxBlender : public QObject {
    Q_OBJECT

private:
    QString mBlender;
    Take mSource;

private slots:
    void initTestCase()
    {
        mBlender = QStandardPaths::findExecutable(QStringLiteral("blender"));
        if (mBlender.isEmpty())
            QSKIP("blender is not on PATH: the FBX export is not checked against Blender's importer (apt-get install blender)");
        LoadError error;
        QVERIFY2(readTake(kTake, mSource, error), qPrintable(error.toString()));
    }

    void oneActionPerClip()
    {
        QTemporaryDir tmp;
        ExportOptions options;
        options.format = ExportFormat::Fbx;
        options.oneFilePerTake = true;
        const ExportResult r = ClipExporter::exportTake(mSource, QStringLiteral("13_29"), threeClips(mSource.motion.frameCount()),
                                                        tmp.path(), options);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QString why;
        const QJsonObject blender = importWithBlender(mBlender, tmp.filePath(QStringLiteral("13_29.fbx")), {}, &why);
        QVERIFY2(!blender.isEmpty(), qPrintable(why));
        QCOMPARE(blender.value(QStringLiteral("result")).toArray(), QJsonArray{QStringLiteral("FINISHED")});
        QCOMPARE(blender.value(QStringLiteral("fps")).toDouble(), 120.0);
        const QJsonArray armatures = blender.value(QStringLiteral("armatures")).toArray();
        QCOMPARE(armatures.size(), 1);
        const QString armature = armatures.at(0).toObject().value(QStringLiteral("name")).toString();
        const QJsonArray bones = armatures.at(0).toObject().value(QStringLiteral("bones")).toArray();
        QCOMPARE(bones.size(), mSource.skeleton.jointCount());
        for (const Joint &j : mSource.skeleton.joints())
            QVERIFY2(bones.contains(j.name), qPrintable(j.name));
        const QJsonArray actions = blender.value(QStringLiteral("actions")).toArray();
        QCOMPARE(actions.size(), r.clips.size());
        for (int i = 0; i < r.clips.size(); ++i) {
            const QJsonObject a = actions.at(i).toObject();
            qInfo("%s: frames %g to %g, %d F-curves", qPrintable(a.value(QStringLiteral("name")).toString()),
                  a.value(QStringLiteral("first")).toDouble(), a.value(QStringLiteral("last")).toDouble(),
                  a.value(QStringLiteral("curves")).toInt());
            QCOMPARE(a.value(QStringLiteral("name")).toString(), armature + QLatin1Char('|') + r.clips[i].animation);
            QCOMPARE(a.value(QStringLiteral("last")).toDouble() - a.value(QStringLiteral("first")).toDouble() + 1, double(r.clips[i].frames));
        }
    }

    void jointNamesAreKept()
    {
        // Mixamo's namespaced names ("mixamorig:Hips") come out as the bone names.
        Take mixamo;
        LoadError error;
        QVERIFY(readTake(QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/bvh/mixamo_style__bvh-python_test_freebvh.bvh"), mixamo, error));
        QTemporaryDir tmp;
        const QString file = tmp.filePath(QStringLiteral("mixamo.fbx"));
        QString why;
        QVERIFY2(FbxWriter::writeFile(file, mixamo.skeleton, mixamo.motion, {AnimationClip{QStringLiteral("walk"), 0, 29}}, &why),
                 qPrintable(why));
        const QJsonObject blender = importWithBlender(mBlender, file, {}, &why);
        QVERIFY2(!blender.isEmpty(), qPrintable(why));
        const QJsonArray bones = blender.value(QStringLiteral("armatures")).toArray().at(0).toObject().value(QStringLiteral("bones")).toArray();
        QCOMPARE(bones.size(), mixamo.skeleton.jointCount());
        QVERIFY(bones.contains(QStringLiteral("mixamorig:Hips")));
        for (const Joint &j : mixamo.skeleton.joints())
            QVERIFY2(bones.contains(j.name), qPrintable(j.name));
        const QJsonArray actions = blender.value(QStringLiteral("actions")).toArray();
        QCOMPARE(actions.size(), 1);
        QCOMPARE(actions.at(0).toObject().value(QStringLiteral("last")).toDouble() - actions.at(0).toObject().value(QStringLiteral("first")).toDouble(), 29.0);
    }

    void bonesFollowTheTake()
    {
        // One clip, frames 480-719; Blender puts the bone heads where forward kinematics puts the joints,
        // turned from Y up (the file) to Z up (Blender): (x, y, z) -> (x, -z, y).
        QTemporaryDir tmp;
        const QString file = tmp.filePath(QStringLiteral("twist.fbx"));
        QString why;
        QVERIFY2(FbxWriter::writeFile(file, mSource.skeleton, mSource.motion, {AnimationClip{QStringLiteral("twist"), 480, 719}}, &why),
                 qPrintable(why));
        const QJsonObject blender = importWithBlender(mBlender, file, {QStringLiteral("0"), QStringLiteral("150")}, &why);
        QVERIFY2(!blender.isEmpty(), qPrintable(why));
        QCOMPARE(blender.value(QStringLiteral("actions")).toArray().size(), 1);
        const QJsonObject heads = blender.value(QStringLiteral("armatures")).toArray().at(0).toObject().value(QStringLiteral("heads")).toObject();
        double worst = 0;
        int compared = 0;
        for (int f : {0, 150}) {
            const std::vector<Eigen::Vector3d> p = testing::pose(mSource, 480 + f);
            const QJsonObject at = heads.value(QString::number(f)).toObject();
            for (int j = 0; j < mSource.skeleton.jointCount(); ++j) {
                const QJsonArray h = at.value(mSource.skeleton.joint(j).name).toArray();
                QCOMPARE(h.size(), 3);
                const Eigen::Vector3d inBlender(h.at(0).toDouble(), h.at(1).toDouble(), h.at(2).toDouble());
                const Eigen::Vector3d &q = p[static_cast<size_t>(j)];
                worst = std::max(worst, (inBlender - Eigen::Vector3d(q.x(), -q.z(), q.y())).norm());
                ++compared;
            }
        }
        qInfo("%d bone heads, largest distance from forward kinematics %.3g (body about 26 units tall)", compared, worst);
        QVERIFY2(worst < 1e-3, qPrintable(QString::number(worst)));
    }
};

QTEST_GUILESS_MAIN(TestFbxBlender)
#include "tst_fbxblender.moc"
