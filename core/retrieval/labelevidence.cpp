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
    return std::min(static_cast<double>(distance[static_cast<size_t>(t) * static_cast<size_t>(labels) + static_cast<size_t>(l)]), 1e6);
}

double LabelEvidence::cost(int t, int l) const
{
    return std::min(at(t, l), threshold);
}

void LabelEvidence::costs(int a, int b, std::vector<double> &s) const
{
    s.assign(static_cast<size_t>(labels), 0.0);
    for (int t = a; t < b; ++t)
        for (int l = 0; l < labels; ++l)
            s[static_cast<size_t>(l)] += cost(t, l);
}

bool LabelEvidence::keepsLabel(int a, int b, int l, const std::vector<double> &s) const
{
    if (l < 0 || l >= labels || std::none_of(vote.begin() + a, vote.begin() + b, [l](int v) { return v == l; }))
        return false;
    double other = std::numeric_limits<double>::infinity();
    for (int j = 0; j < labels; ++j)
        if (j != l)
            other = std::min(other, s[static_cast<size_t>(j)]);
    return !(s[static_cast<size_t>(l)] > LabelLibrary::kDistinctRatio * other);
}

void LabelEvidence::castVotes()
{
    constexpr float kInf = std::numeric_limits<float>::infinity();
    std::vector<double> bestFinite;
    vote.assign(static_cast<size_t>(m), -1);
    std::vector<float> best(static_cast<size_t>(m), kInf);
    for (int t = 0; t < m; ++t) {
        const float *row = distance.data() + static_cast<size_t>(t) * static_cast<size_t>(labels);
        for (int l = 0; l < labels; ++l)
            if (row[l] < best[static_cast<size_t>(t)]) {
                best[static_cast<size_t>(t)] = row[l];
                vote[static_cast<size_t>(t)] = l;
            }
        if (std::isfinite(best[static_cast<size_t>(t)]))
            bestFinite.push_back(best[static_cast<size_t>(t)]);
    }
    threshold = bestFinite.empty() ? 0.0 : LabelLibrary::kAcceptFactor * medianOf(bestFinite);
    for (int t = 0; t < m; ++t)
        if (!(best[static_cast<size_t>(t)] <= threshold))
            vote[static_cast<size_t>(t)] = -1;
}

} // namespace mocapcut
