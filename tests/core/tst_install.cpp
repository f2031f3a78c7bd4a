// SPDX-License-Identifier: GPL-3.0-or-later
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

/**
 * Installs the build tree into a temporary prefix with `cmake --install` and
 * checks the installed tree the way a packager would: binaries answer
 * --version, the desktop entry validates, the MIME XML is well-formed and the
 * icon, sample take and licences are where the desktop expects them.
 */
class TestInstall : public QObject {
    Q_OBJECT
private:
    QTemporaryDir mPrefix;

    QString installed(const QString &relative) const { return mPrefix.filePath(relative); }

    static QByteArray run(const QString &program, const QStringList &args, int *exitCode,
                          const QProcessEnvironment &env = QProcessEnvironment::systemEnvironment())
    {
        QProcess p;
        p.setProcessEnvironment(env);
        p.start(program, args);
        if (!p.waitForFinished(120000)) {
            *exitCode = -1;
            return p.readAllStandardError();
        }
        *exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
        return p.readAllStandardOutput() + p.readAllStandardError();
    }

private slots:
    void initTestCase()
    {
        QVERIFY(mPrefix.isValid());
        int code = 0;
        const QByteArray out = run(QStringLiteral(MOCAPCUT_CMAKE_COMMAND),
                                   {QStringLiteral("--install"), QStringLiteral(MOCAPCUT_BINARY_DIR),
                                    QStringLiteral("--prefix"), mPrefix.path()},
                                   &code);
        QVERIFY2(code == 0, out.constData());
    }

    void binariesAnswerVersion_data()
    {
        QTest::addColumn<QString>("binary");
        QTest::newRow("cli") << QStringLiteral("bin/mocapcut-cli");
#ifdef MOCAPCUT_GUI_PATH
        // Builds without the UI (e.g. the sanitizer step) install only the CLI.
        QTest::newRow("editor") << QStringLiteral("bin/mocapcut");
#endif
    }
    void binariesAnswerVersion()
    {
        QFETCH(QString, binary);
        const QString path = installed(binary);
        QVERIFY2(QFileInfo(path).isExecutable(), qPrintable(path));
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        int code = 0;
        const QByteArray out = run(path, {QStringLiteral("--version")}, &code, env);
        QCOMPARE(code, 0);
        QVERIFY2(out.contains(MOCAPCUT_VERSION), out.constData());
    }

    void desktopEntryValidates()
    {
        const QString desktop = installed(QStringLiteral("share/applications/io.github.mocapcut.MocapCut.desktop"));
        QVERIFY(QFile::exists(desktop));
        const QString validator = QStandardPaths::findExecutable(QStringLiteral("desktop-file-validate"));
        if (validator.isEmpty())
            QSKIP("desktop-file-validate is not installed (scripts/setup-deps.sh installs desktop-file-utils)");
        int code = 0;
        const QByteArray out = run(validator, {desktop}, &code);
        QVERIFY2(code == 0, out.constData());
        QFile f(desktop);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY(text.contains("Name[zh_CN]="));
        QVERIFY(text.contains("application/x-mocapcut-project"));
    }

    void mimeXmlIsWellFormed()
    {
        QFile f(installed(QStringLiteral("share/mime/packages/io.github.mocapcut.MocapCut.xml")));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&f);
        QStringList types;
        while (!xml.atEnd()) {
            if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("mime-type"))
                types << xml.attributes().value(QLatin1String("type")).toString();
        }
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QVERIFY(types.contains(QStringLiteral("application/x-mocapcut-project")));
        QVERIFY(types.contains(QStringLiteral("application/x-bvh")));
        QVERIFY(types.contains(QStringLiteral("application/x-amc")));
    }

    void iconAndSampleAreInstalled()
    {
        QVERIFY(QFile::exists(installed(QStringLiteral("share/icons/hicolor/scalable/apps/io.github.mocapcut.MocapCut.svg"))));
        QFile sample(installed(QStringLiteral("share/mocapcut/samples/13_29.bvh")));
        QVERIFY(sample.open(QIODevice::ReadOnly));
        QVERIFY(sample.read(9) == "HIERARCHY");
        QFile readme(installed(QStringLiteral("share/mocapcut/samples/README.md")));
        QVERIFY(readme.open(QIODevice::ReadOnly));
        QVERIFY(readme.readAll().contains("mocap.cs.cmu.edu"));
    }

    /** Help > User Guide reads these: both languages, and every screenshot each one shows. */
    void userGuideIsInstalled_data()
    {
        QTest::addColumn<QString>("guide");
        QTest::newRow("en") << QStringLiteral("USER-GUIDE.md");
        QTest::newRow("zh_CN") << QStringLiteral("USER-GUIDE.zh_CN.md");
    }
    void userGuideIsInstalled()
    {
        QFETCH(QString, guide);
        const QDir docs(installed(QStringLiteral("share/doc/mocapcut")));
        QFile f(docs.filePath(guide));
        QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(f.fileName()));
        const QString text = QString::fromUtf8(f.readAll());
        QVERIFY(text.contains(QStringLiteral("mocapcut-cli")));
        static const QRegularExpression image(QStringLiteral(R"(!\[[^\]]*\]\(([^)\s]+\.png)\))"));
        int images = 0;
        for (auto it = image.globalMatch(text); it.hasNext(); ++images) {
            const QString png = it.next().captured(1);
            QVERIFY2(QFileInfo(docs.filePath(png)).size() > 0, qPrintable(png));
        }
        QVERIFY(images >= 5);
    }
};

QTEST_GUILESS_MAIN(TestInstall)
#include "tst_install.moc"
