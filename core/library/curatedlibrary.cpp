// SPDX-License-Identifier: GPL-3.0-or-later
#include "curatedlibrary.h"

#include "document/motiondocument.h"
#include "document/project.h"
#include "project/takecache.h"

#include "analysis/bonedirections.h"
#include "analysis/changepointdetector.h"
#include "commands/macroguard.h"
#include "analysis/detector.h"
#include "analysis/detectorsupport.h"

#include <QCoreApplication>

#include <algorithm>

namespace mocapcut {

bool isCurated(const CutList &cuts, bool hasFeatures)
{
    if (!hasFeatures)
        return false;
    // The clips the library sees: between confirmed cuts, labelled from their first frame.
    int labelled = 0;
    bool confirmed = false;
    auto count = [&](int first) {
        const ClipAttributes &a = cuts.clipAttributes(cuts.clipAt(first));
        // Any non-space character (as !trimmed().isEmpty(), without a copy per clip: this runs
        // for every take of a 10,000-take project when it opens and when it is listed).
        const bool hasLabel = std::any_of(a.label.begin(), a.label.end(), [](QChar ch) { return !ch.isSpace(); });
        labelled += !a.excluded && hasLabel ? 1 : 0;
    };
    if (cuts.clipCount() > 0)
        count(0);
    for (const Cut &c : cuts.cuts()) {
        // A candidate left means the review is not finished: the clips between confirmed cuts may
        // still hold a boundary the user would confirm, and the proposal's score would count the
        // candidate as deleted.
        if (!c.isConfirmed())
            return false;
        confirmed = true;
        count(c.frame);
    }
    return confirmed && labelled >= kMinimumLabelledClips;
}

bool renewsWithCuration(const MotionDocument &take)
{
    if (isCurated(take))
        return false;
    const QString &method = take.detectionParams().method;
    if (method == QLatin1String(kLibraryMethodId))
        return true;
    if (method != QLatin1String(ChangePointDetector::kId))
        return false; // the user chose another detector for this take
    const CutList &cuts = take.cutList();
    const auto &all = cuts.cuts();
    if (std::any_of(all.begin(), all.end(), [](const Cut &c) { return c.isConfirmed(); }))
        return false;
    const auto &attributes = cuts.allClipAttributes();
    return std::none_of(attributes.begin(), attributes.end(), [](const ClipAttributes &a) { return !a.label.isEmpty(); });
}

int curatedTakeCount(const Project &project)
{
    int n = 0;
    for (const MotionDocument *d : project.takes())
        n += isCurated(*d) ? 1 : 0;
    return n;
}

QString detectorForNewTake(int curatedTakes, const QString &fallback)
{
    return curatedTakes >= kMinimumCuratedTakes ? QString::fromLatin1(kLibraryMethodId) : fallback;
}

EditResult applyLibraryProposal(MotionDocument &take, const LibraryProposal &proposal)
{
    if (!take.features())
        return EditResult::refused(take.featureMessage());
    DetectionParams params = take.detectionParams();
    params.method = QString::fromLatin1(kLibraryMethodId);
    return take.applyProposal(proposalOutput(*take.features(), params.cutoffHz, proposal), proposalSuggestions(proposal), params,
                              proposal.labelledFromOtherPerformersOnly());
}

std::shared_ptr<const DetectionOutput> proposalOutput(const FeatureSignal &features, double cutoffHz, const LibraryProposal &proposal)
{
    auto out = std::make_shared<DetectionOutput>(detectorsupport::chartOutput(features, cutoffHz));
    out->candidates = libraryCandidates(proposal);
    return out;
}

SuggestedLabels proposalSuggestions(const LibraryProposal &proposal)
{
    SuggestedLabels out;
    for (const ProposedClip &c : proposal.clips)
        if (!c.label.isEmpty() && c.last >= c.first)
            out.push_back({c.first, c.last, c.label, std::clamp(c.confidence, 0.0, 1.0)});
    return out;
}

namespace {
/** A take opened from the feature cache and not shown yet has its features there. */
bool hasCachedFeatures(const MotionDocument &take)
{
    return !take.features() && !take.data().featureCacheFile.isEmpty() && take.featureMessage().isEmpty();
}
} // namespace

bool isCurated(const MotionDocument &take)
{
    return isCurated(take.cutList(), take.features() != nullptr || hasCachedFeatures(take));
}

void curatedCutsAndLabels(const CutList &cuts, CuratedTake &out)
{
    out.cuts.clear();
    out.clipLabels.clear();
    for (const Cut &c : cuts.cuts())
        if (c.isConfirmed())
            out.cuts.push_back(c.frame);
    std::vector<int> firsts{0};
    firsts.insert(firsts.end(), out.cuts.begin(), out.cuts.end());
    for (int first : firsts) {
        const int clip = cuts.clipAt(first);
        const ClipAttributes &a = cuts.clipAttributes(clip);
        out.clipLabels << (a.excluded ? QString() : a.label.trimmed());
    }
}

CuratedTake curatedTakeOf(const MotionDocument &take)
{
    CuratedTake out;
    if (hasCachedFeatures(take)) {
        // The library detector's samples from the cache: no motion read, no forward kinematics.
        CachedTake cached;
        if (readTakeCache(take.data().featureCacheFile, take.source().sha256, cacheKeyOf(take.data()),
                          CacheLabelSamples, cached, nullptr))
            out.samples = std::move(cached.labelSamples);
        curatedCutsAndLabels(take.cutList(), out);
        return out;
    }
    if (!take.features())
        return out;
    out.features = take.features();
    out.directions = std::make_shared<const std::vector<float>>(computeBoneDirections(take.take(), take.features()->boneMap));
    out.boneLengths = restBoneLengths(take.take(), take.features()->boneMap);
    curatedCutsAndLabels(take.cutList(), out);
    return out;
}

std::vector<CuratedTake> curatedTakesOf(const Project &project, const MotionDocument *except)
{
    std::vector<CuratedTake> out;
    for (const MotionDocument *d : project.takes())
        if (d != except && isCurated(*d))
            out.push_back(curatedTakeOf(*d));
    return out;
}

QString curatedCutsFromTruth(const GroundTruth &truth, int frameCount, CutList &out)
{
    // A file made for another version of the take (trimmed, re-exported, the AMC instead of the
    // BVH with its extra first frame) would put every cut and label off by the difference.
    if (truth.frames > 0 && truth.frames != frameCount)
        return QCoreApplication::translate("Evaluation", "it describes a take of %1 frames, the take has %2").arg(truth.frames).arg(frameCount);
    if (const QString why = truth.segmentProblem(frameCount); !why.isEmpty())
        return why;
    for (int c : truth.cuts)
        if (c < 1 || c >= frameCount)
            return QCoreApplication::translate("Evaluation", "cut %1 lies beyond the take's %2 frames").arg(c).arg(frameCount);
    out = CutList(frameCount);
    struct Piece {
        int first;
        QString label;
    };
    std::vector<Piece> pieces;
    int previousEnd = -1;
    for (const GroundTruth::Segment &s : truth.segments) {
        if (previousEnd >= 0 && s.start > previousEnd + 1)
            pieces.push_back({previousEnd + 1, QString()}); // an unlabelled gap
        if (pieces.empty() || pieces.back().label != s.label)
            pieces.push_back({s.start, s.label});
        previousEnd = s.end;
    }
    if (previousEnd + 1 < frameCount)
        pieces.push_back({previousEnd + 1, QString()});
    for (size_t i = 1; i < pieces.size(); ++i) {
        Cut cut;
        cut.frame = pieces[i].first;
        cut.state = CutState::Confirmed;
        out.insert(cut);
    }
    // The first clip includes any frames before the first segment (a reference pose).
    for (size_t i = 0; i < pieces.size(); ++i)
        out.setClipLabel(static_cast<int>(i), pieces[i].label);
    return {};
}

QString applyCuratedCuts(MotionDocument &take, const CutList &curated)
{
    if (curated.frameCount() != take.frameCount())
        return QCoreApplication::translate("Evaluation", "the curated cuts are for %1 frames, the take has %2")
            .arg(curated.frameCount())
            .arg(take.frameCount());
    MacroGuard guard(take.undoStack(), CommandText(QT_TRANSLATE_NOOP("Commands", "Curate %1 from its ground truth")).arg(take.name()));
    if (take.cutCount() > 0)
        take.removeCutsInRange(0, take.frameCount());
    for (const Cut &c : curated.cuts())
        if (const EditResult r = take.insertCut(c.frame); !r.ok())
            return r.reason;
    for (int i = 0; i < curated.clipCount(); ++i)
        if (take.cutList().clipAttributes(i).label != curated.clipAttributes(i).label)
            take.setClipLabel(i, curated.clipAttributes(i).label);
    return {};
}

} // namespace mocapcut
