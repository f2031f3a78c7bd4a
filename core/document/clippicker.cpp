// SPDX-License-Identifier: GPL-3.0-or-later
#include "clippicker.h"

#include "analysis/detector.h"
#include "document/motiondocument.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

namespace mocapcut {

namespace {

ClipPick refuse(const QString &why)
{
    ClipPick p;
    p.reason = why;
    return p;
}

QString checkFrames(const QList<int> &frames, int frameCount)
{
    if (frames.isEmpty())
        return QCoreApplication::translate("ClipPicker", "No frame selected.");
    for (int f : frames)
        if (f < 0 || f >= frameCount)
            return QCoreApplication::translate("ClipPicker", "Frame %1 is outside the take (0 to %2).").arg(f).arg(frameCount - 1);
    return {};
}

/** Features of frames [first, last] as their own signal. */
FeatureSignal window(const FeatureSignal &f, int first, int last)
{
    FeatureSignal w;
    w.frameCount = last - first + 1;
    w.frameTime = f.frameTime;
    w.boneMap = f.boneMap;
    w.angles.assign(f.angles.begin() + static_cast<std::ptrdiff_t>(first) * kLimbBoneCount,
                    f.angles.begin() + static_cast<std::ptrdiff_t>(last + 1) * kLimbBoneCount);
    w.q.assign(f.q.begin() + first, f.q.begin() + last + 1);
    return w;
}

} // namespace

ClipPick ClipPicker::fromCuts(const CutList &cuts, const QList<int> &frames)
{
    if (QString why = checkFrames(frames, cuts.frameCount()); !why.isEmpty())
        return refuse(why);
    const auto [lo, hi] = std::minmax_element(frames.begin(), frames.end());
    ClipPick p;
    p.firstClip = cuts.clipAt(*lo);
    const int lastClip = cuts.clipAt(*hi);
    p.clipSpan = lastClip - p.firstClip + 1;
    p.first = cuts.clipFirst(p.firstClip);
    p.last = cuts.clipLast(lastClip);
    if (p.clipSpan == 1)
        p.label = cuts.clipAttributes(p.firstClip).label;
    return p;
}

ClipPick ClipPicker::byDetection(const FeatureSignal &features, const DetectionParams &params,
                                 const QList<int> &frames, double windowSeconds)
{
    const int n = features.frameCount;
    if (QString why = checkFrames(frames, n); !why.isEmpty())
        return refuse(why);
    const Detector *detector = Detector::find(params.method);
    if (!detector)
        return refuse(QCoreApplication::translate("ClipPicker", "Unknown detection method \u201c%1\u201d.").arg(params.method));
    const auto [lo, hi] = std::minmax_element(frames.begin(), frames.end());
    const double ft = features.frameTime > 0 ? features.frameTime : 1.0 / 120.0;
    // The filter needs some signal beyond a candidate to place it; ignore candidates
    // this close to a window edge that is not the take's own end.
    const int margin = static_cast<int>(std::ceil(1.0 / std::max(0.05, params.cutoffHz) / ft));
    int half = std::max(margin * 2, static_cast<int>(std::ceil(windowSeconds / ft)));
    for (;;) {
        const int wFirst = std::max(0, *lo - half);
        const int wLast = std::min(n - 1, *hi + half);
        const DetectionOutput out = detector->detect(window(features, wFirst, wLast), params);
        int left = -1;   // cut frame (clip start), absolute
        int right = -1;  // next cut frame after the selection
        for (const Candidate &c : out.candidates) {
            const int f = c.frame + wFirst;
            const bool nearStart = wFirst > 0 && f - wFirst < margin;
            const bool nearEnd = wLast < n - 1 && wLast - f < margin;
            if (nearStart || nearEnd)
                continue;
            if (f <= *lo)
                left = std::max(left, f);
            else if (f > *hi && (right < 0 || f < right))
                right = f;
        }
        const bool leftDone = left >= 0 || wFirst == 0;
        const bool rightDone = right >= 0 || wLast == n - 1;
        if (leftDone && rightDone) {
            ClipPick p;
            p.fromDetection = true;
            p.first = left >= 0 ? left : 0;
            p.last = right >= 0 ? right - 1 : n - 1;
            // frames between two candidates: candidates inside the selection mean it spans clips
            int inside = 0;
            for (const Candidate &c : out.candidates) {
                const int f = c.frame + wFirst;
                inside += (f > *lo && f <= *hi) ? 1 : 0;
            }
            p.clipSpan = inside + 1;
            return p;
        }
        half *= 2;
    }
}

ClipPick ClipPicker::pick(const MotionDocument &doc, const QList<int> &frames)
{
    if (doc.cutCount() > 0 || !doc.features())
        return fromCuts(doc.cutList(), frames);
    return byDetection(*doc.features(), doc.detectionParams(), frames);
}

} // namespace mocapcut
