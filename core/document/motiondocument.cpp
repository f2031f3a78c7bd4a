// SPDX-License-Identifier: GPL-3.0-or-later
#include "motiondocument.h"

#include "document/project.h"

#include "analysis/detector.h"
#include "commands/applydetectioncommand.h"
#include "commands/applyproposalcommand.h"
#include "commands/commandids.h"
#include "commands/confirmcutscommand.h"
#include "commands/dismisssuggestioncommand.h"
#include "commands/insertcutcommand.h"
#include "commands/macroguard.h"
#include "commands/movecutcommand.h"
#include "commands/removecutcommand.h"
#include "commands/removecutsinrangecommand.h"
#include "commands/restorecandidatecommand.h"
#include "commands/setbonemapcommand.h"
#include "commands/setclipvaluecommand.h"
#include "commands/setdetectionparamscommand.h"
#include "document/libraryoutput.h"
#include "document/loopnotice.h"
#include "document/takesource.h"

#include <QDateTime>
#include <QFileInfo>
#include <algorithm>
#include <utility>
#include <cmath>

namespace mocapcut {

MotionDocument::MotionDocument(QObject *parent)
    : QObject(parent)
{
    connect(&mUndoStack, &QUndoStack::cleanChanged, this, &MotionDocument::updateModified);
    connect(&mUndoStack, &QUndoStack::indexChanged, this, &MotionDocument::noteEdited);
}

void MotionDocument::announce(TakeChange change)
{
    if (mProject)
        mProject->relayTakeChange(this, change);
}

void MotionDocument::noteEdited(int index)
{
    announce(TakeChange::History);
    // The command pushed or redone (index went up or stayed: a merge), or the one undone.
    const int last = std::exchange(mLastUndoIndex, index);
    const QUndoCommand *acted = index >= last ? (index > 0 ? mUndoStack.command(index - 1) : nullptr)
                                              : mUndoStack.command(index);
    // The library's proposals are applied by the machine, not the curator: they are not an edit
    // ("last edited" tells a curator which takes someone worked on), nor is clearing the stack.
    if (!acted || acted->id() == commandId(CommandId::ApplyProposal))
        return;
    mData.editedMs = QDateTime::currentMSecsSinceEpoch();
    announce(TakeChange::Edited);
    emit editedChanged();
}

MotionDocument::MotionDocument(TakeData data, QObject *parent)
    : MotionDocument(parent)
{
    mData = std::move(data);
    mExtraModified = false;
}

MotionDocument::~MotionDocument()
{
    // Commands hold a raw pointer to this document; drop them before members go.
    mUndoStack.clear();
}

double MotionDocument::frameTime() const
{
    if (mData.take.motion.frameTime() > 0)
        return mData.take.motion.frameTime();
    if (mData.features)
        return mData.features->frameTime;
    if (mData.frameTime > 0)
        return mData.frameTime;
    // Neither motion nor features nor a cache (a missing source): the project file keeps the
    // frame time only in the take's recorded proposal; without it durations would show 0 s.
    return mData.proposal.frameTime;
}

bool MotionDocument::isModified() const
{
    return mExtraModified || !mUndoStack.isClean();
}

void MotionDocument::markSaved()
{
    mUndoStack.setClean();
    setExtraModified(false);
}

void MotionDocument::setExtraModified(bool modified)
{
    mExtraModified = modified;
    updateModified();
}

void MotionDocument::updateModified()
{
    const bool m = isModified();
    if (m != mLastModified) {
        mLastModified = m;
        announce(TakeChange::Modified);
        emit modifiedChanged(m);
    }
}

namespace {
/** minClipSeconds() of params in frames of frameTime, at least 1. */
int minClipFramesOf(const DetectionParams &params, double frameTime)
{
    return frameTime > 0 ? std::max(1, int(std::lround(minClipSeconds(params) / frameTime))) : 1;
}
} // namespace

int MotionDocument::minClipFrames() const
{
    return minClipFramesOf(detectionParams(), frameTime());
}

int MotionDocument::clampMoveTarget(int index, int frame) const
{
    return mData.cuts.clampMoveTarget(index, frame, minClipFrames());
}

int MotionDocument::rejectToleranceFrames() const
{
    const double ft = frameTime();
    return ft > 0 ? std::max(1, int(std::lround(kRejectToleranceSeconds / ft))) : 1;
}

CutList MotionDocument::cutListWithCandidates(const DetectionOutput &output, const DetectionParams &params) const
{
    CandidateFilter filter;
    filter.minClipFrames = minClipFramesOf(params, frameTime());
    filter.rejectToleranceFrames = rejectToleranceFrames();
    return mData.cuts.withCandidates(output.candidates, filter);
}

// --- edit requests ------------------------------------------------------------

EditResult MotionDocument::insertCut(int frame)
{
    if (QString why = mData.cuts.canInsert(frame); !why.isEmpty())
        return EditResult::refused(why);
    Cut cut;
    cut.frame = frame;
    cut.state = CutState::Confirmed;
    const int clip = clipAt(frame);
    const LoopNotice before = LoopNotice::of(mData.cuts, clip, clip);
    mUndoStack.push(new InsertCutCommand(this, cut));
    return EditResult::success(LoopNotice::notice(before, LoopNotice::of(mData.cuts, clip, clip + 1)));
}

EditResult MotionDocument::removeCut(int frame)
{
    if (QString why = mData.cuts.canRemove(frame); !why.isEmpty())
        return EditResult::refused(why);
    const int index = mData.cuts.indexOf(frame);
    const LoopNotice before = LoopNotice::of(mData.cuts, index, index + 1);
    mUndoStack.push(new RemoveCutCommand(this, frame));
    return EditResult::success(LoopNotice::notice(before, LoopNotice::of(mData.cuts, index, index)));
}

EditResult MotionDocument::moveCut(int fromFrame, int toFrame, int dragId)
{
    if (QString why = mData.cuts.canMove(fromFrame, toFrame, minClipFrames()); !why.isEmpty())
        return EditResult::refused(why);
    // The clips beside the cut: the only ones whose loop range a move can clear (or, in a
    // drag, keep again).
    const int index = mData.cuts.indexOf(fromFrame);
    const LoopNotice before = LoopNotice::of(mData.cuts, index, index + 1);
    mUndoStack.push(new MoveCutCommand(this, fromFrame, toFrame, dragId));
    return EditResult::success(LoopNotice::notice(before, LoopNotice::of(mData.cuts, index, index + 1)));
}

namespace {
/** The top command, when it is the still-open entry of a gesture. */
template <typename Command>
Command *openGesture(QUndoStack &stack, int id, int gestureId)
{
    if (stack.index() == 0 || gestureId < 0)
        return nullptr;
    auto *cmd = const_cast<QUndoCommand *>(stack.command(stack.index() - 1));
    if (!cmd || cmd->id() != id)
        return nullptr;
    return static_cast<Command *>(cmd);
}
}

void MotionDocument::finishDrag(int dragId)
{
    if (auto *cmd = openGesture<MoveCutCommand>(mUndoStack, commandId(CommandId::MoveCut), dragId))
        if (cmd->dragId() == dragId)
            cmd->setCommitted();
}

void MotionDocument::cancelDrag(int dragId)
{
    if (auto *cmd = openGesture<MoveCutCommand>(mUndoStack, commandId(CommandId::MoveCut), dragId)) {
        if (cmd->dragId() == dragId && !cmd->isCommitted()) {
            cmd->cancel();
            mUndoStack.undo();  // undo() sees the command obsolete afterwards and deletes it
        }
    }
}

EditResult MotionDocument::confirmCuts(const QList<int> &frames, CutState state)
{
    std::vector<int> list(frames.begin(), frames.end());
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    if (list.empty())
        return EditResult::refused(tr("No cuts selected."));
    bool anyChange = false;
    for (int f : list) {
        if (QString why = mData.cuts.canRemove(f); !why.isEmpty())
            return EditResult::refused(why);
        anyChange = anyChange || mData.cuts.cut(mData.cuts.indexOf(f)).state != state;
    }
    if (!anyChange)
        return EditResult::refused(state == CutState::Confirmed ? tr("The selected cuts are already confirmed.")
                                                                : tr("The selected cuts are already candidates."));
    mUndoStack.push(new ConfirmCutsCommand(this, std::move(list), state));
    return EditResult::success();
}

EditResult MotionDocument::setClipLabel(int clipIndex, const QString &label)
{
    if (QString why = mData.cuts.checkClipIndex(clipIndex); !why.isEmpty())
        return EditResult::refused(why);
    const QString trimmed = label.trimmed();
    if (mData.cuts.clipAttributes(clipIndex).label == trimmed)
        return EditResult::refused(tr("Clip %1 already has this label.").arg(clipIndex + 1));
    mUndoStack.push(new SetClipLabelCommand(this, clipIndex, trimmed));
    return EditResult::success();
}

EditResult MotionDocument::setClipExcluded(int clipIndex, bool excluded)
{
    if (QString why = mData.cuts.checkClipIndex(clipIndex); !why.isEmpty())
        return EditResult::refused(why);
    if (mData.cuts.clipAttributes(clipIndex).excluded == excluded)
        return EditResult::refused(excluded ? tr("Clip %1 is already excluded.").arg(clipIndex + 1)
                                            : tr("Clip %1 is already included.").arg(clipIndex + 1));
    mUndoStack.push(new SetClipExcludedCommand(this, clipIndex, excluded));
    return EditResult::success();
}

EditResult MotionDocument::setClipLoop(int clipIndex, const LoopRange &loop)
{
    if (QString why = mData.cuts.checkClipIndex(clipIndex); !why.isEmpty())
        return EditResult::refused(why);
    const Clip c = mData.cuts.clip(clipIndex);
    if (loop.isSet() && (loop.first < c.first || loop.last > c.last))
        return EditResult::refused(tr("Frames %1-%2 are not inside clip %3 (frames %4-%5).")
                                       .arg(loop.first).arg(loop.last).arg(clipIndex + 1).arg(c.first).arg(c.last));
    if (!loop.isSet() && (loop.first >= 0 || loop.last >= 0))
        return EditResult::refused(tr("A loop needs at least two frames."));
    if (c.loop == loop)
        return EditResult::refused(loop.isSet() ? tr("Clip %1 already loops over these frames.").arg(clipIndex + 1)
                                                : tr("Clip %1 has no loop.").arg(clipIndex + 1));
    mUndoStack.push(new SetClipLoopCommand(this, clipIndex, loop));
    return EditResult::success();
}

EditResult MotionDocument::splitClip(int frame)
{
    if (QString why = mData.cuts.canInsert(frame); !why.isEmpty())
        return EditResult::refused(why);
    const int clip = clipAt(frame);
    const LoopNotice before = LoopNotice::of(mData.cuts, clip, clip);
    mUndoStack.push(InsertCutCommand::split(this, frame));
    return EditResult::success(LoopNotice::notice(before, LoopNotice::of(mData.cuts, clip, clip + 1)));
}

EditResult MotionDocument::restoreCandidate(int rejectedFrame)
{
    if (!std::binary_search(rejectedFrames().begin(), rejectedFrames().end(), rejectedFrame))
        return EditResult::refused(tr("Frame %1 holds no rejected candidate.").arg(rejectedFrame));
    const int clip = clipAt(rejectedFrame);
    const LoopNotice before = LoopNotice::of(mData.cuts, clip, clip);
    mUndoStack.push(new RestoreCandidateCommand(this, rejectedFrame));
    return EditResult::success(LoopNotice::notice(before, LoopNotice::of(mData.cuts, clip, clip + 1)));
}

EditResult MotionDocument::markCutWhileWatching(int playheadFrame, double reactionSeconds, bool snap, int *placedAt)
{
    const int frames = frameCount();
    const double ft = frameTime();
    if (frames < 2 || !(ft > 0))
        return EditResult::refused(mData.cuts.canInsert(1));
    int target = std::clamp(playheadFrame - int(std::lround(std::max(0.0, reactionSeconds) / ft)), 1, frames - 1);
    if (snap) {
        // The nearest motion change the detector saw (a proposed cut, or one of its
        // candidates that was filtered out) within the snap distance.
        const int reach = int(std::lround(kMarkSnapSeconds / ft));
        int best = -1;
        auto consider = [&](int f) {
            if (f >= 1 && f <= frames - 1 && std::abs(f - target) <= reach
                && (best < 0 || std::abs(f - target) < std::abs(best - target)))
                best = f;
        };
        for (const Cut &c : mData.cuts.cuts())
            if (!c.isConfirmed())
                consider(c.frame);
        if (mData.detection)
            for (const Candidate &c : mData.detection->candidates)
                consider(c.frame);
        if (best >= 0)
            target = best;
    }
    if (placedAt)
        *placedAt = target;
    const int existing = mData.cuts.indexOf(target);
    if (existing >= 0) {
        if (mData.cuts.cut(existing).isConfirmed())
            return EditResult::refused(tr("There is already a cut at frame %1.").arg(target));
        return confirmCuts({target});
    }
    return insertCut(target);
}

EditResult MotionDocument::removeCutsInRange(int first, int last)
{
    if (first > last)
        std::swap(first, last);
    auto *cmd = new RemoveCutsInRangeCommand(this, first, last);
    if (cmd->removedCount() == 0) {
        delete cmd;
        return EditResult::refused(tr("There are no cuts between frames %1 and %2.").arg(first).arg(last));
    }
    const LoopNotice before = LoopNotice::of(mData.cuts);
    mUndoStack.push(cmd);
    return EditResult::success(LoopNotice::notice(before, LoopNotice::of(mData.cuts)));
}

std::shared_ptr<const DetectionOutput> MotionDocument::runDetection(const DetectionParams &params, QString *error) const
{
    auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        return std::shared_ptr<const DetectionOutput>();
    };
    if (!mData.features)
        return fail(mData.featureMessage.isEmpty() ? tr("This take has no features to detect cuts on.")
                                                   : mData.featureMessage);
    // The library's proposals need the project; here they stay as they are and only the
    // chart's signal follows the parameters (LibraryProposer recomputes the proposals).
    if (params.method == QLatin1String(kLibraryMethodId))
        return libraryOutputOf(*mData.features, params.cutoffHz, mData.cuts);
    const Detector *detector = Detector::find(params.method);
    if (!detector)
        return fail(tr("Unknown detection method \u201c%1\u201d.").arg(params.method));
    return std::make_shared<const DetectionOutput>(detector->detect(*mData.features, params));
}

const SuggestedLabel *MotionDocument::suggestionFor(int clipIndex) const
{
    if (clipIndex < 0 || clipIndex >= clipCount() || mData.suggestions.empty())
        return nullptr;
    return dominantSuggestion(mData.suggestions, mData.cuts.clipFirst(clipIndex), mData.cuts.clipLast(clipIndex));
}

int MotionDocument::pendingSuggestionCount() const
{
    int n = 0;
    for (int i = 0; i < clipCount() && !mData.suggestions.empty(); ++i)
        n += mData.cuts.clipAttributes(i).label.isEmpty() && suggestionFor(i) ? 1 : 0;
    return n;
}

EditResult MotionDocument::acceptSuggestion(int clipIndex)
{
    if (QString why = mData.cuts.checkClipIndex(clipIndex); !why.isEmpty())
        return EditResult::refused(why);
    const SuggestedLabel *s = suggestionFor(clipIndex);
    if (!s)
        return EditResult::refused(tr("Clip %1 has no suggested label.").arg(clipIndex + 1));
    if (!mData.cuts.clipAttributes(clipIndex).label.isEmpty())
        return EditResult::refused(tr("Clip %1 already has a label; a suggestion never replaces it.").arg(clipIndex + 1));
    auto *cmd = new SetClipLabelCommand(this, clipIndex, s->label);
    cmd->setText(CommandText(QT_TRANSLATE_NOOP("Commands", "Accept suggested label \u201c%1\u201d for clip %2")).arg(s->label).arg(clipIndex + 1));
    mUndoStack.push(cmd);
    return EditResult::success();
}

EditResult MotionDocument::dismissSuggestion(int clipIndex)
{
    if (QString why = mData.cuts.checkClipIndex(clipIndex); !why.isEmpty())
        return EditResult::refused(why);
    const SuggestedLabel *s = suggestionFor(clipIndex);
    if (!s)
        return EditResult::refused(tr("Clip %1 has no suggested label.").arg(clipIndex + 1));
    if (!mData.cuts.clipAttributes(clipIndex).label.isEmpty())
        return EditResult::refused(tr("Clip %1 already has a label; its suggestion is not shown.").arg(clipIndex + 1));
    mUndoStack.push(new DismissSuggestionCommand(this, clipIndex, *s));
    return EditResult::success();
}

EditResult MotionDocument::acceptAllSuggestions()
{
    const int n = pendingSuggestionCount();
    if (n == 0)
        return EditResult::refused(tr("No clip without a label has a suggested label."));
    MacroGuard guard(&mUndoStack, CommandText(QT_TRANSLATE_N_NOOP("Commands", "Accept %n suggested label(s)"), n));
    for (int i = 0; i < clipCount(); ++i)
        if (mData.cuts.clipAttributes(i).label.isEmpty())
            if (const SuggestedLabel *s = suggestionFor(i))
                mUndoStack.push(new SetClipLabelCommand(this, i, s->label));
    return EditResult::success();
}

EditResult MotionDocument::applyProposal(std::shared_ptr<const DetectionOutput> output, SuggestedLabels suggestions,
                                         const DetectionParams &params, bool labelsFromOtherPerformers)
{
    if (!output)
        return EditResult::refused(tr("There is no detection result to apply."));
    if (mData.cuts.frameCount() < 2)
        return EditResult::refused(mData.cuts.canInsert(1));
    // Suggestions must lie inside the take, sorted and apart (dominantSuggestion() relies on it).
    const int frames = frameCount();
    SuggestedLabels clean;
    for (SuggestedLabel &g : suggestions) {
        g.first = std::max(g.first, clean.empty() ? 0 : clean.back().last + 1);
        g.last = std::min(g.last, frames - 1);
        if (g.first <= g.last && !g.label.trimmed().isEmpty())
            clean.push_back(std::move(g));
    }
    const LoopNotice before = LoopNotice::of(mData.cuts);
    mUndoStack.push(new ApplyProposalCommand(this, std::move(output), std::move(clean), params, labelsFromOtherPerformers));
    return EditResult::success(LoopNotice::notice(before, LoopNotice::of(mData.cuts)));
}

EditResult MotionDocument::applyDetection()
{
    QString why;
    auto output = runDetection(mData.params, &why);
    if (!output)
        return EditResult::refused(why);
    return applyDetection(std::move(output));
}

EditResult MotionDocument::applyDetection(std::shared_ptr<const DetectionOutput> output)
{
    if (!output)
        return EditResult::refused(tr("There is no detection result to apply."));
    if (mData.cuts.frameCount() < 2)
        return EditResult::refused(mData.cuts.canInsert(1));
    const LoopNotice before = LoopNotice::of(mData.cuts);
    mUndoStack.push(new ApplyDetectionCommand(this, std::move(output)));
    return EditResult::success(LoopNotice::notice(before, LoopNotice::of(mData.cuts)));
}

EditResult MotionDocument::setDetectionParams(const DetectionParams &params, bool redetect, int mergeId)
{
    if (!(params.param >= 0.0 && params.param <= 1.0))
        return EditResult::refused(tr("The jump parameter must be between 0 and 1 (got %1).").arg(params.param));
    if (!(params.cutoffHz > 0.0))
        return EditResult::refused(tr("The cut-off frequency must be above 0 Hz (got %1).").arg(params.cutoffHz));
    if (!(params.minGapSeconds >= 0.0))
        return EditResult::refused(tr("The minimum gap must not be negative (got %1).").arg(params.minGapSeconds));
    std::shared_ptr<const DetectionOutput> output;
    if (redetect) {
        QString why;
        output = runDetection(params, &why);
        if (!output)
            return EditResult::refused(why);
    } else if (params == mData.params) {
        return EditResult::refused(tr("The detection parameters are unchanged."));
    }
    const LoopNotice before = LoopNotice::of(mData.cuts);
    mUndoStack.push(new SetDetectionParamsCommand(this, params, std::move(output), mergeId));
    return EditResult::success(LoopNotice::notice(before, LoopNotice::of(mData.cuts)));
}

EditResult MotionDocument::setBoneMap(const std::optional<BoneMapNames> &names)
{
    if (mData.take.motion.frameCount() == 0)
        return EditResult::refused(tr("The take's motion is not loaded, so its bones cannot be mapped."));
    if (names == mData.boneMapOverride)
        return EditResult::refused(tr("The bone map is unchanged."));
    BoneMapState after;
    after.override = names;
    after.features = featuresForTake(mData.take, names, &after.featureMessage);
    if (!after.features)
        return EditResult::refused(after.featureMessage);
    const Detector *detector = Detector::find(mData.params.method);
    if (detector)
        after.detection = std::make_shared<const DetectionOutput>(detector->detect(*after.features, mData.params));
    else if (mData.params.method == QLatin1String(kLibraryMethodId))
        after.detection = libraryOutputOf(*after.features, mData.params.cutoffHz, mData.cuts);
    // The same rules as a re-detection: no cut at a rejected frame, none too close to a confirmed one.
    after.cuts = after.detection ? cutListWithCandidates(*after.detection) : mData.cuts;
    after.proposal = after.detection ? proposalAfter(after.cuts, mData.params.method) : mData.proposal;
    BoneMapState before{mData.boneMapOverride, mData.features, mData.featureMessage, mData.detection, mData.cuts, mData.proposal};
    const LoopNotice loopsBefore = LoopNotice::of(mData.cuts);
    mUndoStack.push(new SetBoneMapCommand(this, std::move(before), std::move(after)));
    return EditResult::success(LoopNotice::notice(loopsBefore, LoopNotice::of(mData.cuts)));
}

void MotionDocument::finishParamsChange(int mergeId)
{
    if (auto *cmd = openGesture<SetDetectionParamsCommand>(
            mUndoStack, commandId(CommandId::SetDetectionParams), mergeId))
        if (cmd->mergeId() == mergeId)
            cmd->setCommitted();
}

// --- non-undoable -------------------------------------------------------------

void MotionDocument::adopt(TakeData data)
{
    emit aboutToReset();
    mUndoStack.clear();
    mData = std::move(data);
    mExtraModified = false;
    announce(TakeChange::Reset);
    emit reset();
    announce(TakeChange::Cuts);
    emit cutsChanged();
    updateModified();
}

void MotionDocument::attachContent(Take take, std::shared_ptr<const FeatureSignal> features,
                                   std::shared_ptr<const DetectionOutput> detection, const QString &featureMessage)
{
    emit aboutToReset();
    if (mData.frameTime <= 0)
        mData.frameTime = take.motion.frameTime();
    mData.take = std::move(take);
    if (features) {
        mData.features = std::move(features);
        mData.detection = std::move(detection);
    }
    mData.featureMessage = featureMessage;
    announce(TakeChange::Reset);
    emit reset();
    announce(TakeChange::Cuts);
    emit cutsChanged();
    announce(TakeChange::Features);
    emit featuresChanged();
    emit detectionOutputChanged();
    announce(TakeChange::SourceState);
    emit sourceStateChanged();
}

void MotionDocument::attachFeatures(std::shared_ptr<const FeatureSignal> features,
                                    std::shared_ptr<const DetectionOutput> detection)
{
    mData.features = std::move(features);
    mData.detection = std::move(detection);
    announce(TakeChange::Features);
    emit featuresChanged();
    emit detectionOutputChanged();
}

void MotionDocument::releaseMotion()
{
    if (!isMotionLoaded())
        return;
    emit aboutToReset();
    mData.take = Take();
    announce(TakeChange::Reset);
    emit reset();
    announce(TakeChange::Cuts);
    emit cutsChanged();
    announce(TakeChange::SourceState);
    emit sourceStateChanged();
}

bool MotionDocument::relocate(const QString &newPath, QString *error)
{
    TakeData fresh;
    LoadError why;
    if (!loadSource(newPath, mData, fresh, why)) {
        if (error)
            *error = why.toString();
        return false;
    }
    applyRelocation(std::move(fresh));
    return true;
}

void MotionDocument::applyRelocation(TakeData fresh)
{
    emit aboutToReset();
    // Undo entries refer to frames of the old source; after relocation they may be invalid.
    mUndoStack.clear();
    mData = std::move(fresh);
    announce(TakeChange::Reset);
    emit reset();
    announce(TakeChange::Cuts);
    emit cutsChanged();
    announce(TakeChange::SourceState);
    emit sourceStateChanged();
    setExtraModified(true);
}

void MotionDocument::setName(const QString &name)
{
    if (name == mData.name)
        return;
    mData.name = name;
    announce(TakeChange::Name);
    emit nameChanged();
    setExtraModified(true);
}

void MotionDocument::setBoneMapOverride(const std::optional<BoneMapNames> &names)
{
    mData.boneMapOverride = names;
    emit boneMapOverrideChanged();
    setExtraModified(true);
}

void MotionDocument::setFeatures(std::shared_ptr<const FeatureSignal> features, const QString &message)
{
    mData.features = std::move(features);
    mData.featureMessage = message;
    mData.detection.reset();
    announce(TakeChange::Features);
    emit featuresChanged();
    emit detectionOutputChanged();
}

// --- mutators -----------------------------------------------------------------

int MotionDocument::doInsertCut(const Cut &cut)
{
    const int index = mData.cuts.lowerBound(cut.frame);
    const LoopRange loopBefore = mData.cuts.clipAttributes(index).loop;
    emit cutAboutToBeInserted(index);
    emit clipAboutToBeInserted(index + 1);
    mData.cuts.insert(cut);
    emit cutInserted(index);
    emit clipInserted(index + 1);
    emit clipRangeChanged(index);
    if (mData.cuts.clipAttributes(index).loop != loopBefore)
        emit clipLoopChanged(index);
    announce(TakeChange::Cuts);
    emit cutsChanged();
    return index;
}

CutList::Removed MotionDocument::doRemoveCut(int index, const ClipAttributes *merged)
{
    emit cutAboutToBeRemoved(index);
    emit clipAboutToBeRemoved(index + 1);
    const ClipAttributes before = mData.cuts.clipAttributes(index);
    CutList::Removed removed = mData.cuts.remove(index);
    if (merged)
        mData.cuts.setClipAttributes(index, *merged);
    const ClipAttributes &after = mData.cuts.clipAttributes(index);
    emit cutRemoved(index);
    emit clipRemoved(index + 1);
    emit clipRangeChanged(index);
    if (after.label != before.label) {
        announce(TakeChange::ClipLabel);
        emit clipLabelChanged(index);
    }
    if (after.excluded != before.excluded)
        emit clipExcludedChanged(index);
    if (after.loop != before.loop)
        emit clipLoopChanged(index);
    announce(TakeChange::Cuts);
    emit cutsChanged();
    return removed;
}

int MotionDocument::doRestoreCut(const CutList::Removed &removed)
{
    const int index = mData.cuts.lowerBound(removed.cut.frame);
    const ClipAttributes before = mData.cuts.clipAttributes(index);
    emit cutAboutToBeInserted(index);
    emit clipAboutToBeInserted(index + 1);
    mData.cuts.restore(removed);
    emit cutInserted(index);
    emit clipInserted(index + 1);
    emit clipRangeChanged(index);
    if (removed.left.label != before.label) {
        announce(TakeChange::ClipLabel);
        emit clipLabelChanged(index);
    }
    if (removed.left.excluded != before.excluded)
        emit clipExcludedChanged(index);
    if (removed.left.loop != before.loop)
        emit clipLoopChanged(index);
    announce(TakeChange::Cuts);
    emit cutsChanged();
    return index;
}

void MotionDocument::doMoveCut(int index, int toFrame)
{
    const int from = mData.cuts.cut(index).frame;
    const LoopRange left = mData.cuts.clipAttributes(index).loop, right = mData.cuts.clipAttributes(index + 1).loop;
    mData.cuts.move(index, toFrame);
    emit cutMoved(index, from, toFrame);
    emit clipRangeChanged(index);
    emit clipRangeChanged(index + 1);
    if (mData.cuts.clipAttributes(index).loop != left)
        emit clipLoopChanged(index);
    if (mData.cuts.clipAttributes(index + 1).loop != right)
        emit clipLoopChanged(index + 1);
    announce(TakeChange::Cuts);
    emit cutsChanged();
}

void MotionDocument::doSetCutState(int index, CutState state)
{
    mData.cuts.setState(index, state);
    emit cutStateChanged(index);
    announce(TakeChange::Cuts);
    emit cutsChanged();
}

void MotionDocument::doSetClipLabel(int clipIndex, const QString &label)
{
    mData.cuts.setClipLabel(clipIndex, label);
    announce(TakeChange::ClipLabel);
    emit clipLabelChanged(clipIndex);
    announce(TakeChange::Cuts);
    emit cutsChanged();
}

void MotionDocument::doSetClipExcluded(int clipIndex, bool excluded)
{
    mData.cuts.setClipExcluded(clipIndex, excluded);
    emit clipExcludedChanged(clipIndex);
    announce(TakeChange::Cuts);
    emit cutsChanged();
}

void MotionDocument::doSetClipLoop(int clipIndex, const LoopRange &loop)
{
    mData.cuts.setClipLoop(clipIndex, loop);
    emit clipLoopChanged(clipIndex);
    announce(TakeChange::Cuts);
    emit cutsChanged();
}

void MotionDocument::doReplaceCuts(CutList cuts, std::shared_ptr<const DetectionOutput> output)
{
    emit cutsAboutToBeReplaced();
    const bool rejectedDiffer = cuts.rejectedFrames() != mData.cuts.rejectedFrames();
    mData.cuts = std::move(cuts);
    const bool outputChanged = output != mData.detection;
    mData.detection = std::move(output);
    announce(TakeChange::CutsReplaced);
    emit cutsReplaced();
    emit candidatesReplaced();
    if (outputChanged)
        emit detectionOutputChanged();
    if (rejectedDiffer)
        emit rejectedChanged();
    announce(TakeChange::Cuts);
    emit cutsChanged();
}

bool MotionDocument::doSetRejected(int frame, bool rejected)
{
    const bool changed = rejected ? mData.cuts.addRejected(frame) : mData.cuts.removeRejected(frame);
    if (changed)
        emit rejectedChanged();
    return changed;
}

void MotionDocument::doSetBoneMap(const BoneMapState &state)
{
    mData.boneMapOverride = state.override;
    mData.features = state.features;
    mData.featureMessage = state.featureMessage;
    emit boneMapOverrideChanged();
    announce(TakeChange::Features);
    emit featuresChanged();
    doReplaceCuts(state.cuts, state.detection);
    doSetProposal(state.proposal);
}

void MotionDocument::doApplyProposal(const CutList &cuts, std::shared_ptr<const DetectionOutput> output,
                                     const DetectionParams &params, const SuggestedLabels &suggestions)
{
    doSetDetectionParams(params);
    doReplaceCuts(cuts, std::move(output));
    if (suggestions != mData.suggestions) {
        mData.suggestions = suggestions;
        emit suggestionsChanged();
    }
}

void MotionDocument::doSetSuggestions(const SuggestedLabels &suggestions)
{
    if (suggestions == mData.suggestions)
        return;
    mData.suggestions = suggestions;
    emit suggestionsChanged();
}

void MotionDocument::doSetDismissedSuggestions(const DismissedSuggestions &dismissed)
{
    mData.dismissed = dismissed;
}

void MotionDocument::doSetProposal(const ProposalRecord &proposal)
{
    if (proposal == mData.proposal)
        return;
    mData.proposal = proposal;
    announce(TakeChange::Proposal);
    emit proposalChanged();
}

ProposalRecord MotionDocument::proposalAfter(const CutList &after, const QString &method) const
{
    if (!Detector::find(method))
        return mData.proposal;
    return ProposalRecord::ofCandidates(method, after, {}, frameTime());
}

void MotionDocument::doSetDetectionParams(const DetectionParams &params)
{
    if (params == mData.params)
        return;
    mData.params = params;
    emit detectionParamsChanged();
}

} // namespace mocapcut
