// SPDX-License-Identifier: GPL-3.0-or-later
#include "subsequencedtw.h"

#include "bandeddtw.h"

#include <algorithm>
#include <cstddef>

namespace mocapcut {

bool SubsequenceDtw::align(const float *query, int n, const float *y, int m, int dims, float *endCost, int *start,
                           float abandonAbove, const std::atomic<bool> *cancel)
{
    std::fill(endCost, endCost + std::max(0, m), kInfinity);
    std::fill(start, start + std::max(0, m), -1);
    if (n <= 0 || m <= 0)
        return true;
    const size_t size = static_cast<size_t>(m);
    for (auto *v : {&mPrevA, &mPrevZ, &mCurA, &mCurZ})
        if (v->size() < size)
            v->resize(size);
    for (auto *v : {&mPrevSA, &mPrevSZ, &mCurSA, &mCurSZ})
        if (v->size() < size)
            v->resize(size);
    float *pa = mPrevA.data(), *pz = mPrevZ.data(), *ca = mCurA.data(), *cz = mCurZ.data();
    int *psa = mPrevSA.data(), *psz = mPrevSZ.data(), *csa = mCurSA.data(), *csz = mCurSZ.data();
    const float abandonSum = abandonAbove == kInfinity ? kInfinity : abandonAbove * static_cast<float>(n);

    const size_t stride = static_cast<size_t>(dims); // values between consecutive samples
    // Row 0: the match may start at any sample.
    for (int j = 0; j < m; ++j) {
        ca[j] = squaredDistance(query, y + static_cast<size_t>(j) * stride, dims);
        csa[j] = j;
        cz[j] = kInfinity;
        csz[j] = -1;
    }
    for (int i = 1; i < n; ++i) {
        if (cancel && cancel->load(std::memory_order_relaxed))
            return false;
        std::swap(pa, ca);
        std::swap(pz, cz);
        std::swap(psa, csa);
        std::swap(psz, csz);
        const float *qi = query + static_cast<size_t>(i) * stride;
        float rowMin = kInfinity;
        // A 0-step never follows a 0-step, so at least floor(i/2) of the i steps advance:
        // columns before i/2 are unreachable in row i.
        const int j0 = std::min(m, i / 2);
        for (int j = 0; j < j0; ++j) {
            ca[j] = cz[j] = kInfinity;
            csa[j] = csz[j] = -1;
        }
        for (int j = j0; j < m; ++j) {
            // Arrive by advancing 1 or 2 library samples, from either state.
            float best = kInfinity;
            int from = -1;
            if (j >= 1) {
                if (pa[j - 1] < best) { best = pa[j - 1]; from = psa[j - 1]; }
                if (pz[j - 1] < best) { best = pz[j - 1]; from = psz[j - 1]; }
            }
            if (j >= 2) {
                if (pa[j - 2] < best) { best = pa[j - 2]; from = psa[j - 2]; }
                if (pz[j - 2] < best) { best = pz[j - 2]; from = psz[j - 2]; }
            }
            const float c = squaredDistance(qi, y + static_cast<size_t>(j) * stride, dims);
            ca[j] = best + c;
            csa[j] = from;
            // Arrive by staying on sample j, only after an advance (no two 0-steps in a row).
            cz[j] = pa[j] + c;
            csz[j] = psa[j];
            rowMin = std::min({rowMin, ca[j], cz[j]});
        }
        // Costs only grow down the rows: no alignment can end below this row's minimum.
        if (rowMin > abandonSum)
            return false;
    }
    const float inv = 1.0f / static_cast<float>(n);
    for (int j = 0; j < m; ++j) {
        const bool zBetter = cz[j] < ca[j];
        const float sum = zBetter ? cz[j] : ca[j];
        if (sum == kInfinity)
            continue;
        endCost[j] = sum * inv;
        start[j] = zBetter ? csz[j] : csa[j];
    }
    return true;
}

} // namespace mocapcut
