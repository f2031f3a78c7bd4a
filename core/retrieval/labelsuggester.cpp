// SPDX-License-Identifier: GPL-3.0-or-later
#include "labelsuggester.h"

#include <algorithm>
#include <cmath>

namespace mocapcut {

std::vector<LabelSuggestion> LabelSuggester::suggest(const SuggestOptions &options, const std::atomic<bool> *cancel,
                                                     const Progress &progress) const
{
    struct Pending {
        int take;
        int clip;
    };
    std::vector<Pending> pending;
    bool anyLabelled = false;
    for (int t = 0; t < mLibrary.takeCount(); ++t) {
        const LibraryTake &take = mLibrary.take(t);
        if (take.raw.length == 0)
            continue;
        for (int c = 0; c < take.cuts.clipCount(); ++c) {
            if (take.cuts.clipAttributes(c).label.isEmpty())
                pending.push_back({t, c});
            else
                anyLabelled = true;
        }
    }
    std::vector<LabelSuggestion> out;
    if (!anyLabelled)
        return out;

    SearchOptions search = options.search;
    search.topK = 1;
    search.excludeQuery = false;  // the query clip is unlabelled, so it is never searched anyway
    search.clipFilter = [this](int take, int clip) { return !mLibrary.take(take).cuts.clipAttributes(clip).label.isEmpty(); };
    SimilaritySearch engine(mLibrary);
    int done = 0;
    for (const Pending &p : pending) {
        if (cancel && cancel->load(std::memory_order_relaxed))
            break;
        const LibraryTake &take = mLibrary.take(p.take);
        const FeatureSequence &seq = take.raw; // its step is the normalised sequence's
        // The centre of the clip, at most queryMaxSeconds long.
        const int first = take.cuts.clipFirst(p.clip), last = take.cuts.clipLast(p.clip);
        const int frames = last - first + 1;
        const int maxFrames = std::max(1, static_cast<int>(std::lround(options.queryMaxSeconds * mLibrary.preparer().options().sampleRate * seq.step)));
        const int keep = std::min(frames, maxFrames);
        const int qFirst = first + (frames - keep) / 2;
        QString why;
        const std::vector<float> q = engine.querySequence({p.take, qFirst, qFirst + keep - 1}, &why);
        if (!q.empty()) {
            const std::vector<SimilarityMatch> best = engine.runSequence(q, p.take, qFirst, qFirst + keep - 1, search, {}, cancel);
            if (!best.empty() && best.front().distance <= options.maxDistance && best.front().clip >= 0) {
                const SimilarityMatch &m = best.front();
                LabelSuggestion s;
                s.take = p.take;
                s.clip = p.clip;
                s.label = mLibrary.take(m.take).cuts.clipAttributes(m.clip).label;
                s.distance = m.distance;
                s.sourceTake = m.take;
                s.sourceClip = m.clip;
                s.sourceFirst = m.first;
                s.sourceLast = m.last;
                out.push_back(s);
            }
        }
        ++done;
        if (progress)
            progress(done, static_cast<int>(pending.size()));
    }
    std::sort(out.begin(), out.end(), [](const LabelSuggestion &a, const LabelSuggestion &b) { return a.distance < b.distance; });
    return out;
}

} // namespace mocapcut
