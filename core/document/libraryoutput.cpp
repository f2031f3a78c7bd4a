// SPDX-License-Identifier: GPL-3.0-or-later
#include "libraryoutput.h"

#include "analysis/detector.h"
#include "analysis/detectorsupport.h"

namespace mocapcut {

std::shared_ptr<const DetectionOutput> libraryOutputOf(const FeatureSignal &features, double cutoffHz, const CutList &cuts)
{
    auto out = std::make_shared<DetectionOutput>(detectorsupport::chartOutput(features, cutoffHz));
    for (const Cut &c : cuts.cuts()) {
        if (c.isConfirmed())
            continue;
        Candidate e = c.evidence;
        e.frame = c.frame;
        if (e.detector.isEmpty()) {
            e.kind = Candidate::Kind::Score;
            e.detector = QString::fromLatin1(kLibraryMethodId);
        }
        out->candidates.push_back(e);
    }
    return out;
}

} // namespace mocapcut
