// The MocapCut editor: parses the command line, sets up the application and
// opens the files it was given. Everything else lives in mocapcut_ui.
#include "mainwindow.h"
#include "theme.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSettings>
#include <QTimer>

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("MocapCut"));
    QApplication::setOrganizationDomain(QStringLiteral("mocapcut.github.io"));
    QApplication::setApplicationName(QStringLiteral("MocapCut"));
    QApplication::setApplicationDisplayName(QStringLiteral("MocapCut"));
    QApplication::setApplicationVersion(QStringLiteral(MOCAPCUT_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("io.github.mocapcut.MocapCut"));

    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "main", "Interactive segmentation of motion-capture takes into clips."));
    parser.addHelpOption();
    parser.addVersionOption();
    QCommandLineOption langOption(QStringLiteral("lang"),
                                  QCoreApplication::translate("main", "User interface language (e.g. en, zh_CN)."),
                                  QCoreApplication::translate("main", "language"));
    parser.addOption(langOption);
    parser.addPositionalArgument(QStringLiteral("files"),
                                 QCoreApplication::translate("main", "Takes (.bvh, .amc) or a project (.mocapcut) to open."),
                                 QStringLiteral("[files...]"));
    parser.process(app);
    if (parser.isSet(langOption)) {
        // Read by the translation loader at startup (View > Language stores the same key).
        QSettings().setValue(QStringLiteral("ui/language"), parser.value(langOption));
    }

    mocapcut::applyEditorTheme(app);
    mocapcut::MainWindow window;
    window.show();
    const QStringList files = parser.positionalArguments();
    if (!files.isEmpty())
        QTimer::singleShot(0, &window, [&window, files] { window.openPaths(files); });
    return app.exec();
}
