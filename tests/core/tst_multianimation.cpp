// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of files holding several animations (a glTF per take with a named animation per clip,
// as MocapCut itself exports them; FBX and Collada files can do the same): each animation is a
// take of its own, read alone, added to a project one take each, and found again from the
// project file by its animation number.
#include "document/project.h"
#include "project/projectio.h"
#include "io/assimpimportprocess.h"
#include "io/gltfwriter.h"
#include "io/projectreader.h"
#include "io/takereader.h"

#include "clirunner.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;

namespace {
const QString kTake = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/formats/cmu_13_29_first6s.bvh");
// Three clips of different lengths, so that a take read from the wrong animation shows.
const QList<GltfClip> kClips{{QStringLiteral("Walk"), 0, 199}, {QStringLiteral("Turn"), 200, 449}, {QStringLiteral("Walk"), 450, 719}};
} // namespace

class TestMultiAnimation : public QObject {
    Q_OBJECT

    QTemporaryDir mDir;
    QString mGlb;

private slots:
    void initTestCase()
    {
        QVERIFY(mDir.isValid());
        Take source;
        LoadError error;
        QVERIFY2(readTake(kTake, source, error), qPrintable(error.toString()));
        QCOMPARE(source.motion.frameCount(), 720);
        mGlb = mDir.filePath(QStringLiteral("moves.glb"));
        QString why;
        QVERIFY2(GltfWriter::writeFile(mGlb, source.skeleton, source.motion, kClips, &why), qPrintable(why));
    }

    void listsEveryAnimation()
    {
        QStringList names;
        LoadError error;
        QVERIFY2(takeAnimations(mGlb, names, error), qPrintable(error.toString()));
        QCOMPARE(names.size(), 3);
        // The writer keeps animation names unique (a repeated label gets "_2").
        QCOMPARE(names, (QStringList{QStringLiteral("Walk"), QStringLiteral("Turn"), QStringLiteral("Walk_2")}));
        QCOMPARE(takeDisplayName(mGlb, names, 1), QStringLiteral("moves \u2013 Turn"));
        // Unnamed or repeated names (other exporters write them) are told apart by number.
        const QStringList other{QString(), QStringLiteral("Take 001"), QStringLiteral("Take 001")};
        QCOMPARE(takeDisplayName(QStringLiteral("/x/f.fbx"), other, 0), QStringLiteral("f \u2013 1"));
        QCOMPARE(takeDisplayName(QStringLiteral("/x/f.fbx"), other, 2), QStringLiteral("f \u2013 3"));
        // A BVH is one take named after its file.
        QVERIFY(takeAnimations(kTake, names, error));
        QCOMPARE(names.size(), 1);
        QCOMPARE(takeDisplayName(kTake, names, 0), QStringLiteral("cmu_13_29_first6s"));
    }

    void readsTheAnimationAsked()
    {
        for (int a = 0; a < kClips.size(); ++a) {
            Take take;
            LoadError error;
            QVERIFY2(readTake(mGlb, take, error, {}, {}, nullptr, a), qPrintable(error.toString()));
            QCOMPARE(take.motion.frameCount(), kClips[a].last - kClips[a].first + 1);
        }
        Take take;
        LoadError error;
        QVERIFY(!readTake(mGlb, take, error, {}, {}, nullptr, 3));
        QVERIFY2(error.message.contains(QLatin1String("3")), qPrintable(error.message));
    }

    void helperProcessListsThemToo()
    {
#ifndef MOCAPCUT_IMPORT_PATH
        QSKIP("mocapcut-import is not built");
#else
        QStringList names;
        LoadError error;
        QVERIFY2(AssimpImportProcess::animationNames(QStringLiteral(MOCAPCUT_IMPORT_PATH), mGlb, names, error),
                 qPrintable(error.toString()));
        QCOMPARE(names, (QStringList{QStringLiteral("Walk"), QStringLiteral("Turn"), QStringLiteral("Walk_2")}));
        QFile broken(mDir.filePath(QStringLiteral("broken.glb")));
        QVERIFY(broken.open(QIODevice::WriteOnly));
        broken.write("glTF not really");
        broken.close();
        QVERIFY(!AssimpImportProcess::animationNames(QStringLiteral(MOCAPCUT_IMPORT_PATH), broken.fileName(), names, error));
        QVERIFY2(!error.message.isEmpty() && error.file == broken.fileName(), qPrintable(error.toString()));
#endif
    }

    void oneTakePerAnimationInAProject()
    {
        std::vector<TakeData> takes;
        LoadError error;
        QVERIFY2(loadNewTakes(mGlb, takes, error, false), qPrintable(error.toString()));
        QCOMPARE(int(takes.size()), 3);
        Project project;
        for (int a = 0; a < 3; ++a) {
            QCOMPARE(takes[size_t(a)].source.animation, a);
            QCOMPARE(takes[size_t(a)].cuts.frameCount(), kClips[a].last - kClips[a].first + 1);
            QVERIFY(takes[size_t(a)].features);
            project.addTake(std::move(takes[size_t(a)]));
        }
        QCOMPARE(project.indexOfSource(QFileInfo(mGlb).absoluteFilePath(), 2), 2);
        QCOMPARE(project.indexOfSource(QFileInfo(mGlb).absoluteFilePath(), 3), -1);

        // Only the animations not yet in the project are read.
        QVERIFY(loadNewTakes(mGlb, takes, error, false, {}, {}, std::nullopt, [](int a) { return a == 1; }));
        QCOMPARE(int(takes.size()), 1);
        QCOMPARE(takes[0].source.animation, 1);

        // Saved and opened again, each take reads its own animation.
        const QString path = mDir.filePath(QStringLiteral("moves.mocapcut"));
        QString why;
        QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        LoadedProject loaded;
        QVERIFY2(loadProject(path, loaded, error), qPrintable(error.toString()));
        QCOMPARE(int(loaded.data.takes.size()), 3);
        for (int a = 0; a < 3; ++a) {
            const TakeData &t = loaded.data.takes[size_t(a)];
            QCOMPARE(t.source.animation, a);
            QCOMPARE(t.source.state, SourceState::Ok);
            QCOMPARE(t.take.motion.frameCount(), kClips[a].last - kClips[a].first + 1);
        }
        QCOMPARE(loaded.data.takes[1].name, QStringLiteral("moves \u2013 Turn"));
    }

    void badAnimationNumberInAProjectFile()
    {
        // The project saved above, with its third take's animation number made negative.
        QFile f(mDir.filePath(QStringLiteral("moves.mocapcut")));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray json = f.readAll();
        f.close();
        QVERIFY(json.contains("\"animation\": 2"));
        json.replace("\"animation\": 2", "\"animation\": -1");
        QFile bad(mDir.filePath(QStringLiteral("bad.mocapcut")));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(json);
        bad.close();
        ProjectData data;
        LoadError error;
        QVERIFY(!ProjectReader::readFile(bad.fileName(), data, error));
        QVERIFY2(error.message.contains(QLatin1String("negative animation index -1")), qPrintable(error.toString()));
        QVERIFY2(error.toString().contains(QLatin1String("bad.mocapcut")), qPrintable(error.toString()));
    }

    void cliInfoListsTheAnimations()
    {
        REQUIRE_CLI();
        const testing::CliRun second = testing::runCli({QStringLiteral("info"), mGlb, QStringLiteral("--animation"), QStringLiteral("1")});
        QVERIFY2(second.exitCode == 0, second.err.constData());
        QVERIFY2(second.out.contains("\"frames\": 250"), second.out.constData());
        QVERIFY2(second.out.contains("\"take\": \"moves \u2013 Turn\""), second.out.constData());
        const testing::CliRun missing = testing::runCli({QStringLiteral("info"), mGlb, QStringLiteral("--animation"), QStringLiteral("7")});
        QCOMPARE(missing.exitCode, 1);
        QVERIFY2(missing.err.contains("3 animation"), missing.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestMultiAnimation)
#include "tst_multianimation.moc"
