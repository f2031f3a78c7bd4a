// SPDX-License-Identifier: GPL-3.0-or-later
#include "projectstats.h"

#include "clicommand.h"
#include "textcolumns.h"

#include "library/proposalstats.h"
#include "io/projectreader.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace mocapcut::cli {
namespace {

QJsonArray framesJson(const std::vector<int> &frames)
{
    QJsonArray out;
    for (int f : frames)
        out.append(f);
    return out;
}

/** The counts under the names `project stats --json` promises (per take and pooled alike). */
void insertCounts(QJsonObject &o, const ProposalEdits &e)
{
    o.insert(QStringLiteral("proposedCuts"), e.proposedCuts);
    o.insert(QStringLiteral("curatedCuts"), e.curatedCuts);
    o.insert(QStringLiteral("matched"), e.matched);
    o.insert(QStringLiteral("moved"), e.moved);
    o.insert(QStringLiteral("deleted"), e.deleted);
    o.insert(QStringLiteral("inserted"), e.inserted);
    o.insert(QStringLiteral("edits"), e.edits());
    o.insert(QStringLiteral("byHand"), e.byHand());
    o.insert(QStringLiteral("labelsProposed"), e.labelsProposed);
    o.insert(QStringLiteral("labelsAccepted"), e.labelsAccepted);
}

QByteArray statsJson(const ProjectProposalStats &stats)
{
    QJsonArray takes, uncurated;
    for (const TakeProposalStats &t : stats.takes) {
        QJsonObject o{{QStringLiteral("take"), t.take}, {QStringLiteral("method"), t.method}, {QStringLiteral("fps"), tidy(t.fps)},
                      {QStringLiteral("proposed"), framesJson(t.proposed)}};
        if (!t.curated) {
            o.insert(QStringLiteral("proposedCuts"), t.edits.proposedCuts);
            uncurated.append(o);
            continue;
        }
        insertCounts(o, t.edits);
        o.insert(QStringLiteral("curated"), framesJson(t.curatedCuts));
        takes.append(o);
    }
    QJsonObject pooled{{QStringLiteral("takes"), stats.curatedTakes}};
    insertCounts(pooled, stats.pooled);
    const QJsonObject root{{QStringLiteral("takes"), takes},
                           {QStringLiteral("pooled"), pooled},
                           {QStringLiteral("uncurated"), uncurated},
                           {QStringLiteral("takesWithoutProposal"), stats.takesWithoutRecord}};
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

QString statsLine(const QString &take, const QString &method, const ProposalEdits &e)
{
    return QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9 %10 %11\n")
        .arg(padToWidth(take, -14), padToWidth(method, -12))
        .arg(e.proposedCuts, 8).arg(e.curatedCuts, 7).arg(e.matched, 5).arg(e.moved, 5).arg(e.deleted, 7).arg(e.inserted, 8)
        .arg(e.edits(), 5).arg(e.byHand(), 7)
        .arg(QStringLiteral("%1/%2").arg(e.labelsAccepted).arg(e.labelsProposed), 7);
}

QString statsText(const ProjectProposalStats &stats)
{
    QString out = QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9 %10 %11\n")
                      .arg(padToWidth(QCoreApplication::translate("Cli", "take"), -14), padToWidth(QCoreApplication::translate("Cli", "method"), -12), padToWidth(QCoreApplication::translate("Cli", "proposed"), 8),
                           padToWidth(QCoreApplication::translate("Cli", "curated"), 7), padToWidth(QCoreApplication::translate("Cli", "kept"), 5), padToWidth(QCoreApplication::translate("Cli", "moved"), 5),
                           padToWidth(QCoreApplication::translate("Cli", "deleted"), 7), padToWidth(QCoreApplication::translate("Cli", "inserted"), 8), padToWidth(QCoreApplication::translate("Cli", "edits"), 5))
                      .arg(padToWidth(QCoreApplication::translate("Cli", "by hand"), 7), padToWidth(QCoreApplication::translate("Cli", "labels"), 7));
    QStringList waiting;
    for (const TakeProposalStats &t : stats.takes) {
        if (t.curated)
            out += statsLine(t.take, t.method, t.edits);
        else
            waiting << t.take;
    }
    out += statsLine(QCoreApplication::translate("Cli", "pooled"), QCoreApplication::translate("Cli", "%n take(s)", nullptr, stats.curatedTakes), stats.pooled);
    out += QCoreApplication::translate("Cli", "kept: proposed cuts within 0.5 s of a curated cut; moved: of those, more than 0.1 s away; "
              "edits = deleted + inserted + moved; by hand = the curated cuts; labels: accepted / proposed.")
        + QLatin1Char('\n');
    if (!waiting.isEmpty()) {
        // A library is mostly takes not curated yet: thousands of names on one line bury the
        // table. The first few say which; --json (the "uncurated" list) has them all.
        constexpr qsizetype kNamesShown = 10;
        QString names = waiting.mid(0, kNamesShown).join(QStringLiteral(", "));
        if (waiting.size() > kNamesShown)
            names = QCoreApplication::translate("Cli", "%1 \u2026 and %n more (--json lists them all)", nullptr,
                                                int(waiting.size() - kNamesShown))
                        .arg(names);
        out += QCoreApplication::translate("Cli", "Not curated yet, so not scored (%n take(s)): %1", nullptr, int(waiting.size()))
                   .arg(names)
            + QLatin1Char('\n');
    }
    if (stats.takesWithoutRecord > 0)
        out += QCoreApplication::translate("Cli", "%n take(s) without a recorded proposal (added without detection, or by an older MocapCut).",
                                           nullptr, stats.takesWithoutRecord)
            + QLatin1Char('\n');
    return out;
}

} // namespace

int printProposalStats(const QString &projectPath, bool json)
{
    ProjectData data;
    LoadError error;
    if (!ProjectReader::readFile(projectPath, data, error)) {
        writeErr(error.toString() + QLatin1Char('\n'));
        return ExitBadInput;
    }
    std::vector<const TakeData *> takes;
    takes.reserve(data.takes.size());
    for (const TakeData &t : data.takes)
        takes.push_back(&t);
    const ProjectProposalStats stats = proposalStatsOf(takes);
    if (json)
        writeOut(statsJson(stats));
    else
        writeOut(statsText(stats));
    return ExitOk;
}

} // namespace mocapcut::cli
