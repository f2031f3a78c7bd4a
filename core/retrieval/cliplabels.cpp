// SPDX-License-Identifier: GPL-3.0-or-later
#include "cliplabels.h"

#include <algorithm>
#include <limits>

namespace mocapcut {

std::vector<int> viterbiLabels(const std::vector<int> &edges, const LabelEvidence &evidence, Eigen::MatrixXd &segCost)
{
    const int L = evidence.labels;
    const int S = static_cast<int>(edges.size()) - 1;
    const int states = L + 1;
    segCost = Eigen::MatrixXd::Zero(states, S);
    std::vector<double> s;
    auto edge = edges.begin();
    for (int k = 0; k < S; ++k, ++edge) {
        const int a = edge[0], b = edge[1];
        evidence.costs(a, b, s);
        std::copy(s.begin(), s.end(), segCost.col(k).data());
        segCost(L, k) = evidence.threshold * (b - a);
    }
    const double inf = std::numeric_limits<double>::infinity();
    Eigen::VectorXd total = segCost.col(0);
    std::vector<Eigen::VectorXi> back;
    for (int k = 1; k < S; ++k) {
        Eigen::VectorXi arg = Eigen::VectorXi::Zero(states);
        Eigen::VectorXd next(states);
        for (int j = 0; j < states; ++j) {
            double bestValue = inf;
            int bestState = 0;
            for (int i = 0; i < states; ++i) {
                const double v = total(i) + ((i == j && j < L) ? inf : 0.0);
                if (v < bestValue) {
                    bestValue = v;
                    bestState = i;
                }
            }
            arg(j) = bestState;
            next(j) = bestValue + segCost(j, k);
        }
        total = std::move(next);
        back.push_back(std::move(arg));
    }
    std::vector<int> labels{static_cast<int>(std::min_element(total.data(), total.data() + states) - total.data())};
    for (auto it = back.rbegin(); it != back.rend(); ++it)
        labels.push_back((*it)(labels.back()));
    std::reverse(labels.begin(), labels.end());
    return labels;
}

} // namespace mocapcut
