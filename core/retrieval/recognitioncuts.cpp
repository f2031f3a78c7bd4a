// SPDX-License-Identifier: GPL-3.0-or-later
#include "recognitioncuts.h"

#include <algorithm>
#include <limits>

namespace mocapcut {

namespace {

/** Prefix sums of LabelEvidence::cost(): (m + 1) x labels, row t = the costs of samples [0, t). */
class CostPrefix {
public:
    explicit CostPrefix(const LabelEvidence &evidence) : labels_(evidence.labels), width_(static_cast<size_t>(evidence.labels))
    {
        prefix_.assign(static_cast<size_t>(evidence.m + 1) * width_, 0.0);
        for (int t = 0; t < evidence.m; ++t)
            for (int l = 0; l < labels_; ++l)
                prefix_[index(t + 1, l)] = prefix_[index(t, l)] + evidence.cost(t, l);
    }

    double sum(int from, int to, int label) const { return prefix_[index(to, label)] - prefix_[index(from, label)]; }

    /** The label of least summed cost over samples [from, to). */
    int nearest(int from, int to) const
    {
        int best = 0;
        for (int l = 1; l < labels_; ++l)
            if (sum(from, to, l) < sum(from, to, best))
                best = l;
        return best;
    }

    void sums(int from, int to, std::vector<double> &s) const
    {
        s.resize(width_);
        int l = 0;
        for (double &labelSum : s)
            labelSum = sum(from, to, l++);
    }

private:
    size_t index(int t, int l) const { return static_cast<size_t>(t) * width_ + static_cast<size_t>(l); }

    int labels_;
    size_t width_; ///< labels_, the length of a row of prefix_
    std::vector<double> prefix_;
};

struct Split {
    int at = -1;
    int left = -1;
    int right = -1;
};

/** The cheapest split of samples [a, b) into two parts of different nearest labels, each >= minClip. */
Split cheapestSplit(int a, int b, int minClip, const CostPrefix &prefix)
{
    Split best;
    double bestCost = std::numeric_limits<double>::infinity();
    for (int t = a + minClip; t <= b - minClip; ++t) {
        const int left = prefix.nearest(a, t), right = prefix.nearest(t, b);
        if (left == right)
            continue;
        const double cost = prefix.sum(a, t, left) + prefix.sum(t, b, right);
        if (cost < bestCost) {
            bestCost = cost;
            best = {t, left, right};
        }
    }
    return best;
}

void splitClip(int a, int b, int minClip, const LabelEvidence &evidence, const CostPrefix &prefix, std::vector<int> &cuts)
{
    if (b - a < 2 * minClip)
        return;
    const Split split = cheapestSplit(a, b, minClip, prefix);
    if (split.at < 0 || !(evidence.ownLabel[static_cast<size_t>(split.left)] || evidence.ownLabel[static_cast<size_t>(split.right)]))
        return;
    std::vector<double> s;
    prefix.sums(a, split.at, s);
    if (!evidence.keepsLabel(a, split.at, split.left, s))
        return;
    prefix.sums(split.at, b, s);
    if (!evidence.keepsLabel(split.at, b, split.right, s))
        return;
    splitClip(a, split.at, minClip, evidence, prefix, cuts);
    cuts.push_back(split.at);
    splitClip(split.at, b, minClip, evidence, prefix, cuts);
}

bool contains(const std::vector<int> &sorted, int value)
{
    return std::binary_search(sorted.begin(), sorted.end(), value);
}

/** Drops the change points next to a recognition cut whose two sides are one recognised exercise. */
std::vector<int> replacedChangePoints(const std::vector<int> &edges, const std::vector<int> &recognised, const LabelEvidence &evidence,
                                      const CostPrefix &prefix)
{
    std::vector<int> kept{edges.front()};
    std::vector<double> s;
    for (size_t k = 1; k + 1 < edges.size(); ++k) {
        const int e = edges[k], before = kept.back(), after = edges[k + 1];
        if (!contains(recognised, e) && (contains(recognised, before) || contains(recognised, after))) {
            const int label = prefix.nearest(before, e);
            auto keeps = [&](int from, int to) {
                prefix.sums(from, to, s);
                return evidence.keepsLabel(from, to, label, s);
            };
            if (prefix.nearest(e, after) == label && keeps(before, e) && keeps(e, after))
                continue;
        }
        kept.push_back(e);
    }
    kept.push_back(edges.back());
    return kept;
}

} // namespace

RecognitionCuts cutWhereRecognitionChanges(const std::vector<int> &edges, const LabelEvidence &evidence, int minClip)
{
    RecognitionCuts out;
    if (evidence.labels < 2 || edges.size() < 2 || evidence.ownLabel.size() != static_cast<size_t>(evidence.labels)) {
        out.edges = edges;
        return out;
    }
    const CostPrefix prefix(evidence);
    std::vector<int> split{edges.front()};
    std::vector<int> inside;
    for (size_t k = 0; k + 1 < edges.size(); ++k) {
        inside.clear();
        splitClip(edges[k], edges[k + 1], minClip, evidence, prefix, inside); // in order: left part, cut, right part
        split.insert(split.end(), inside.begin(), inside.end());
        out.recognised.insert(out.recognised.end(), inside.begin(), inside.end());
        split.push_back(edges[k + 1]);
    }
    out.edges = out.recognised.empty() ? edges : replacedChangePoints(split, out.recognised, evidence, prefix);
    return out;
}

} // namespace mocapcut
