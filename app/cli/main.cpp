// SPDX-License-Identifier: GPL-3.0-or-later
// mocapcut-cli: batch front end of MocapCut. Subcommands live in cmd_<name>.cpp and
// register themselves (see clicommand.h); this file only parses the global options
// and dispatches, so adding a subcommand never touches it.
#include "buildinfo.h"
#include "clicommand.h"
#include "i18n/translationmanager.h"
#include "io/assimpimportprocess.h"
#include "io/takeformat.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QStringList>

#include <memory>

using namespace mocapcut::cli;

namespace {

QString commandList()
{
    QString text = QCoreApplication::translate("Cli", "Commands:") + QLatin1Char('\n');
    for (const CliCommand *c : CliRegistry::all())
        text += QStringLiteral("  %1  %2\n").arg(c->name(), -10).arg(c->summary());
    return text;
}

QString exitCodeHelp()
{
    return QCoreApplication::translate("Cli", "Exit codes: 0 success, 1 usage error, 2 unreadable or unusable input file.");
}

void showVersion()
{
    writeOut(QStringLiteral("%1 %2\n").arg(QCoreApplication::applicationName(), QCoreApplication::applicationVersion()));
}

/**
 * Charts (evaluate --plot) draw text, which needs a QGuiApplication; every other
 * command runs with a plain QCoreApplication so it works without any platform plugin.
 */
bool needsGui(int argc, char *argv[])
{
    for (int i = 1; i < argc; ++i) {
        const QByteArray arg(argv[i]);
        if (arg == "--plot" || arg == "-plot" || arg.startsWith("--plot=") || arg.startsWith("-plot="))
            return true;
    }
    return false;
}

} // namespace

int main(int argc, char *argv[])
{
    std::unique_ptr<QCoreApplication> application;
    if (needsGui(argc, argv)) {
        // Headless: the offscreen platform needs no display; a platform set by the user wins.
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        application = std::make_unique<QGuiApplication>(argc, argv);
    } else {
        application = std::make_unique<QCoreApplication>(argc, argv);
    }
    QCoreApplication::setApplicationName(QStringLiteral("mocapcut-cli"));
    QCoreApplication::setApplicationVersion(mocapcut::BuildInfo::versionLine());
    QCoreApplication::setOrganizationName(QStringLiteral("MocapCut"));

    // Before the first translate(): option descriptions and help are translated while the
    // parser is set up. --lang wins, else LANGUAGE/LC_ALL/LC_MESSAGES/LANG.
    mocapcut::TranslationManager translations;
    translations.setLanguage(mocapcut::TranslationManager::commandLineLanguage(QCoreApplication::arguments()));
    // A file that crashes or hangs Assimp must not end a batch run.
    mocapcut::AssimpImportProcess::useHelperBesideApplication();

    QCommandLineParser parser;
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    const QCommandLineOption helpOption = parser.addHelpOption();
    const QCommandLineOption versionOption = parser.addVersionOption();
    const QCommandLineOption langOption(QStringLiteral("lang"),
                                        QCoreApplication::translate("Cli", "Language of messages, e.g. en or zh_CN."),
                                        QStringLiteral("LANG"));
    parser.addOption(langOption);

    // First pass: only find the command word. Its own options are unknown yet, so
    // errors are ignored here and reported by the second pass.
    parser.addPositionalArgument(QStringLiteral("command"), QCoreApplication::translate("Cli", "The command to run (listed under Commands above)."),
                                 QCoreApplication::translate("Cli", "<command> [options]", "the usage line after the program's name, as Qt's own \"[options]\""));
    parser.setApplicationDescription(QCoreApplication::translate("Cli", "Inspect motion-capture takes (%1), detect cut candidates and dump bone-angle features.").arg(mocapcut::takeFormatNames())
                                     + QStringLiteral("\n\n") + commandList() + QLatin1Char('\n') + exitCodeHelp());
    parser.parse(QCoreApplication::arguments());
    const QStringList first = parser.positionalArguments();
    if (first.isEmpty()) {
        if (parser.isSet(versionOption)) {
            showVersion();
            return ExitOk;
        }
        if (parser.isSet(helpOption)) {
            writeOut(parser.helpText());
            return ExitOk;
        }
        if (!parser.unknownOptionNames().isEmpty())
            return usageError(parser.errorText());
        return usageError(QCoreApplication::translate("Cli", "no command given"));
    }

    const CliCommand *command = CliRegistry::find(first.first());
    if (!command) {
        QStringList names;
        for (const CliCommand *c : CliRegistry::all())
            names << c->name();
        return usageError(QCoreApplication::translate("Cli", "unknown command '%1'; the commands are: %2")
                              .arg(first.first(), names.join(QLatin1String(", "))));
    }

    parser.clearPositionalArguments();
    parser.setApplicationDescription(command->summary() + QStringLiteral("\n\n") + exitCodeHelp());
    parser.addPositionalArgument(command->name(), command->summary(),
                                 command->name());
    command->addOptions(parser);
    if (!parser.parse(QCoreApplication::arguments()))
        return usageError(parser.errorText());
    if (parser.isSet(helpOption)) {
        writeOut(parser.helpText());
        return ExitOk;
    }
    if (parser.isSet(versionOption)) {
        showVersion();
        return ExitOk;
    }

    CliContext context;
    context.files = parser.positionalArguments().mid(1);
    context.language = parser.value(langOption);
    return command->run(parser, context);
}
