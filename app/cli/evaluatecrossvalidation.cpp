// SPDX-License-Identifier: GPL-3.0-or-later
// mocapcut-cli evaluate --cross-validate: what a setting chosen on annotated takes scores on a
// take it was not chosen on (core/analysis/crossvalidation.h says why this is the honest number).
#include "evaluatecrossvalidation.h"

#include "clicommand.h"
#include "textcolumns.h"

#include "analysis/changepointdetector.h"
#include "analysis/crossvalidation.h"
#include "analysis/detector.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

namespace mocapcut::cli {
namespace {

/** Cut frames of one setting on one take. */
using RunSetting = std::function<std::vector<int>(const FeatureSignal &)>;

struct Setting {
    QString label;
    RunSetting run;
    QJsonObject values; ///< the setting's numbers, for --json (the label is translated)
};

/** The detector's sensitivity: the requested value first, then the grid nearest first. */
std::vector<Setting> sensitivitySettings(const Detector *detector, DetectionParams params)
{
    params.method = detector->id();
    std::vector<double> values{params.param};
    for (double v : sensitivityGrid(params.param))
        if (std::abs(v - params.param) > 1e-9)
            values.push_back(v);
    std::vector<Setting> out;
    for (double v : values) {
        DetectionParams p = params;
        p.param = v;
        out.push_back({QCoreApplication::translate("Cli", "param %1").arg(v, 0, 'f', 2),
                       [detector, p](const FeatureSignal &f) { return candidateFrames(detector->detect(f, p).candidates); },
                       QJsonObject{{QStringLiteral("param"), v}}});
    }
    return out;
}

/**
 * The change-point detector's internal settings around the shipped ones (the defaults first):
 * speed weight, embedding window, number of window scales, minimum clip and penalty.
 * 4 x 4 x 2 x 2 x 8 = 512 settings, the grid the defaults were picked from; the settings of
 * --param / --min-gap come first and are a 513th when they are not on the grid.
 */
std::vector<Setting> changePointSettings(const DetectionParams &params)
{
    const ChangePointSettings shipped = ChangePointDetector::settingsFor(params);
    std::vector<ChangePointSettings> grid{shipped};
    for (double velocity : {0.0, 0.15, 0.3, 0.6})
        for (double window : {1.5, 2.0, 2.5, 3.0})
            for (int scales : {1, 3})
                for (double minSegment : {1.0, 1.5})
                    for (int k = 0; k < 8; ++k) {
                        ChangePointSettings s = shipped;
                        s.velocitySeconds = velocity;
                        s.windowSeconds = window;
                        s.windowScales = scales;
                        s.minSegmentSeconds = minSegment;
                        s.penaltySeconds = 0.15 + 0.05 * k;
                        const bool isShipped = s.velocitySeconds == shipped.velocitySeconds && s.windowSeconds == shipped.windowSeconds
                            && s.windowScales == shipped.windowScales && s.minSegmentSeconds == shipped.minSegmentSeconds
                            && std::abs(s.penaltySeconds - shipped.penaltySeconds) < 1e-9;
                        if (!isShipped)
                            grid.push_back(s);
                    }
    std::vector<Setting> out;
    for (const ChangePointSettings &s : grid)
        out.push_back({QCoreApplication::translate("Cli", "speed %1 s, window %2 s x%3, min %4 s, penalty %5 s")
                           .arg(s.velocitySeconds, 0, 'f', 2)
                           .arg(s.windowSeconds, 0, 'f', 1)
                           .arg(s.windowScales)
                           .arg(s.minSegmentSeconds, 0, 'f', 1)
                           .arg(s.penaltySeconds, 0, 'f', 2),
                       [s](const FeatureSignal &f) { return candidateFrames(ChangePointDetector::detectCuts(f, s)); },
                       QJsonObject{{QStringLiteral("speedSeconds"), s.velocitySeconds},
                                   {QStringLiteral("windowSeconds"), s.windowSeconds},
                                   {QStringLiteral("windowScales"), s.windowScales},
                                   {QStringLiteral("minSegmentSeconds"), s.minSegmentSeconds},
                                   {QStringLiteral("penaltySeconds"), s.penaltySeconds}}});
    return out;
}

/** Every setting on every take, the settings in parallel (detectors are stateless and thread-safe). */
std::vector<SettingScores> scoreSettings(const std::vector<Setting> &settings, const std::vector<AnnotatedTake> &takes, double tol)
{
    std::vector<SettingScores> scores(settings.size());
    std::vector<size_t> indices(settings.size());
    std::iota(indices.begin(), indices.end(), size_t{0});
    QtConcurrent::blockingMap(indices, [&](size_t i) {
        scores[i].label = settings[i].label;
        for (const AnnotatedTake &take : takes)
            scores[i].perTake.push_back(matchCuts(take.truth, settings[i].run(take.features), tol).counts);
    });
    return scores;
}

MatchCounts pooled(const SettingScores &s)
{
    MatchCounts c;
    for (const MatchCounts &t : s.perTake)
        c += t;
    return c;
}

QString pct(double v)
{
    return QString::number(100.0 * v, 'f', 1);
}

QString counts(const MatchCounts &c)
{
    return QStringLiteral("%1/%2/%3").arg(c.matched).arg(c.detected).arg(c.truth);
}

QJsonObject countsJson(const MatchCounts &c)
{
    return QJsonObject{{QStringLiteral("matched"), c.matched},     {QStringLiteral("detected"), c.detected},
                       {QStringLiteral("true"), c.truth},          {QStringLiteral("precision"), c.precision()},
                       {QStringLiteral("recall"), c.recall()},     {QStringLiteral("f1"), c.f1()}};
}

struct Report {
    QString method;
    QString grid; ///< "sensitivity" or "settings"
    std::vector<SettingScores> scores;
    std::vector<QJsonObject> values; ///< per setting, Setting::values
    CrossValidation cv;
};

Report makeReport(const QString &method, const QString &grid, const std::vector<Setting> &settings,
                  const std::vector<AnnotatedTake> &takes, double tol)
{
    Report r{method, grid, scoreSettings(settings, takes, tol), {}, {}};
    for (const Setting &s : settings)
        r.values.push_back(s.values);
    r.cv = leaveOneTakeOut(r.scores);
    return r;
}

QString textReport(const std::vector<Report> &reports, const std::vector<AnnotatedTake> &takes, double tol)
{
    QString out = QCoreApplication::translate("Cli", "Leave-one-take-out cross-validation at ±%1 s: for each take, the setting with the best "
                                                     "pooled F1 on the other takes is scored on that take.\n")
                      .arg(tol);
    for (const Report &r : reports) {
        const MatchCounts atDefault = pooled(r.scores.front());
        const int settings = static_cast<int>(r.scores.size());
        out += QLatin1Char('\n')
            + QCoreApplication::translate("Cli", "%1, %n setting(s) (%2); in-sample at %3: P %4 %, R %5 %, F1 %6 %", nullptr, settings)
                  .arg(r.method,
                       r.grid == QLatin1String("settings") ? QCoreApplication::translate("Cli", "internal settings")
                                                           : QCoreApplication::translate("Cli", "sensitivity"),
                       r.scores.front().label, pct(atDefault.precision()), pct(atDefault.recall()), pct(atDefault.f1()))
            + QLatin1Char('\n');
        out += QStringLiteral("  %1 %2 %3 %4 %5 %6\n")
                   .arg(padToWidth(QCoreApplication::translate("Cli", "held out"), -10))
                   .arg(padToWidth(QCoreApplication::translate("Cli", "train F1 %"), 10))
                   .arg(padToWidth(QCoreApplication::translate("Cli", "ties"), 5))
                   .arg(padToWidth(QCoreApplication::translate("Cli", "ties: match/det"), 15))
                   .arg(padToWidth(QCoreApplication::translate("Cli", "match/det/true"), 15))
                   .arg(QCoreApplication::translate("Cli", "first tied setting"));
        for (const HeldOutFold &f : r.cv.folds)
            out += QStringLiteral("  %1 %2 %3 %4 %5 %6\n")
                       .arg(padToWidth(takes[f.take].truth.take, -10))
                       .arg(pct(f.training.f1()), 10)
                       .arg(f.tiedSettings, 5)
                       .arg(QStringLiteral("%1/%2").arg(f.tiedMatched, 0, 'f', 2).arg(f.tiedDetected, 0, 'f', 2), 15)
                       .arg(counts(f.heldOut), 15)
                       .arg(r.scores[f.chosen].label);
        out += QCoreApplication::translate("Cli", "  held-out, pooled, ties averaged: P %1 %, R %2 %, F1 %3 %; first tied setting: P %4 %, R %5 %, F1 %6 %\n")
                   .arg(pct(r.cv.tiedPrecision()), pct(r.cv.tiedRecall()), pct(r.cv.tiedF1()))
                   .arg(pct(r.cv.heldOut.precision()), pct(r.cv.heldOut.recall()), pct(r.cv.heldOut.f1()));
    }
    return out;
}

QJsonObject jsonReport(const std::vector<Report> &reports, const std::vector<AnnotatedTake> &takes, double tol)
{
    QJsonArray methods;
    for (const Report &r : reports) {
        QJsonArray folds;
        for (const HeldOutFold &f : r.cv.folds)
            folds.append(QJsonObject{{QStringLiteral("heldOut"), takes[f.take].truth.take},
                                     {QStringLiteral("chosen"), r.scores[f.chosen].label},
                                     {QStringLiteral("chosenIndex"), static_cast<int>(f.chosen)},
                                     {QStringLiteral("chosenValues"), r.values[f.chosen]},
                                     {QStringLiteral("tiedSettings"), f.tiedSettings},
                                     {QStringLiteral("tiedMatched"), f.tiedMatched},
                                     {QStringLiteral("tiedDetected"), f.tiedDetected},
                                     {QStringLiteral("training"), countsJson(f.training)},
                                     {QStringLiteral("scores"), countsJson(f.heldOut)}});
        methods.append(QJsonObject{{QStringLiteral("method"), r.method},
                                   {QStringLiteral("grid"), r.grid},
                                   {QStringLiteral("settings"), static_cast<int>(r.scores.size())},
                                   {QStringLiteral("default"), r.scores.front().label},
                                   {QStringLiteral("defaultValues"), r.values.front()},
                                   {QStringLiteral("inSample"), countsJson(pooled(r.scores.front()))},
                                   {QStringLiteral("folds"), folds},
                                   {QStringLiteral("heldOut"), countsJson(r.cv.heldOut)},
                                   {QStringLiteral("heldOutTiesAveraged"),
                                    QJsonObject{{QStringLiteral("matched"), r.cv.tiedMatched},
                                                {QStringLiteral("detected"), r.cv.tiedDetected},
                                                {QStringLiteral("true"), r.cv.truth},
                                                {QStringLiteral("precision"), r.cv.tiedPrecision()},
                                                {QStringLiteral("recall"), r.cv.tiedRecall()},
                                                {QStringLiteral("f1"), r.cv.tiedF1()}}}});
    }
    return QJsonObject{{QStringLiteral("tolerance"), tol}, {QStringLiteral("crossValidation"), methods}};
}

} // namespace

int runCrossValidation(const std::vector<AnnotatedTake> &takes, const CrossValidationRequest &request)
{
    if (takes.size() < 2)
        return usageError(QCoreApplication::translate("Cli", "--cross-validate needs at least two annotated takes (use --gt-dir)"));
    std::vector<Report> reports;
    const bool hasChangePoint = std::any_of(request.detectors.begin(), request.detectors.end(),
                                            [](const Detector *d) { return d->id() == QLatin1String(ChangePointDetector::kId); });
    if (request.settingsGrid && !hasChangePoint)
        return usageError(QCoreApplication::translate("Cli", "--settings-grid is for the change-point detector (--method changepoint or all)"));
    for (const Detector *d : request.detectors) {
        reports.push_back(makeReport(d->id(), QStringLiteral("sensitivity"), sensitivitySettings(d, request.params), takes, request.toleranceSeconds));
        if (request.settingsGrid && d->id() == QLatin1String(ChangePointDetector::kId))
            reports.push_back(makeReport(d->id(), QStringLiteral("settings"), changePointSettings(request.params), takes, request.toleranceSeconds));
    }
    if (request.json)
        writeOut(QJsonDocument(jsonReport(reports, takes, request.toleranceSeconds)).toJson(QJsonDocument::Indented));
    else
        writeOut(textReport(reports, takes, request.toleranceSeconds));
    return ExitOk;
}

} // namespace mocapcut::cli
