// SPDX-License-Identifier: GPL-3.0-or-later
// mocapcut-cli evaluate --method library --cross-validate: the library detector on takes it has
// not seen (each held-out take's library is the other annotated takes).
#include "evaluatelibrary.h"

#include "clicommand.h"

#include "analysis/changepointdetector.h"
#include "retrieval/labellibrary.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <map>

namespace mocapcut::cli {
namespace {

/** Cut and label scores of one detector on one take (or pooled). */
struct Scores {
    MatchCounts half, one;        ///< at +-0.5 s and +-1.0 s
    EditCount edits, byHand;      ///< at +-0.5 s
    int knownRight = 0, known = 0, unknownUnlabelled = 0, unknown = 0;
    bool labels = false;

    Scores &operator+=(const Scores &o)
    {
        half += o.half;
        one += o.one;
        edits += o.edits;
        byHand += o.byHand;
        knownRight += o.knownRight;
        known += o.known;
        unknownUnlabelled += o.unknownUnlabelled;
        unknown += o.unknown;
        labels = labels || o.labels;
        return *this;
    }
};

void scoreCuts(const GroundTruth &truth, const std::vector<int> &cuts, double dragTol, Scores &s)
{
    const MatchResult half = matchCuts(truth, cuts, 0.5);
    s.half = half.counts;
    s.one = matchCuts(truth, cuts, 1.0).counts;
    s.edits = half.editsFromCandidates(dragTol);
    s.byHand = half.editsFromEmpty();
}

/** Label of each frame by the segments (empty where none). */
QStringList frameLabels(const std::vector<GroundTruth::Segment> &segments, int n)
{
    QStringList out(n);
    for (const GroundTruth::Segment &s : segments)
        for (int f = std::max(0, s.start); f <= std::min(n - 1, s.end); ++f)
            out[f] = s.label;
    return out;
}

QString ratio(int a, int b)
{
    return b > 0 ? QStringLiteral("%1 (%2/%3)").arg(double(a) / b, 0, 'f', 3).arg(a).arg(b) : QStringLiteral("-");
}

QString row(const QString &take, const QString &method, const Scores &s)
{
    return QCoreApplication::translate("Cli", "%1 %2  +-0.5 s P %3 R %4 F1 %5 (%6/%7/%8)  +-1.0 s F1 %9  edits %10 (del %11 ins %12 drag %13) vs by hand %14  "
                                              "mean |off| %15 s  labels known %16  unknown left unlabelled %17")
        .arg(take, -6)
        .arg(method, -11)
        .arg(s.half.precision(), 0, 'f', 3)
        .arg(s.half.recall(), 0, 'f', 3)
        .arg(s.half.f1(), 0, 'f', 3)
        .arg(s.half.matched)
        .arg(s.half.detected)
        .arg(s.half.truth)
        .arg(s.one.f1(), 0, 'f', 3)
        .arg(s.edits.total())
        .arg(s.edits.deletes)
        .arg(s.edits.inserts)
        .arg(s.edits.drags)
        .arg(s.byHand.total())
        .arg(s.half.meanAbsOffsetSeconds(), 0, 'f', 3)
        .arg(s.labels ? ratio(s.knownRight, s.known) : QStringLiteral("-"))
        .arg(s.labels ? ratio(s.unknownUnlabelled, s.unknown) : QStringLiteral("-"));
}

QJsonObject toJson(const Scores &s)
{
    QJsonObject o;
    auto counts = [](const MatchCounts &c) {
        return QJsonObject{{QStringLiteral("matched"), c.matched}, {QStringLiteral("detected"), c.detected}, {QStringLiteral("true"), c.truth},
                           {QStringLiteral("precision"), c.precision()}, {QStringLiteral("recall"), c.recall()}, {QStringLiteral("f1"), c.f1()},
                           {QStringLiteral("meanAbsOffsetSeconds"), c.matched > 0 ? QJsonValue(c.meanAbsOffsetSeconds()) : QJsonValue()}};
    };
    o[QStringLiteral("tol0.5")] = counts(s.half);
    o[QStringLiteral("tol1.0")] = counts(s.one);
    o[QStringLiteral("editsFromCandidates")] = QJsonObject{{QStringLiteral("deletes"), s.edits.deletes}, {QStringLiteral("inserts"), s.edits.inserts},
                                                           {QStringLiteral("drags"), s.edits.drags}, {QStringLiteral("total"), s.edits.total()}};
    o[QStringLiteral("editsByHand")] = s.byHand.total();
    if (s.labels) {
        o[QStringLiteral("knownFrames")] = s.known;
        o[QStringLiteral("knownFramesRight")] = s.knownRight;
        o[QStringLiteral("knownFrameAccuracy")] = s.known > 0 ? QJsonValue(double(s.knownRight) / s.known) : QJsonValue();
        o[QStringLiteral("unknownFrames")] = s.unknown;
        o[QStringLiteral("unknownFramesUnlabelled")] = s.unknownUnlabelled;
        o[QStringLiteral("unknownFramesUnlabelledShare")] = s.unknown > 0 ? QJsonValue(double(s.unknownUnlabelled) / s.unknown) : QJsonValue();
    }
    return o;
}

} // namespace

int runLibraryCrossValidation(const std::vector<LibraryFoldTake> &takes, double dragTol, bool json)
{
    if (takes.size() < 2) {
        writeErr(QCoreApplication::translate("Cli", "leave-one-take-out needs at least two annotated takes\n"));
        return ExitBadInput;
    }
    Scores pooledLibrary, pooledChangePoint;
    QJsonArray perTake;
    QString text;
    for (size_t held = 0; held < takes.size(); ++held) {
        std::vector<CuratedTake> curated;
        for (size_t k = 0; k < takes.size(); ++k) {
            if (k == held)
                continue;
            CuratedTake c;
            c.features = takes[k].features;
            c.directions = takes[k].directions;
            c.boneLengths = takes[k].boneLengths;
            // The true cuts and labels, as if curated by hand (clip 0 takes the first segment's label).
            const std::vector<GroundTruth::Segment> &segs = takes[k].truth.segments;
            c.clipLabels << (segs.empty() ? QString() : segs.front().label);
            for (size_t i = 1; i < segs.size(); ++i)
                if (segs[i].label != segs[i - 1].label) {
                    c.cuts.push_back(segs[i].start);
                    c.clipLabels << segs[i].label;
                }
            curated.push_back(std::move(c));
        }
        const LabelLibrary library = LabelLibrary::build(curated);
        const LibraryFoldTake &t = takes[held];
        const LibraryProposal proposal = library.propose(*t.features, *t.directions, t.boneLengths);

        Scores lib;
        scoreCuts(t.truth, proposal.cuts, dragTol, lib);
        lib.labels = true;
        const int n = t.features->frameCount;
        const QStringList truth = frameLabels(t.truth.segments, n);
        QStringList proposed(n);
        for (const ProposedClip &c : proposal.clips)
            for (int f = std::max(0, c.first); f <= std::min(n - 1, c.last); ++f)
                proposed[f] = c.label;
        const QStringList vocabulary = library.vocabulary();
        for (int f = 1; f < n; ++f) {
            const QString &l = truth[f];
            if (l.isEmpty())
                continue;
            if (vocabulary.contains(l)) {
                ++lib.known;
                lib.knownRight += proposed[f] == l;
            } else {
                ++lib.unknown;
                lib.unknownUnlabelled += proposed[f].isEmpty();
            }
        }
        Scores cp;
        const std::vector<int> cpCuts = candidateFrames(ChangePointDetector::detectCuts(*t.features, ChangePointSettings()));
        scoreCuts(t.truth, cpCuts, dragTol, cp);
        pooledLibrary += lib;
        pooledChangePoint += cp;

        QStringList cuts, clips;
        for (int c : proposal.cuts)
            cuts << QString::number(c);
        QJsonArray clipArray;
        for (const ProposedClip &c : proposal.clips) {
            clips << QStringLiteral("%1-%2 %3 %4").arg(c.first).arg(c.last).arg(c.label.isEmpty() ? QStringLiteral("?") : c.label).arg(c.confidence, 0, 'f', 2);
            clipArray.append(QJsonObject{{QStringLiteral("first"), c.first}, {QStringLiteral("last"), c.last},
                                         {QStringLiteral("label"), c.label.isEmpty() ? QJsonValue(QJsonValue::Null) : QJsonValue(c.label)},
                                         {QStringLiteral("confidence"), c.confidence}});
        }
        text += row(t.truth.take, QStringLiteral("library"), lib) + QLatin1Char('\n');
        text += row(t.truth.take, QString::fromLatin1(ChangePointDetector::kId), cp) + QLatin1Char('\n');
        text += QCoreApplication::translate("Cli", "  library: unknown above %1 (own exercises %2 apart); cuts %3; clips %4")
                    .arg(proposal.threshold, 0, 'f', 2)
                    .arg(proposal.separation > 0 ? QString::number(proposal.separation, 'f', 2) : QStringLiteral("-"))
                    .arg(cuts.join(QLatin1Char(' ')), clips.join(QStringLiteral(" | ")))
                + QLatin1Char('\n');
        perTake.append(QJsonObject{{QStringLiteral("take"), t.truth.take},
                                   {QStringLiteral("library"), toJson(lib)},
                                   {QString::fromLatin1(ChangePointDetector::kId), toJson(cp)},
                                   {QStringLiteral("threshold"), proposal.threshold},
                                   {QStringLiteral("separation"), proposal.separation},
                                   {QStringLiteral("cuts"), QJsonArray::fromVariantList([&] {
                                        QVariantList v;
                                        for (int c : proposal.cuts)
                                            v << c;
                                        return v;
                                    }())},
                                   {QStringLiteral("clips"), clipArray}});
    }
    text += row(QCoreApplication::translate("Cli", "pooled"), QStringLiteral("library"), pooledLibrary) + QLatin1Char('\n');
    text += row(QCoreApplication::translate("Cli", "pooled"), QString::fromLatin1(ChangePointDetector::kId), pooledChangePoint) + QLatin1Char('\n');
    if (json) {
        QJsonObject o{{QStringLiteral("method"), QStringLiteral("library")},
                      {QStringLiteral("crossValidation"), QStringLiteral("leave-one-take-out")},
                      {QStringLiteral("takes"), perTake},
                      {QStringLiteral("pooled"), QJsonObject{{QStringLiteral("library"), toJson(pooledLibrary)},
                                                             {QString::fromLatin1(ChangePointDetector::kId), toJson(pooledChangePoint)}}}};
        writeOut(QJsonDocument(o).toJson(QJsonDocument::Indented));
    } else {
        writeOut(text);
    }
    return ExitOk;
}

} // namespace mocapcut::cli
