// SPDX-License-Identifier: GPL-3.0-or-later
// The take-format registry: readTake(), takeAnimations(), the dialogs' name filter and the help
// texts all come from TakeFormat::all(); real files of each format read through it.
#include "io/takeformat.h"
#include "io/takereader.h"

#include <QTest>

using namespace mocapcut;

namespace {
QString data(const char *relative)
{
    return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/") + QLatin1String(relative);
}
} // namespace

class TestTakeFormat : public QObject {
    Q_OBJECT
private slots:
    void registryListsEveryReadableSuffix()
    {
        QCOMPARE(takeSuffixes(), QStringList({QStringLiteral("bvh"), QStringLiteral("amc"), QStringLiteral("fbx"),
                                              QStringLiteral("gltf"), QStringLiteral("glb"), QStringLiteral("dae")}));
        QCOMPARE(takeSuffixList(), QStringLiteral(".bvh, .amc, .fbx, .gltf, .glb, .dae"));
        QCOMPARE(takeFormatNames(), QStringLiteral("BVH, ASF/AMC, FBX, glTF/GLB, Collada"));
        for (const QString &suffix : takeSuffixes()) {
            const TakeFormat *format = TakeFormat::forSuffix(suffix);
            QVERIFY2(format, qPrintable(suffix));
            QVERIFY(format->suffixes().contains(suffix));
            QCOMPARE(TakeFormat::forSuffix(suffix.toUpper()), format); // TAKE.BVH from a Windows share
            QVERIFY(!format->dialogName().isEmpty());
        }
        QCOMPARE(TakeFormat::forSuffix(QStringLiteral("gltf")), TakeFormat::forSuffix(QStringLiteral("glb")));
        QVERIFY(TakeFormat::forSuffix(QStringLiteral("asf")) == nullptr); // a skeleton, not a take
        QVERIFY(TakeFormat::forPath(QStringLiteral("notes.txt")) == nullptr);
        QVERIFY(TakeFormat::forPath(QStringLiteral("no_suffix")) == nullptr);
        QVERIFY(!TakeFormat::forPath(QStringLiteral("a/b/13_29.BVH"))->hasSeveralAnimations());
        QVERIFY(TakeFormat::forPath(QStringLiteral("walk.fbx"))->hasSeveralAnimations());
    }

    void nameFilterHasAllTakesThenEachFormat()
    {
        const QStringList filters = takeNameFilter().split(QStringLiteral(";;"));
        QCOMPARE(filters.size(), qsizetype(TakeFormat::all().size()) + 1);
        QCOMPARE(filters.front(), QStringLiteral("Motion capture takes (*.bvh *.amc *.fbx *.gltf *.glb *.dae)"));
        QCOMPARE(filters[1], QStringLiteral("BVH files (*.bvh)"));
        QCOMPARE(filters[2], QStringLiteral("CMU ASF/AMC (*.amc)"));
        QCOMPARE(filters[4], QStringLiteral("glTF 2.0 files (*.gltf *.glb)"));
    }

    /** One real file of each format reads through readTake() with the right number of animations. */
    void realFilesReadThroughTheRegistry_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<QString>("formatName");
        QTest::newRow("bvh") << data("formats/cmu_13_29_first6s.bvh") << QStringLiteral("BVH");
        QTest::newRow("amc") << data("cmu/asf_amc/02_01.amc") << QStringLiteral("ASF/AMC");
        QTest::newRow("fbx") << data("formats/cmu_13_29_first6s_blender.fbx") << QStringLiteral("FBX");
        QTest::newRow("glb") << data("formats/cmu_13_29_first6s_blender.glb") << QStringLiteral("glTF");
    }
    void realFilesReadThroughTheRegistry()
    {
        QFETCH(QString, path);
        QFETCH(QString, formatName);
        Take take;
        LoadError error;
        QByteArray sha;
        QVERIFY2(readTake(path, take, error, {}, {}, &sha), qPrintable(error.toString()));
        QVERIFY(take.motion.frameCount() > 100);
        QCOMPARE(take.formatName, formatName);
        QCOMPARE(sha.size(), 64);
        QStringList names;
        QVERIFY2(takeAnimations(path, names, error), qPrintable(error.toString()));
        QVERIFY(!names.isEmpty());
        if (!TakeFormat::forPath(path)->hasSeveralAnimations())
            QCOMPARE(names, QStringList{QString()});
    }

    void unknownFilesAreRefusedByName()
    {
        Take take;
        LoadError error;
        QVERIFY(!readTake(QStringLiteral("/tmp/motion.c3d"), take, error));
        QCOMPARE(error.message, QStringLiteral("unknown file type '.c3d'; MocapCut reads .bvh, .amc, .fbx, .gltf, .glb, .dae files"));
        QStringList names;
        QVERIFY(!takeAnimations(QStringLiteral("/tmp/motion.c3d"), names, error));
        QVERIFY(error.message.contains(QStringLiteral(".c3d")));
        QVERIFY(!readTake(data("cmu/asf_amc/02.asf"), take, error));
        QVERIFY2(error.message.contains(QStringLiteral(".amc motion files")), qPrintable(error.message));
    }
};

QTEST_GUILESS_MAIN(TestTakeFormat)
#include "tst_takeformat.moc"
