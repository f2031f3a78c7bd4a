// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "concatenatedtakes.h"
#include "retrieval/labellibrary.h"

namespace mocapcut::testing {

/** An annotated take curated from its ground truth: a cut at each segment start, the segment labels (drop: left unlabelled). */
inline CuratedTake curatedFromTruth(const AnnotatedTake &t, const QString &drop = {})
{
    CuratedTake c;
    c.features = std::make_shared<FeatureSignal>(t.features);
    c.directions = std::make_shared<std::vector<float>>(t.directions);
    c.boneLengths = t.boneLengths;
    const auto &segs = t.truth.segments;
    c.clipLabels << (segs.front().label == drop ? QString() : segs.front().label);
    for (size_t i = 1; i < segs.size(); ++i) {
        c.cuts.push_back(segs[i].start);
        c.clipLabels << (segs[i].label == drop ? QString() : segs[i].label);
    }
    return c;
}

} // namespace mocapcut::testing
