// SPDX-License-Identifier: GPL-3.0-or-later
#include "evaluation.h"

#include "groundtruthcheck.h"

#include "model/regularfile.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace mocapcut {

namespace {

bool readInt(const QJsonValue &v, int *out)
{
    if (!v.isDouble())
        return false;
    const double d = v.toDouble();
    if (!std::isfinite(d) || d != std::floor(d) || std::abs(d) > 2e9)
        return false;
    *out = static_cast<int>(d);
    return true;
}

void setError(QString *error, const QString &message)
{
    if (error)
        *error = message;
}

} // namespace

std::optional<GroundTruth> GroundTruth::fromJson(const QByteArray &json, QString *error)
{
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (doc.isNull()) {
        setError(error, QCoreApplication::translate("Evaluation", "not valid JSON: %1 (offset %2)")
                            .arg(parseError.errorString())
                            .arg(parseError.offset));
        return std::nullopt;
    }
    if (!doc.isObject()) {
        setError(error, QCoreApplication::translate("Evaluation", "ground truth must be a JSON object"));
        return std::nullopt;
    }
    const QJsonObject o = doc.object();
    GroundTruth gt;
    gt.take = o.value(QStringLiteral("take")).toString();
    // score_cuts.py: fps = gt.get("fps") or 1 / gt["frameTime"]
    const double fps = o.value(QStringLiteral("fps")).toDouble(0.0);
    const double frameTime = o.value(QStringLiteral("frameTime")).toDouble(0.0);
    if (fps > 0 && std::isfinite(fps))
        gt.fps = fps;
    else if (frameTime > 0 && std::isfinite(frameTime))
        gt.fps = 1.0 / frameTime;
    else {
        setError(error, QCoreApplication::translate("Evaluation", "ground truth needs a positive \"fps\" or \"frameTime\""));
        return std::nullopt;
    }
    readInt(o.value(QStringLiteral("frames")), &gt.frames);
    const QJsonValue cuts = o.value(QStringLiteral("cuts"));
    if (!cuts.isArray()) {
        setError(error, QCoreApplication::translate("Evaluation", "ground truth has no \"cuts\" array"));
        return std::nullopt;
    }
    const QJsonArray cutArray = cuts.toArray();
    for (qsizetype i = 0; i < cutArray.size(); ++i) {
        int frame = 0;
        if (!readInt(cutArray.at(i), &frame) || frame < 0) {
            setError(error, QCoreApplication::translate("Evaluation", "cut %1 is not a frame number").arg(i + 1));
            return std::nullopt;
        }
        gt.cuts.push_back(frame);
    }
    const QJsonArray windows = o.value(QStringLiteral("cut_windows")).toArray();
    for (qsizetype i = 0; i < windows.size(); ++i) {
        const QJsonObject w = windows.at(i).toObject();
        Window win;
        if (!readInt(w.value(QStringLiteral("cut")), &win.cut) || !readInt(w.value(QStringLiteral("window_first")), &win.first)
            || !readInt(w.value(QStringLiteral("window_last")), &win.last) || win.first > win.last) {
            setError(error, QCoreApplication::translate("Evaluation", "cut window %1 needs integer \"cut\", \"window_first\" <= \"window_last\"")
                                .arg(i + 1));
            return std::nullopt;
        }
        gt.windows.push_back(win);
    }
    const QJsonArray segments = o.value(QStringLiteral("segments")).toArray();
    for (qsizetype i = 0; i < segments.size(); ++i) {
        const QJsonObject so = segments.at(i).toObject();
        Segment seg;
        if (!readInt(so.value(QStringLiteral("start")), &seg.start) || !readInt(so.value(QStringLiteral("end")), &seg.end)) {
            setError(error, QCoreApplication::translate("Evaluation", "segment %1 needs integer \"start\" and \"end\"").arg(i + 1));
            return std::nullopt;
        }
        seg.label = so.value(QStringLiteral("label")).toString();
        gt.segments.push_back(seg);
    }
    // A file that contradicts itself is refused whole: scoring or curating from it would be wrong.
    for (const QString &problem : {cutWindowProblem(gt), segmentOrderProblem(gt.segments)}) {
        if (!problem.isEmpty()) {
            setError(error, problem);
            return std::nullopt;
        }
    }
    return gt;
}

QString GroundTruth::segmentProblem(int frameCount) const
{
    if (segments.empty())
        return QCoreApplication::translate("Evaluation", "it has no labelled \"segments\"");
    for (size_t i = 0; i < segments.size(); ++i) {
        const Segment &s = segments[i];
        const int n = static_cast<int>(i) + 1;
        if (s.label.trimmed().isEmpty())
            return QCoreApplication::translate("Evaluation", "segment %1 has no label").arg(n);
        if (s.end >= frameCount)
            return QCoreApplication::translate("Evaluation", "segment %1 ends at frame %2, beyond the take's %3 frames").arg(n).arg(s.end).arg(frameCount);
    }
    return segmentOrderProblem(segments);
}

std::optional<GroundTruth> GroundTruth::readFile(const QString &path, QString *error)
{
    if (const QString why = notRegularFileReason(path); !why.isEmpty()) {
        setError(error, QStringLiteral("%1: %2").arg(path, why));
        return std::nullopt;
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        setError(error, QCoreApplication::translate("Evaluation", "%1: cannot open: %2").arg(path, file.errorString()));
        return std::nullopt;
    }
    QString reason;
    std::optional<GroundTruth> gt = fromJson(file.readAll(), &reason);
    if (!gt) {
        setError(error, QCoreApplication::translate("Evaluation", "%1: %2").arg(path, reason));
        return std::nullopt;
    }
    if (gt->take.isEmpty())
        gt->take = QFileInfo(path).completeBaseName();
    return gt;
}

MatchResult matchCuts(const GroundTruth &truth, std::vector<int> detections, double toleranceSeconds)
{
    std::sort(detections.begin(), detections.end());
    detections.erase(std::unique(detections.begin(), detections.end()), detections.end());

    const double fps = truth.fps > 0 ? truth.fps : 1.0;
    const double tol = toleranceSeconds * fps;
    // score_cuts.py builds a dict cut -> window; a later window for the same cut wins.
    std::map<int, std::pair<int, int>> windowOf;
    for (const GroundTruth::Window &w : truth.windows)
        windowOf[w.cut] = {w.first, w.last};

    // (|det - cut|, distance to window, cut index, detection index): the same sort key as the tool.
    std::vector<std::tuple<long long, long long, size_t, size_t>> pairs;
    for (size_t ci = 0; ci < truth.cuts.size(); ++ci) {
        const int cut = truth.cuts[ci];
        int lo = cut, hi = cut;
        if (auto it = windowOf.find(cut); it != windowOf.end()) {
            lo = it->second.first;
            hi = it->second.second;
        }
        for (size_t di = 0; di < detections.size(); ++di) {
            const long long d = detections[di];
            const long long dist = std::max({lo - d, d - hi, 0LL});
            if (static_cast<double>(dist) <= tol)
                pairs.emplace_back(std::llabs(d - cut), dist, ci, di);
        }
    }
    std::sort(pairs.begin(), pairs.end());

    MatchResult r;
    std::vector<char> usedCut(truth.cuts.size(), 0), usedDet(detections.size(), 0);
    for (const auto &[off, dist, ci, di] : pairs) {
        (void)dist;
        if (usedCut[ci] || usedDet[di])
            continue;
        usedCut[ci] = 1;
        usedDet[di] = 1;
        CutMatch m;
        m.detected = detections[di];
        m.truth = truth.cuts[ci];
        m.offsetSeconds = static_cast<double>(off) / fps;
        r.matches.push_back(m);
        r.counts.sumAbsOffsetSeconds += m.offsetSeconds;
    }
    std::sort(r.matches.begin(), r.matches.end(), [](const CutMatch &a, const CutMatch &b) { return a.truth < b.truth; });
    for (size_t i = 0; i < detections.size(); ++i)
        if (!usedDet[i])
            r.unmatchedDetected.push_back(detections[i]);
    for (size_t i = 0; i < truth.cuts.size(); ++i)
        if (!usedCut[i])
            r.unmatchedTruth.push_back(truth.cuts[i]);
    r.counts.matched = static_cast<int>(r.matches.size());
    r.counts.detected = static_cast<int>(detections.size());
    r.counts.truth = static_cast<int>(truth.cuts.size());
    return r;
}

EditCount MatchResult::editsFromCandidates(double dragToleranceSeconds) const
{
    EditCount e;
    e.deletes = static_cast<int>(unmatchedDetected.size());
    e.inserts = static_cast<int>(unmatchedTruth.size());
    // Tiny tolerance so an offset of exactly the tolerance (a whole number of frames) needs no drag.
    for (const CutMatch &m : matches)
        if (m.offsetSeconds > dragToleranceSeconds + 1e-9)
            ++e.drags;
    return e;
}

EditCount MatchResult::editsFromEmpty() const
{
    EditCount e;
    e.inserts = counts.truth;
    return e;
}

} // namespace mocapcut
