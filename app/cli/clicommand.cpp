// SPDX-License-Identifier: GPL-3.0-or-later
#include "clicommand.h"

#include <QCoreApplication>

#include <algorithm>
#include <charconv>
#include <cstdio>

namespace mocapcut::cli {

namespace {

std::vector<std::unique_ptr<CliCommand>> &registry()
{
    static std::vector<std::unique_ptr<CliCommand>> commands;
    return commands;
}

} // namespace

void CliRegistry::add(std::unique_ptr<CliCommand> command)
{
    registry().push_back(std::move(command));
}

std::vector<const CliCommand *> CliRegistry::all()
{
    std::vector<const CliCommand *> result;
    for (const auto &c : registry())
        result.push_back(c.get());
    std::sort(result.begin(), result.end(), [](const CliCommand *a, const CliCommand *b) { return a->name() < b->name(); });
    return result;
}

const CliCommand *CliRegistry::find(const QString &name)
{
    for (const auto &c : registry())
        if (c->name() == name)
            return c.get();
    return nullptr;
}

void writeOut(const QByteArray &bytes)
{
    std::fwrite(bytes.constData(), 1, static_cast<size_t>(bytes.size()), stdout);
}

void writeOut(const QString &text)
{
    writeOut(text.toUtf8());
}

void writeErr(const QString &text)
{
    const QByteArray bytes = text.toUtf8();
    std::fwrite(bytes.constData(), 1, static_cast<size_t>(bytes.size()), stderr);
}

QString someNames(const QStringList &names)
{
    constexpr qsizetype kNamesShown = 10;
    const QString shown = names.mid(0, kNamesShown).join(QStringLiteral(", "));
    if (names.size() <= kNamesShown)
        return shown;
    return QCoreApplication::translate("Cli", "%1 \u2026 and %n more", nullptr, int(names.size() - kNamesShown)).arg(shown);
}

QString labelsFromOtherPerformersNote(const QStringList &names)
{
    if (names.isEmpty())
        return {};
    return QCoreApplication::translate("Cli", "note: no curated take is of the performer of %n take(s) (by the bone lengths): %1; their labels "
                                              "come from other people's takes: check them, whatever their confidence",
                                       nullptr, int(names.size()))
               .arg(someNames(names))
        + QLatin1Char('\n');
}

int usageError(const QString &message)
{
    writeErr(QCoreApplication::translate("Cli", "%1: %2\nTry '%1 --help' for more information.\n")
                 .arg(QCoreApplication::applicationName(), message));
    return ExitUsage;
}

double tidy(double value)
{
    // The value QString::number(value, 'g', 7) prints, read back; without the QString
    // (listing a thousand takes tidies every clip's length).
    char text[40];
    const auto printed = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 7);
    double out = value;
    if (printed.ec == std::errc())
        std::from_chars(text, printed.ptr, out);
    return out;
}

} // namespace mocapcut::cli
