// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the glTF (.glb) clip export: files written by GltfWriter through ClipExporter
// are read back by Assimp (AssimpReader) and must give the source take's joint positions
// and bone angles at every frame, in both layouts (a file per clip, a file per take).
#include "analysis/bonemap.h"
#include "analysis/featureextractor.h"
#include "analysis/forwardkinematics.h"
#include "io/assimpreader.h"
#include "io/clipexporter.h"
#include "io/gltfwriter.h"
#include "io/takereader.h"
#include "takecomparison.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <cstring>

using namespace mocapcut;
using mocapcut::testing::compareTakes;
using mocapcut::testing::TakeDifference;

namespace {

const QString kTake = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/formats/cmu_13_29_first6s.bvh");

/** Repeated labels: the animations still get distinct names. */
CutList threeClips(int frames)
{
    return testing::threeClips(frames, {QStringLiteral("jumping jacks"), QStringLiteral("twist"), QStringLiteral("twist")});
}

} // namespace

class TestGltfWriter : public QObject {
    Q_OBJECT

private slots:
    void oneFilePerClip()
    {
        Take source;
        LoadError error;
        QVERIFY(readTake(kTake, source, error));
        QTemporaryDir tmp;
        ExportOptions options;
        options.format = ExportFormat::Glb;
        const ExportResult r = ClipExporter::exportTake(source, QStringLiteral("13_29"), threeClips(source.motion.frameCount()),
                                                        tmp.path(), options);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.clips.size(), 3);
        QCOMPARE(r.clips[0].file, QStringLiteral("13_29_01_jumping_jacks.glb"));
        QCOMPARE(r.clips[2].animation, QStringLiteral("twist")); // alone in its file
        const double height = 25.98; // the body in this take (see tst_assimpreader)
        for (const ExportedClip &c : r.clips) {
            Take back;
            QVERIFY2(readTake(tmp.filePath(c.file), back, error), qPrintable(error.toString()));
            QCOMPARE(back.formatName, QStringLiteral("glTF"));
            QCOMPARE(back.motion.frameCount(), c.frames);
            QVERIFY(std::abs(back.motion.frameTime() - source.motion.frameTime()) < 1e-6); // the BVH says 0.008333, glTF reads 1/120
            const TakeDifference d = compareTakes(source, c.start, back);
            QVERIFY2(d.missingJoint.isEmpty(), qPrintable(d.missingJoint));
            QVERIFY(d.anglesCompared);
            qInfo("%s: %d frames, max joint distance %.3g, max bone-angle difference %.5f deg",
                  qPrintable(c.file), c.frames, d.distance, d.angle);
            QVERIFY2(d.distance < 1e-4 * height, qPrintable(QString::number(d.distance)));
            QVERIFY2(d.angle < 0.01, qPrintable(QString::number(d.angle)));
        }
        QFile json(r.manifestJson);
        QVERIFY(json.open(QIODevice::ReadOnly));
        QCOMPARE(QJsonDocument::fromJson(json.readAll()).object().value(QStringLiteral("format")).toString(), QStringLiteral("glb"));
    }

    void oneFilePerTake()
    {
        Take source;
        LoadError error;
        QVERIFY(readTake(kTake, source, error));
        QTemporaryDir tmp;
        ExportOptions options;
        options.format = ExportFormat::Glb;
        options.oneFilePerTake = true;
        const ExportResult r = ClipExporter::exportTake(source, QStringLiteral("13_29"), threeClips(source.motion.frameCount()),
                                                        tmp.path(), options);
        QVERIFY2(r.ok(), qPrintable(r.error));
        QCOMPARE(r.clips.size(), 3);
        for (const ExportedClip &c : r.clips)
            QCOMPARE(c.file, QStringLiteral("13_29.glb"));
        const QStringList expected{QStringLiteral("jumping jacks"), QStringLiteral("twist"), QStringLiteral("twist_2")};
        QStringList names;
        QVERIFY2(AssimpReader::animationNames(tmp.filePath(QStringLiteral("13_29.glb")), names, error), qPrintable(error.toString()));
        QCOMPARE(names, expected);
        for (int i = 0; i < r.clips.size(); ++i) {
            QCOMPARE(r.clips[i].animation, expected[i]);
            Take back;
            AssimpReadOptions pick;
            pick.animationIndex = i;
            QVERIFY2(AssimpReader::readFile(tmp.filePath(QStringLiteral("13_29.glb")), back, error, pick), qPrintable(error.toString()));
            QCOMPARE(back.motion.frameCount(), r.clips[i].frames);
            const TakeDifference d = compareTakes(source, r.clips[i].start, back);
            QVERIFY2(d.missingJoint.isEmpty(), qPrintable(d.missingJoint));
            QVERIFY(d.anglesCompared);
            QVERIFY2(d.distance < 1e-4 * 25.98, qPrintable(QString::number(d.distance)));
            QVERIFY2(d.angle < 0.01, qPrintable(QString::number(d.angle)));
        }
        QFile json(r.manifestJson);
        QVERIFY(json.open(QIODevice::ReadOnly));
        const QJsonObject manifest = QJsonDocument::fromJson(json.readAll()).object();
        QCOMPARE(manifest.value(QStringLiteral("format")).toString(), QStringLiteral("glb"));
        QCOMPARE(manifest.value(QStringLiteral("clips")).toArray().at(2).toObject().value(QStringLiteral("animation")).toString(),
                 QStringLiteral("twist_2"));
    }

    void glbHeaderIsValid()
    {
        Take source;
        LoadError error;
        QVERIFY(readTake(kTake, source, error));
        const QByteArray glb = GltfWriter::toGlb(source.skeleton, source.motion, {GltfClip{QStringLiteral("all"), 0, 9}});
        QVERIFY(glb.startsWith("glTF"));
        QCOMPARE(glb.size() % 4, 0);
        quint32 length = 0;
        std::memcpy(&length, glb.constData() + 8, 4);
        QCOMPARE(qsizetype(length), glb.size());
    }

    void bvhIgnoresOneFile()
    {
        // The layout choice only exists for glTF; BVH ignores it and still writes a file per clip.
        Take source;
        LoadError error;
        QVERIFY(readTake(kTake, source, error));
        QTemporaryDir tmp;
        ExportOptions options;
        options.oneFilePerTake = true;
        const ExportResult r = ClipExporter::exportTake(source, QStringLiteral("13_29"), threeClips(source.motion.frameCount()),
                                                        tmp.path(), options);
        QVERIFY(r.ok());
        QCOMPARE(r.clips[1].file, QStringLiteral("13_29_02_twist.bvh"));
    }
};

QTEST_GUILESS_MAIN(TestGltfWriter)
#include "tst_gltfwriter.moc"
