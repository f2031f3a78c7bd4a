// The MocapCut editor: parses the command line, sets up the application and
// opens the files it was given. Everything else lives in mocapcut_ui.
#include "buildinfo.h"
#include "io/assimpimportprocess.h"
#include "groundtruth/groundtruthcontroller.h"
#include "i18n/translationmanager.h"
#include "theme.h"
#include "window/mainwindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSettings>
#include <QTimer>

namespace {

/** True for the options that only print text, so that they work without a display (over ssh, in scripts). */
bool onlyPrints(int argc, char *argv[])
{
    for (int i = 1; i < argc; ++i) {
        const QByteArray a(argv[i]);
        if (a == "-h" || a == "--help" || a == "--help-all" || a == "-v" || a == "--version" || a == "-?")
            return true;
    }
    return false;
}

} // namespace

int main(int argc, char *argv[])
{
    if (onlyPrints(argc, argv) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("MocapCut"));
    QApplication::setOrganizationDomain(QStringLiteral("mocapcut.github.io"));
    QApplication::setApplicationName(QStringLiteral("MocapCut"));
    QApplication::setApplicationDisplayName(QStringLiteral("MocapCut"));
    QApplication::setApplicationVersion(mocapcut::BuildInfo::versionLine());
    QApplication::setDesktopFileName(QStringLiteral("io.github.mocapcut.MocapCut"));

    // Installed before the first translated string (the --help text below). --lang applies to
    // this session only; View > Language changes and remembers the choice.
    mocapcut::TranslationManager translations;
    translations.setLanguage(mocapcut::TranslationManager::startupLanguage(
        mocapcut::TranslationManager::languageFromArguments(QCoreApplication::arguments())));
    // A file that crashes or hangs Assimp must cost only its import, not the editor.
    mocapcut::AssimpImportProcess::useHelperBesideApplication();

    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "main", "Interactive segmentation of motion-capture takes into clips."));
    parser.addHelpOption();
    parser.addVersionOption();
    QCommandLineOption langOption(QStringLiteral("lang"),
                                  QCoreApplication::translate("main", "User interface language (e.g. en, zh_CN)."),
                                  QCoreApplication::translate("main", "language"));
    parser.addOption(langOption);
    QCommandLineOption groundTruthOption(QStringLiteral("ground-truth"),
                                         QCoreApplication::translate("main", "Ground-truth JSON of the take opened first (true cuts and scores)."),
                                         QCoreApplication::translate("main", "file"));
    parser.addOption(groundTruthOption);
    parser.addPositionalArgument(QStringLiteral("files"),
                                 QCoreApplication::translate("main", "Takes (.bvh, .amc, .fbx, .gltf, .glb, .dae) or a project (.mocapcut) to open."),
                                 QStringLiteral("[files...]"));
    parser.process(app);

    mocapcut::applyEditorTheme(app);
    mocapcut::MainWindow window;
    window.show();
    const QStringList files = parser.positionalArguments();
    const QString groundTruth = parser.value(groundTruthOption);
    if (!files.isEmpty())
        QTimer::singleShot(0, &window, [&window, files, groundTruth] {
            // Opening runs a modal progress loop, so the take is current once openPaths returns.
            if (window.openPaths(files) && !groundTruth.isEmpty())
                window.groundTruth()->importFile(groundTruth);
        });
    return app.exec();
}
