// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QCommandLineParser>
#include <QString>
#include <QStringList>
#include <memory>
#include <vector>


namespace mocapcut::cli {

/** Process exit codes of mocapcut-cli (documented in --help). */
enum ExitCode : int {
    ExitOk = 0,        ///< everything worked
    ExitUsage = 1,     ///< bad command line: unknown command/option, missing or invalid argument
    ExitBadInput = 2,  ///< an input file could not be read or analysed ("file:line:col: message" on stderr)
};

/** What main() hands every command besides the parsed options. */
struct CliContext {
    QStringList files;   ///< positional arguments after the command name
    QString language;    ///< --lang value (kept for the translation work; may be empty)
};

/**
 * One subcommand of mocapcut-cli ("info", "detect", ...).
 *
 * Adding a subcommand needs no edit anywhere else: put a CliCommand subclass in
 * its own app/cli/cmd_<name>.cpp (the CMake glob picks it up) and register it
 * there with a file-scope object
 *
 *     static const CliRegistration<MyCommand> registration;
 *
 * The registration runs during static initialisation and is safe because
 * the app/cli sources are compiled straight into the executable (not a static library,
 * whose unreferenced objects the linker would drop) and CliRegistry keeps its
 * list in a function-local static (no initialisation-order problem).
 * main() then lists, dispatches and shows help for whatever is registered.
 */
class CliCommand {
public:
    virtual ~CliCommand() = default;
    /** The word typed after mocapcut-cli. */
    virtual QString name() const = 0;
    /** One translated line for the command list and the command's --help. */
    virtual QString summary() const = 0;
    /** Synopsis of the positional arguments after the name, e.g. "FILE..." (for --help). */
    virtual QString synopsis() const = 0;
    /** Adds the command's own options and positional-argument help. */
    virtual void addOptions(QCommandLineParser &parser) const = 0;
    /** Runs the command; returns an ExitCode. Writes results to stdout, problems to stderr. */
    virtual int run(const QCommandLineParser &parser, const CliContext &context) const = 0;
};

/** The registered subcommands, sorted by name. */
class CliRegistry {
public:
    static void add(std::unique_ptr<CliCommand> command);
    static std::vector<const CliCommand *> all();
    /** The command with this name, or nullptr. */
    static const CliCommand *find(const QString &name);
};

/** A file-scope instance registers Command with the CliRegistry (see CliCommand). */
template<typename Command>
struct CliRegistration {
    CliRegistration() { CliRegistry::add(std::make_unique<Command>()); }
};

/** Writes UTF-8 text to stdout / stderr (no newline added). */
void writeOut(const QString &text);
void writeOut(const QByteArray &bytes);
void writeErr(const QString &text);

/**
 * The first ten of names joined with ", ", and "… and N more" after them when there are more:
 * a message about hundreds of takes stays one readable line.
 */
QString someNames(const QStringList &names);

/**
 * The note (a line for stderr, empty for no names) for the takes whose labels came from other
 * performers' takes only (LibraryProposal::labelledFromOtherPerformersOnly()): across performers the library
 * recognises exercises poorly (docs/EVALUATION.md), so the labels need checking whatever their
 * confidence. One line for any number of takes (someNames()).
 */
QString labelsFromOtherPerformersNote(const QStringList &names);

/** A usage problem: prints "mocapcut-cli: <message>" and a --help hint on stderr, returns ExitUsage. */
int usageError(const QString &message);

/** Rounds a float to 7 significant digits for JSON/CSV output, so 0.1f prints as 0.1. */
double tidy(double value);

} // namespace mocapcut::cli
