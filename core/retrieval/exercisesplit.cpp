// SPDX-License-Identifier: GPL-3.0-or-later
#include "exercisesplit.h"

#include <algorithm>

namespace mocapcut {

std::vector<int> splitWhereTwoExercises(const std::vector<int> &edges, const std::vector<int> &splitSamples,
                                        const LabelEvidence &evidence, int minClip)
{
    std::vector<int> split{0};
    std::vector<double> s;
    for (size_t k = 0; k + 1 < edges.size(); ++k) {
        const int a = edges[k], b = edges[k + 1];
        std::vector<int> pieces{a};
        for (int w : splitSamples)
            if (w >= a + minClip && w <= b - minClip && w > pieces.back())
                pieces.push_back(w);
        pieces.push_back(b);
        std::vector<int> partEdges{a}, partLabels;
        for (size_t p = 0; p + 1 < pieces.size(); ++p) {
            evidence.costs(pieces[p], pieces[p + 1], s);
            const int l = static_cast<int>(std::min_element(s.begin(), s.end()) - s.begin());
            if (!partLabels.empty() && partLabels.back() == l)
                continue;
            if (!partLabels.empty())
                partEdges.push_back(pieces[p]);
            partLabels.push_back(l);
        }
        partEdges.push_back(b);
        bool all = partLabels.size() > 1;
        for (size_t p = 0; all && p < partLabels.size(); ++p) {
            evidence.costs(partEdges[p], partEdges[p + 1], s);
            all = evidence.keepsLabel(partEdges[p], partEdges[p + 1], partLabels[p], s);
        }
        if (all)
            split.insert(split.end(), partEdges.begin() + 1, partEdges.end() - 1);
        split.push_back(b);
    }
    return split;
}

} // namespace mocapcut
