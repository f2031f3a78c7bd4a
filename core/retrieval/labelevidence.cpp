// SPDX-License-Identifier: GPL-3.0-or-later
#include "labelevidence.h"

#include "labellibrary.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mocapcut {

double medianOf(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const size_t h = v.size() / 2;
    return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

double LabelEvidence::at(int t, int l) const
{
    const size_t row = static_cast<size_t>(t) * static_cast<size_t>(labels);
    return std::min(static_cast<double>(distance[row + static_cast<size_t>(l)]), 1e6);
}

double LabelEvidence::cost(int t, int l) const
{
    return std::min(at(t, l), threshold);
}

void LabelEvidence::costs(int a, int b, std::vector<double> &s) const
{
    s.assign(static_cast<size_t>(labels), 0.0);
    for (int t = a; t < b; ++t) {
        int l = 0;
        for (double &labelCost : s)
            labelCost += cost(t, l++);
    }
}

bool LabelEvidence::keepsLabel(int a, int b, int l, const std::vector<double> &s) const
{
    if (l < 0 || l >= labels || std::none_of(vote.begin() + a, vote.begin() + b, [l](int v) { return v == l; }))
        return false;
    const size_t label = static_cast<size_t>(l);
    const double own = s[label];
    double other = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < s.size(); ++j)
        if (j != label)
            other = std::min(other, s[j]);
    return !(own > LabelLibrary::kDistinctRatio * other);
}

double LabelEvidence::confidence(int a, int b, int l) const
{
    double sum = 0.0;
    for (int t = a; t < b; ++t) {
        if (vote[static_cast<size_t>(t)] != l)
            continue;
        double next = std::numeric_limits<double>::infinity();
        for (int k = 0; k < labels; ++k)
            if (k != l)
                next = std::min(next, at(t, k));
        // No other label: nothing else is near. Another label as near (both at 0): no margin.
        sum += !std::isfinite(next) ? 1.0 : next > 0.0 ? std::max(0.0, 1.0 - at(t, l) / next) : 0.0;
    }
    return sum / std::max(1, b - a);
}

void LabelEvidence::castVotes()
{
    constexpr float kInf = std::numeric_limits<float>::infinity();
    const size_t samples = static_cast<size_t>(m), width = static_cast<size_t>(labels);
    std::vector<double> bestFinite, ownBestFinite;
    vote.assign(samples, -1);
    std::vector<float> best(samples, kInf);
    for (size_t t = 0; t < samples; ++t) {
        const float *row = distance.data() + t * width;
        for (int l = 0; l < labels; ++l)
            if (row[l] < best[t]) {
                best[t] = row[l];
                vote[t] = l;
            }
        if (std::isfinite(best[t])) {
            bestFinite.push_back(best[t]);
            if (t < ownNearest.size() && ownNearest[t])
                ownBestFinite.push_back(best[t]);
        }
    }
    const std::vector<double> &reference = ownBestFinite.empty() ? bestFinite : ownBestFinite;
    threshold = reference.empty() ? 0.0 : LabelLibrary::kAcceptFactor * medianOf(reference);
    if (separation > 0)
        threshold = std::min(threshold, separation);
    for (size_t t = 0; t < samples; ++t)
        if (!(best[t] <= threshold))
            vote[t] = -1;
}

} // namespace mocapcut
