// SPDX-License-Identifier: GPL-3.0-or-later
#include "extremasnapper.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace mocapcut {

void ExtremaSnapper::setSignal(const std::vector<float> &v)
{
    mExtrema.clear();
    size_t i = 1;
    while (i + 1 < v.size()) {
        // Extend over a plateau of equal values starting at i.
        size_t j = i;
        while (j + 2 < v.size() && v[j + 1] == v[i])
            ++j;
        const float left = v[i - 1];
        const float right = v[j + 1];
        const float here = v[i];
        if ((here > left && here > right) || (here < left && here < right))
            mExtrema.push_back(static_cast<int>((i + j) / 2));
        i = j + 1;
    }
}

int ExtremaSnapper::snap(int frame, double tolerance) const
{
    if (mExtrema.empty())
        return frame;
    const auto it = std::lower_bound(mExtrema.begin(), mExtrema.end(), frame);
    int best = -1;
    if (it != mExtrema.end())
        best = *it;
    if (it != mExtrema.begin() && (best < 0 || frame - *(it - 1) < best - frame))
        best = *(it - 1);
    return std::abs(best - frame) <= tolerance ? best : frame;
}

} // namespace mocapcut
