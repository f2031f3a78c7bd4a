// SPDX-License-Identifier: GPL-3.0-or-later
#include "takesummary.h"

#include "library/curatedlibrary.h"
#include "document/motiondocument.h"

#include <QFileInfo>
#include <algorithm>

namespace mocapcut {

double proposalConfidence(const ProposalRecord &proposal)
{
    if (!proposal.isSet())
        return kNoConfidence;
    double least = proposal.labels.empty() ? 0.0 : 1.0;
    for (const SuggestedLabel &l : proposal.labels)
        least = std::min(least, l.confidence);
    return least;
}

int nextTakeToReview(const std::function<const TakeSummary &(int)> &takes, const std::vector<int> &candidates, int current)
{
    std::vector<int> queue;
    for (int i : candidates) {
        const TakeSummary &t = takes(i);
        if (t.curation != CurationState::Curated && t.source != SourceState::Missing)
            queue.push_back(i);
    }
    if (queue.empty())
        return -1;
    const auto before = [&takes](int a, int b) {
        const double ca = takes(a).reviewConfidence();
        const double cb = takes(b).reviewConfidence();
        return ca != cb ? ca < cb : a < b;
    };
    std::sort(queue.begin(), queue.end(), before);
    const auto here = std::find(queue.begin(), queue.end(), current);
    if (here == queue.end() || here + 1 == queue.end())
        return here == queue.end() || queue.size() > 1 ? queue.front() : -1;
    return *(here + 1);
}

CurationState curationStateOf(const TakeData &data)
{
    if (isCurated(data.cuts, true))
        return CurationState::Curated;
    return data.proposal.isSet() ? CurationState::Proposed : CurationState::Uncurated;
}

TakeSummary summarizeTake(const TakeData &data, bool modified)
{
    TakeSummary s;
    s.name = data.name;
    s.sourcePath = data.source.relativePath.isEmpty() ? data.source.absolutePath : data.source.relativePath;
    for (const ClipAttributes &a : data.cuts.allClipAttributes()) {
        const QString label = a.label.trimmed();
        if (!label.isEmpty() && !s.labels.contains(label))
            s.labels << label;
    }
    s.curation = curationStateOf(data);
    s.source = data.source.state;
    s.modified = modified;
    s.frames = data.cuts.frameCount();
    s.clips = data.cuts.clipCount();
    s.confidence = proposalConfidence(data.proposal);
    s.editedMs = data.editedMs;
    s.haystack = (s.name + QLatin1Char('\n') + s.sourcePath + QLatin1Char('\n') + s.labels.join(QLatin1Char('\n'))).toLower();
    return s;
}

TakeSummary summarizeTake(const MotionDocument &doc)
{
    return summarizeTake(doc.data(), doc.isModified());
}

} // namespace mocapcut
