// SPDX-License-Identifier: GPL-3.0-or-later
#include "document/cutdrag.h"

#include "analysis/detector.h"
#include "document/motiondocument.h"

#include <algorithm>
#include <cmath>

namespace mocapcut {

int CutDrag::minClipFrames(const MotionDocument &doc)
{
    const double ft = doc.frameTime();
    return ft > 0 ? std::max(1, int(std::lround(minClipSeconds(doc.detectionParams()) / ft))) : 1;
}

int CutDrag::clampTarget(const CutList &cuts, int index, int frame, int minClipFrames)
{
    if (index < 0 || index >= cuts.cutCount())
        return frame;
    // Clip index runs from the previous cut (or frame 0) up to this cut, clip index + 1 from this
    // cut up to the next one (or the take's end): both keep at least gap frames.
    const int gap = std::max(1, minClipFrames);
    const int current = cuts.cut(index).frame;
    const int previous = index > 0 ? cuts.cut(index - 1).frame : 0;
    const int next = index + 1 < cuts.cutCount() ? cuts.cut(index + 1).frame : cuts.frameCount();
    const int lo = std::min(std::max(1, previous + gap), current);
    const int hi = std::max(std::min(cuts.frameCount() - 1, next - gap), current);
    return std::clamp(frame, lo, std::max(lo, hi));
}

int CutDrag::clampTarget(const MotionDocument &doc, int index, int frame)
{
    return clampTarget(doc.cutList(), index, frame, minClipFrames(doc));
}

} // namespace mocapcut
