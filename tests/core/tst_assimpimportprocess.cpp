// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the FBX/glTF import helper process: it gives the same take and the same errors
// as reading in process, and a helper that crashes or hangs costs only that import.
#include "i18n/translationmanager.h"
#include "io/assimpimportprocess.h"
#include "io/assimpreader.h"
#include "io/takecodec.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;

namespace {

const QString kFormats = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/formats/");

/** A stand-in helper: a shell script with the given body. */
QString script(const QTemporaryDir &dir, const char *name, const QByteArray &body)
{
    const QString path = dir.filePath(QString::fromLatin1(name));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write("#!/bin/sh\n" + body + "\n") < 0)
        return QString();
    f.close();
    f.setPermissions(QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    return path;
}

} // namespace

class TestAssimpImportProcess : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
#ifndef MOCAPCUT_IMPORT_PATH
        QSKIP("mocapcut-import is not built");
#endif
        // The helper speaks this process's language, here English with its plural forms.
        QVERIFY(mTranslations.setLanguage(QStringLiteral("en")));
    }

    void sameTakeAsInProcess_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("fbx") << QStringLiteral("cmu_13_29_first6s_blender.fbx");
        QTest::newRow("glb") << QStringLiteral("cmu_13_29_first6s_blender.glb");
        QTest::newRow("partial keys") << QStringLiteral("partial_keys.gltf");
    }

    void sameTakeAsInProcess()
    {
#ifdef MOCAPCUT_IMPORT_PATH
        QFETCH(QString, file);
        Take here, there;
        LoadError error;
        QVERIFY(AssimpReader::readFile(kFormats + file, here, error));
        QVERIFY2(AssimpImportProcess::readFile(QStringLiteral(MOCAPCUT_IMPORT_PATH), kFormats + file, there, error),
                 qPrintable(error.toString()));
        QCOMPARE(there.skeleton, here.skeleton);
        QCOMPARE(there.motion, here.motion);
        QCOMPARE(there.warnings, here.warnings);
        QCOMPARE(there.formatName, here.formatName);
        QCOMPARE(there.sourcePath, here.sourcePath);
#endif
    }

    void sameErrorsAsInProcess()
    {
#ifdef MOCAPCUT_IMPORT_PATH
        for (const QString &file : {QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/broken/glb_bad_json.glb"),
                                    kFormats + QStringLiteral("no_animation.gltf")}) {
            Take take;
            LoadError here, there;
            QVERIFY(!AssimpReader::readFile(file, take, here));
            QVERIFY(!AssimpImportProcess::readFile(QStringLiteral(MOCAPCUT_IMPORT_PATH), file, take, there));
            QCOMPARE(there.message, here.message);
            QCOMPARE(there.file, file);
        }
#endif
    }

    void crashingHelper()
    {
        QTemporaryDir dir;
        const QString helper = script(dir, "crash", "kill -SEGV $$");
        Take take;
        LoadError error;
        QVERIFY(!AssimpImportProcess::readFile(helper, kFormats + QStringLiteral("huesitos.fbx"), take, error));
        QVERIFY2(error.message.contains(QStringLiteral("crashed while reading huesitos.fbx")), qPrintable(error.message));
    }

    void hangingHelperIsStopped()
    {
        QTemporaryDir dir;
        const QString helper = script(dir, "hang", "exec sleep 30");
        Take take;
        LoadError error;
        QElapsedTimer clock;
        clock.start();
        QVERIFY(!AssimpImportProcess::readFile(helper, kFormats + QStringLiteral("huesitos.fbx"), take, error, {}, {}, {}, 500));
        QVERIFY(clock.elapsed() < 10'000);
        QVERIFY2(error.message.contains(QStringLiteral("did not finish reading huesitos.fbx")), qPrintable(error.message));
    }

    void cancelStopsTheHelper()
    {
        QTemporaryDir dir;
        const QString helper = script(dir, "slow", "echo 'progress 500' >&2; exec sleep 30");
        Take take;
        LoadError error;
        qint64 seen = -1;
        QVERIFY(!AssimpImportProcess::readFile(helper, kFormats + QStringLiteral("huesitos.fbx"), take, error, {},
                                               [&](qint64 done, qint64) { seen = done; return done < 500; }));
        QVERIFY(error.cancelled);
        QCOMPARE(seen, 500);
    }

    void garbageFromTheHelper()
    {
        QTemporaryDir dir;
        const QString helper = script(dir, "garbage", "printf 'Tnot a take'");
        Take take;
        LoadError error;
        QVERIFY(!AssimpImportProcess::readFile(helper, kFormats + QStringLiteral("huesitos.fbx"), take, error));
        QVERIFY2(error.message.contains(QStringLiteral("gave no take for huesitos.fbx")), qPrintable(error.message));
    }

    void codecRejectsDamage()
    {
        Take take;
        LoadError error;
        QVERIFY(AssimpReader::readFile(kFormats + QStringLiteral("huesitos.fbx"), take, error));
        const QByteArray bytes = TakeCodec::encode(take);
        Take back;
        QVERIFY(TakeCodec::decode(bytes, back));
        QCOMPARE(back.motion, take.motion);
        QVERIFY(!TakeCodec::decode(bytes.chopped(1), back));
        QVERIFY(!TakeCodec::decode(bytes.left(40), back));
        QVERIFY(!TakeCodec::decode(QByteArray(), back));
    }

private:
    TranslationManager mTranslations;
};

QTEST_GUILESS_MAIN(TestAssimpImportProcess)
#include "tst_assimpimportprocess.moc"
