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
    // Validated above: every count and lag is positive from here on, so they index as size_t.
    const size_t frames = static_cast<size_t>(n), stride = static_cast<size_t>(dims), ud = static_cast<size_t>(usedDims);
    const size_t firstLag = static_cast<size_t>(minLag), lastLag = static_cast<size_t>(maxLag);
    std::vector<double> x(frames * ud);
    for (size_t d = 0; d < ud; ++d) {
        double mean = 0;
        for (size_t t = 0; t < frames; ++t)
            mean += query[t * stride + d];
        mean /= n;
        for (size_t t = 0; t < frames; ++t)
            x[t * ud + d] = query[t * stride + d] - mean;
    }
    auto r = [&](size_t lag) {
        double xy = 0, xx = 0, yy = 0;
        for (size_t t = 0; t + lag < frames; ++t) {
            const double *a = x.data() + t * ud;
            const double *b = x.data() + (t + lag) * ud;
            for (size_t d = 0; d < ud; ++d) {
                xy += a[d] * b[d];
                xx += a[d] * a[d];
                yy += b[d] * b[d];
            }
        }
        return xx > 0 && yy > 0 ? xy / std::sqrt(xx * yy) : 0.0;
    };
    const size_t last = std::min(lastLag + 1, frames - 2);
    std::vector<double> ac(last + 1, 0.0);
    for (size_t lag = 1; lag <= last; ++lag)
        ac[lag] = r(lag);
    std::vector<size_t> peaks;
    double best = -1;
    for (size_t lag = firstLag; lag <= lastLag; ++lag) {
        const double v = ac[lag];
        const bool rising = v > ac[lag - 1];
        const bool notFalling = lag + 1 > last || v >= ac[lag + 1];
        if (rising && notFalling) {
            peaks.push_back(lag);
            best = std::max(best, v);
        }
    }
    if (peaks.empty() || best <= 0)
        return out;
    for (size_t lag : peaks) {
        if (ac[lag] >= 0.85 * best) {
            out.period = static_cast<int>(lag);
            out.strength = static_cast<float>(ac[lag]);
            out.dip = static_cast<float>(*std::min_element(ac.begin() + 1, ac.begin() + static_cast<std::ptrdiff_t>(lag)));
            break;
        }
    }
    return out;
}

} // namespace mocapcut
