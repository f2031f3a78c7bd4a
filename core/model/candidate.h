// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <vector>

namespace mocapcut {

/**
 * A proposed cut and why it was proposed. For the paper's swing rule, kind says
 * whether the filtered signal has a maximum or minimum there, swingLeft/Right are
 * |value - value of the neighbouring opposite extremum| and ratio = min/max.
 * Other detectors set kind = Score and put their own evidence in score/reason.
 */
struct Candidate {
    enum class Kind { Maximum, Minimum, Score };
    int frame = 0;
    Kind kind = Kind::Maximum;
    float swingLeft = 0.0f;
    float swingRight = 0.0f;
    float ratio = 0.0f;
    float score = 0.0f;
    float param = 0.0f;     ///< swing rule: the param the ratio was compared with (ratio <= param)
    QString detector;       ///< detector id ("swing", "ppca", ...)

    bool operator==(const Candidate &o) const
    {
        return frame == o.frame && kind == o.kind && swingLeft == o.swingLeft
            && swingRight == o.swingRight && ratio == o.ratio && score == o.score && param == o.param
            && detector == o.detector;
    }
};

using CandidateList = std::vector<Candidate>;

/** The candidates' frames, in their order. */
inline std::vector<int> candidateFrames(const CandidateList &candidates)
{
    std::vector<int> frames;
    frames.reserve(candidates.size());
    for (const Candidate &c : candidates)
        frames.push_back(c.frame);
    return frames;
}

} // namespace mocapcut
