// SPDX-License-Identifier: GPL-3.0-or-later
#include "extrema.h"

namespace mocapcut {

void findExtrema(const float *v, int n, std::vector<Extremum> &out)
{
    out.clear();
    if (n < 3)
        return;
    // Walk over runs of equal values: [runStart, runEnd] is the current run,
    // prev is the value of the run before it.
    int runStart = 0;
    while (runStart < n - 1 && v[runStart + 1] == v[runStart])
        ++runStart;
    // runStart is now the end of the leading plateau; it touches the edge, so skip it.
    float prev = v[runStart];
    int i = runStart + 1;
    while (i < n) {
        const int start = i;
        const float value = v[i];
        while (i + 1 < n && v[i + 1] == value)
            ++i;
        const int end = i;
        if (end == n - 1)
            break; // touches the last sample
        const float next = v[end + 1];
        if (value > prev && value > next)
            out.push_back({start + (end - start) / 2, true, value});
        else if (value < prev && value < next)
            out.push_back({start + (end - start) / 2, false, value});
        prev = value;
        i = end + 1;
    }
}

} // namespace mocapcut
