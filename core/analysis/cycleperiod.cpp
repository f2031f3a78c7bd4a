// SPDX-License-Identifier: GPL-3.0-or-later
#include "cycleperiod.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mocapcut {

CyclePeriod detectPeriod(const float *query, int n, int dims, int usedDims, int minLag, int maxLag)
{
    CyclePeriod out;
    usedDims = std::clamp(usedDims, 1, std::max(1, dims));
    minLag = std::max(2, minLag);
    maxLag = std::min(maxLag, n - 2);
    if (n < 4 || dims <= 0 || maxLag < minLag)
        return out;
    const size_t ud = static_cast<size_t>(usedDims);
    std::vector<double> x(static_cast<size_t>(n) * ud);
    for (size_t d = 0; d < ud; ++d) {
        double mean = 0;
        for (int t = 0; t < n; ++t)
            mean += query[static_cast<size_t>(t) * static_cast<size_t>(dims) + d];
        mean /= n;
        for (int t = 0; t < n; ++t)
            x[static_cast<size_t>(t) * ud + d] = query[static_cast<size_t>(t) * static_cast<size_t>(dims) + d] - mean;
    }
    auto r = [&](int lag) {
        double xy = 0, xx = 0, yy = 0;
        for (int t = 0; t + lag < n; ++t) {
            const double *a = x.data() + static_cast<size_t>(t) * ud;
            const double *b = x.data() + static_cast<size_t>(t + lag) * ud;
            for (size_t d = 0; d < ud; ++d) {
                xy += a[d] * b[d];
                xx += a[d] * a[d];
                yy += b[d] * b[d];
            }
        }
        return xx > 0 && yy > 0 ? xy / std::sqrt(xx * yy) : 0.0;
    };
    const int last = std::min(maxLag + 1, n - 2);
    std::vector<double> ac(static_cast<size_t>(last) + 1, 0.0);
    for (int lag = 1; lag <= last; ++lag)
        ac[static_cast<size_t>(lag)] = r(lag);
    std::vector<int> peaks;
    double best = -1;
    for (int lag = minLag; lag <= maxLag; ++lag) {
        const double v = ac[static_cast<size_t>(lag)];
        const bool rising = v > ac[static_cast<size_t>(lag - 1)];
        const bool notFalling = lag + 1 > last || v >= ac[static_cast<size_t>(lag + 1)];
        if (rising && notFalling) {
            peaks.push_back(lag);
            best = std::max(best, v);
        }
    }
    if (peaks.empty() || best <= 0)
        return out;
    for (int lag : peaks) {
        if (ac[static_cast<size_t>(lag)] >= 0.85 * best) {
            out.period = lag;
            out.strength = static_cast<float>(ac[static_cast<size_t>(lag)]);
            out.dip = static_cast<float>(*std::min_element(ac.begin() + 1, ac.begin() + lag));
            break;
        }
    }
    return out;
}

} // namespace mocapcut
