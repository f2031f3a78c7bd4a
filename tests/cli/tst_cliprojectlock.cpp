// SPDX-License-Identifier: GPL-3.0-or-later
// The CLI and the editor share the project lock: while another process holds it (here this
// test process, for the mocapcut-cli it starts), every `project` action that writes the
// project or its cache refuses with exit 2, names the holder and leaves the file unchanged;
// `project show` still reads it, and once the lock is given up the same action goes through.
#include "clirunner.h"
#include "documenttesthelpers.h"
#include "project/projectlock.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;
using mocapcut::testing::dataPath;
using mocapcut::testing::runCli;

class TestCliProjectLock : public QObject {
    Q_OBJECT
private:
    QTemporaryDir mDir;
    QString mProject;
    QString mTake;

private slots:
    void initTestCase()
    {
        REQUIRE_CLI();
        QVERIFY(mDir.isValid());
        mProject = mDir.filePath(QStringLiteral("open.mocapcut"));
        mTake = mDir.filePath(QStringLiteral("02_01.amc"));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/asf_amc/02_01.amc")), mTake));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("cmu/asf_amc/02.asf")), mDir.filePath(QStringLiteral("02.asf"))));
        QVERIFY(testing::makeCliProject(mProject, {mTake}));
        QVERIFY(QDir().mkpath(mDir.filePath(QStringLiteral("gt"))));
        // Ground truth for the take, so that import-truth has something to write.
        QFile truth(mDir.filePath(QStringLiteral("gt/02_01.json")));
        QVERIFY(truth.open(QIODevice::WriteOnly));
        truth.write(R"({"take": "02_01", "fps": 120, "frames": 343, "cuts": [170],
                        "segments": [{"start": 0, "end": 169, "label": "walk"}, {"start": 170, "end": 342, "label": "turn"}]})");
    }

    void writersRefuseWhileTheProjectIsOpen_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("add") << QStringList{QStringLiteral("add"), mProject, dataPath(QStringLiteral("cmu/asf_amc/02_03.amc"))};
        QTest::newRow("detect") << QStringList{QStringLiteral("detect"), mProject};
        QTest::newRow("import-truth") << QStringList{QStringLiteral("import-truth"), mProject, QStringLiteral("--gt-dir"), mDir.filePath(QStringLiteral("gt"))};
        QTest::newRow("cache") << QStringList{QStringLiteral("cache"), mProject};
        QTest::newRow("new --force") << QStringList{QStringLiteral("new"), mProject, QStringLiteral("--force")};
    }
    void writersRefuseWhileTheProjectIsOpen()
    {
        QFETCH(QStringList, args);
        const QByteArray before = testing::fileBytes(mProject);
        const QString cacheFolder = mProject + QStringLiteral("-cache");
        const bool hadCache = QFileInfo::exists(cacheFolder);
        {
            ProjectLock editor(mProject); // what an editor that has the project open holds
            QCOMPARE(editor.tryLock(), ProjectLock::Result::Locked);
            const testing::CliRun r = runCli(QStringList{QStringLiteral("project")} + args + QStringList{QStringLiteral("--cache-location"), QStringLiteral("project")});
            QCOMPARE(r.exitCode, 2);
            const QString err = QString::fromUtf8(r.err);
            QVERIFY2(err.contains(QStringLiteral("open.mocapcut is open in MocapCut (process %1").arg(QCoreApplication::applicationPid())), qPrintable(err));
            QVERIFY2(err.contains(QStringLiteral("the file was not changed")), qPrintable(err));
            QCOMPARE(testing::fileBytes(mProject), before);
            QCOMPARE(QFileInfo::exists(cacheFolder), hadCache);
            QVERIFY(editor.isLocked()); // the CLI did not take the editor's lock away
            // Reading is fine while it is open.
            QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("show"), mProject, QStringLiteral("--cache-location"), QStringLiteral("project")}).exitCode, 0);
        }
        // Closed in the editor: the same action writes, and gives the lock up again.
        const testing::CliRun r = runCli(QStringList{QStringLiteral("project")} + args + QStringList{QStringLiteral("--cache-location"), QStringLiteral("project")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(!QFileInfo::exists(ProjectLock::lockPathFor(mProject)));
        if (args.first() == QLatin1String("new")) // put the take back for the next rows
            QCOMPARE(runCli({QStringLiteral("project"), QStringLiteral("add"), mProject, mTake, QStringLiteral("--no-detect")}).exitCode, 0);
    }
};

QTEST_GUILESS_MAIN(TestCliProjectLock)
#include "tst_cliprojectlock.moc"
