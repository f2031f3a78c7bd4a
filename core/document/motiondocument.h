// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "commands/editabletake.h"
#include "document/editresult.h"
#include "model/takedata.h"

#include <QList>
#include <QObject>
#include <QUndoStack>
#include <memory>

namespace mocapcut {

class Project;

/**
 * A change of a take that its project reports for every take through one signal
 * (Project::takeChanged()), so that a view of all the takes (the Takes list, autosave)
 * needs one connection per project, not several per take. Each matches the document's
 * signal of the same name; History is any change of the take's undo stack index.
 */
enum class TakeChange {
    Name,         ///< nameChanged()
    Cuts,         ///< cutsChanged()
    ClipLabel,    ///< clipLabelChanged()
    CutsReplaced, ///< cutsReplaced()
    Reset,        ///< reset()
    SourceState,  ///< sourceStateChanged()
    Modified,     ///< modifiedChanged()
    Proposal,     ///< proposalChanged()
    Features,     ///< featuresChanged()
    Edited,       ///< editedChanged()
    History       ///< the undo stack's index changed (a push, undo, redo, or clearing it)
};

/**
 * One take being segmented: its motion, analysis results, cut list with clip
 * attributes, detection method and parameters, bone-map override, source state
 * and its own QUndoStack.
 *
 * Views read through the const accessors and edit through the request methods
 * (insertCut(), moveCut(), setClipLabel(), ...): those validate, push exactly
 * one undo entry (or a macro) and return EditResult; refused edits push nothing.
 * Only the document emits change signals; the signal indices map 1:1 onto
 * QAbstractItemModel calls of a cut model and a clip model:
 *
 *  - insert cut i:  cutAboutToBeInserted(i), clipAboutToBeInserted(i+1), [change],
 *                   cutInserted(i), clipInserted(i+1), clipRangeChanged(i), [clipLoopChanged(i)]
 *                   (clip i is split into i and i+1; both keep its label, the loop range
 *                   stays with the half holding it)
 *  - remove cut i:  cutAboutToBeRemoved(i), clipAboutToBeRemoved(i+1), [change],
 *                   cutRemoved(i), clipRemoved(i+1), clipRangeChanged(i), clipLabelChanged(i), clipExcludedChanged(i), clipLoopChanged(i)
 *  - move cut i:    [change], cutMoved(i, from, to), clipRangeChanged(i), clipRangeChanged(i+1),
 *                   [clipLoopChanged(i)], [clipLoopChanged(i+1)]
 *                   (a cut never passes its neighbours, so indices do not change)
 *  - wholesale replacement (detection, parameter change with redetect):
 *                   cutsAboutToBeReplaced(), [change], cutsReplaced(), candidatesReplaced()
 *  - load/reload/relocate: aboutToReset(), [change], reset()
 *
 * After any change of cuts or clips cutsChanged() is emitted last (coarse, for
 * repainting a chart). Selection and playhead are not part of the document.
 *
 * Loop ranges follow the cut edits (see CutList): a cut edit that leaves a clip's loop range
 * outside the clip clears it in the same undo entry, and the request's EditResult::notice
 * names the clip (undo restores both exactly). During a drag the entry keeps the loops the
 * clips had when it began, so one that fits again when the cut moves back is kept.
 *
 * Rejected candidates: removing a proposed cut, or dragging it away from the frame a
 * detector proposed, remembers that frame (undoable, saved in the project);
 * detection proposes nothing within rejectToleranceFrames() of it again, nor closer
 * than the detector's minimum clip length to a confirmed cut. rejectedChanged() follows
 * a change of the rejected frames (after the cut signals of the same edit).
 *
 * Moving a cut (a drag, a nudge, any moveCut()) keeps that same minimum clip length,
 * minClipFrames(), on both sides of the cut: clampMoveTarget() says where a move may go and
 * moveCut() refuses any other target. Inserting a cut only needs a free frame inside the take.
 *
 * The undo commands (core/commands) edit the take through EditableTake, which the document
 * implements privately: the request methods create the commands, which call the mutators
 * there; nothing else can.
 */
class MotionDocument final : public QObject, private EditableTake {
    Q_OBJECT
public:
    explicit MotionDocument(QObject *parent = nullptr);
    /** Adopts data built by a loader (see document/takesource.h and project/projectio.h). */
    explicit MotionDocument(TakeData data, QObject *parent = nullptr);
    ~MotionDocument() override;

    // --- reading -------------------------------------------------------------
    const QString &name() const { return mData.name; }
    const Take &take() const { return mData.take; }
    const Skeleton &skeleton() const { return mData.take.skeleton; }
    const Motion &motion() const { return mData.take.motion; }
    /** Frame count of the cut list: the motion's, or the recorded one when the source is missing. */
    int frameCount() const { return mData.cuts.frameCount(); }
    double frameTime() const override;
    const CutList &cutList() const override { return mData.cuts; }
    int cutCount() const { return mData.cuts.cutCount(); }
    const Cut &cut(int index) const { return mData.cuts.cut(index); }
    int clipCount() const { return mData.cuts.clipCount(); }
    Clip clip(int index) const { return mData.cuts.clip(index); }
    /** Clip containing frame, -1 outside the take. O(log n). */
    int clipAt(int frame) const { return mData.cuts.clipAt(frame); }
    /** Cut at exactly frame, -1 if none. O(log n). */
    int indexOfCut(int frame) const { return mData.cuts.indexOf(frame); }
    const std::shared_ptr<const FeatureSignal> &features() const { return mData.features; }
    const std::shared_ptr<const DetectionOutput> &detection() const override { return mData.detection; }
    const QString &featureMessage() const { return mData.featureMessage; }
    const DetectionParams &detectionParams() const override { return mData.params; }
    const std::optional<BoneMapNames> &boneMapOverride() const { return mData.boneMapOverride; }
    const SourceInfo &source() const { return mData.source; }
    SourceState sourceState() const { return mData.source.state; }
    /** Label suggestions of the library detector, by frame range (see SuggestedLabel). */
    const SuggestedLabels &suggestions() const override { return mData.suggestions; }
    /**
     * The label suggestions the user dismissed, by clip (see DismissedSuggestion): applyProposal()
     * leaves them out of the suggestions it applies while they hold.
     */
    const DismissedSuggestions &dismissedSuggestions() const override { return mData.dismissed; }
    /**
     * The suggestion shown for a clip: the one covering more than half of its frames, or
     * nullptr. Shown only while the clip has no label (a typed label always wins).
     */
    const SuggestedLabel *suggestionFor(int clipIndex) const;
    /** Clips without a label that have a suggestion (what "Accept All" would label). */
    int pendingSuggestionCount() const;
    /**
     * What the last detection run proposed for the take before the user's edits (the detector,
     * its candidates, its label suggestions): set when a detector's candidates replace the
     * take's (applyDetection(), setDetectionParams() with redetect, applyProposal(), setBoneMap()
     * and loadNewTake()), in the same undo entry; cut and label edits never change it. Unset for a
     * take that was never proposed for (added without detection, an older project).
     */
    const ProposalRecord &proposal() const override { return mData.proposal; }
    /** The whole state as a value (for saving, autosave and tests). */
    const TakeData &data() const { return mData; }
    /** When the user last edited the take (ms since the epoch, UTC; 0 = never): TakeData::editedMs. */
    qint64 editedMs() const { return mData.editedMs; }

    /** Frames whose proposed cut the user rejected (sorted). */
    const std::vector<int> &rejectedFrames() const { return mData.cuts.rejectedFrames(); }
    /** How close to a rejected frame a detection may not propose a cut: 0.2 s (at least 1 frame). */
    int rejectToleranceFrames() const;
    static constexpr double kRejectToleranceSeconds = 0.2;
    /**
     * The shortest clip a move of a cut leaves, in frames (at least 1): minClipSeconds() of
     * detectionParams(), the distance a re-detection keeps its candidates from a confirmed cut.
     */
    int minClipFrames() const;
    /** Nearest frame to frame that cut index may move to (CutList::clampMoveTarget() with minClipFrames()). */
    int clampMoveTarget(int index, int frame) const;
    /** Marking while watching snaps to a proposed cut within this distance of the marked frame. */
    static constexpr double kMarkSnapSeconds = 0.5;

    QUndoStack *undoStack() { return &mUndoStack; }
    const QUndoStack *undoStack() const { return &mUndoStack; }
    /** Unsaved edits: the stack is not clean, or a non-undoable change (bone map, relocate) happened. */
    bool isModified() const;
    /** Marks the current state as saved (stack clean). Call only after the file was committed. */
    void markSaved();

    // --- edit requests: validate, push one undo entry, or refuse with a reason ---
    /** Inserts a confirmed cut at frame. */
    EditResult insertCut(int frame);
    EditResult removeCut(int frame);
    /**
     * Moves the cut at fromFrame to toFrame (it becomes confirmed); refused unless toFrame is
     * where clampMoveTarget() lets it go (a drag or a nudge clamps first). With dragId >= 0
     * consecutive moves of the same drag merge into one undo entry until
     * finishDrag(dragId); a drag ending where it began leaves no entry.
     */
    EditResult moveCut(int fromFrame, int toFrame, int dragId = -1);
    /** Mouse release: the drag's entry stops merging. */
    void finishDrag(int dragId);
    /** Escape: puts the cut back where the drag began and leaves no undo entry. */
    void cancelDrag(int dragId);
    /** A new drag id, unique within this document. */
    int newDragId() { return ++mLastDragId; }
    /** Marks the cuts at frames as confirmed (or back to candidates with state = Candidate). */
    EditResult confirmCuts(const QList<int> &frames, CutState state = CutState::Confirmed);
    EditResult setClipLabel(int clipIndex, const QString &label);
    EditResult setClipExcluded(int clipIndex, bool excluded);
    /**
     * Makes frames [loop.first, loop.last] of the clip its loop (export writes them), or
     * clears it with an unset range. Refused unless the range lies inside the clip and
     * spans at least two frames.
     */
    EditResult setClipLoop(int clipIndex, const LoopRange &loop);
    /** Inserts a confirmed cut at frame, splitting the clip there (undo text names the clip). */
    EditResult splitClip(int frame);
    /** Forgets the rejection of frame and proposes a cut there again (one undo entry). */
    EditResult restoreCandidate(int rejectedFrame);
    /**
     * Marking while watching: a confirmed cut at playheadFrame - reactionSeconds (what the
     * user saw when deciding to press), with snap moved to the nearest proposed cut or
     * detected motion change within kMarkSnapSeconds. A candidate there becomes
     * confirmed. One undo entry; *placedAt (when given) receives the cut's frame.
     */
    EditResult markCutWhileWatching(int playheadFrame, double reactionSeconds, bool snap, int *placedAt = nullptr);
    /** Removes every cut with first <= frame <= last, as one undo entry. */
    EditResult removeCutsInRange(int first, int last);
    /**
     * Runs the detector of detectionParams() on features() and replaces the
     * candidates with its output, keeping confirmed cuts (one undo entry).
     */
    EditResult applyDetection();
    /** Same with an output computed elsewhere (e.g. on a worker thread). */
    EditResult applyDetection(std::shared_ptr<const DetectionOutput> output);
    /**
     * Changes the parameters; with redetect the candidates follow (same entry).
     * With mergeId >= 0 consecutive changes merge (slider drag) until finishParamsChange(mergeId).
     */
    EditResult setDetectionParams(const DetectionParams &params, bool redetect = true, int mergeId = -1);
    void finishParamsChange(int mergeId);

    /** Labels clip with its suggestion (one undo entry); refused when it has a label or no suggestion. */
    EditResult acceptSuggestion(int clipIndex);
    /** Labels every unlabelled clip that has a suggestion, as one undo entry; labels never change. */
    EditResult acceptAllSuggestions();
    /**
     * Dismisses the suggestion shown for clip (one undo entry): the take forgets it, so the clip
     * shows none and Accept All skips it. Refused when the clip has a label or no suggestion.
     */
    EditResult dismissSuggestion(int clipIndex);
    /**
     * The library detector's proposal (computed elsewhere, e.g. on a worker thread): candidates
     * from output (confirmed cuts, labels and rejected frames kept, as applyDetection()), the
     * label suggestions replaced and the parameters set (method "library"), as one undo entry.
     * labelsFromOtherPerformers goes into the proposal record (ProposalRecord).
     */
    EditResult applyProposal(std::shared_ptr<const DetectionOutput> output, SuggestedLabels suggestions,
                             const DetectionParams &params, bool labelsFromOtherPerformers = false);

    // --- non-undoable state changes (mark the document modified) -------------
    /** Uses another file for the take (after "Locate…"); cuts are kept, clamped to its length. */
    bool relocate(const QString &newPath, QString *error = nullptr);
    /**
     * The second half of relocate() for callers that ran loadSource(newPath, data(), fresh, ...)
     * on a worker thread: swaps fresh in (reset signals), clears the undo stack, marks modified.
     */
    void applyRelocation(TakeData fresh);
    /** Replaces everything (load, reload, recovery); clears the undo stack. */
    void adopt(TakeData data);
    /**
     * Whether the take's motion is in memory. A take opened from the feature cache has none
     * until it is shown (TakeLoader reads it on a worker thread).
     */
    bool isMotionLoaded() const { return mData.take.motion.frameCount() > 0; }
    /**
     * Puts in the motion (and features, chart detection) read for a take opened without it;
     * cuts, labels, undo stack and modified state stay as they are. Reset signals, then
     * featuresChanged(), detectionOutputChanged() and sourceStateChanged().
     */
    void attachContent(Take take, std::shared_ptr<const FeatureSignal> features,
                       std::shared_ptr<const DetectionOutput> detection, const QString &featureMessage);
    /**
     * Puts in features and the chart's detection output read for a take without motion (its
     * feature cache, shown while the motion loads). Motion, cuts, undo stack and modified
     * state stay: no reset, only featuresChanged() and detectionOutputChanged().
     */
    void attachFeatures(std::shared_ptr<const FeatureSignal> features, std::shared_ptr<const DetectionOutput> detection);
    /** Drops the motion again (memory budget); features, cuts and undo stack stay. Reset signals. */
    void releaseMotion();
    void setName(const QString &name);
    /** The take differs from its saved file without an undo entry to show it (restored recovery). */
    void markModified() { setExtraModified(true); }
    /** Stores the override; the caller recomputes features (see setFeatures). */
    void setBoneMapOverride(const std::optional<BoneMapNames> &names);
    /**
     * Maps the feature bones by hand (names) or automatically (nullopt), as one undo entry:
     * recomputes the features and the candidates of the current detector; confirmed cuts and
     * labels stay. Refused when the take has no motion, the map is unchanged, or it names
     * joints the skeleton lacks (the reason says which).
     */
    EditResult setBoneMap(const std::optional<BoneMapNames> &names);
    /** New features (after a bone-map change); detection output is cleared. */
    void setFeatures(std::shared_ptr<const FeatureSignal> features, const QString &message = {});

    /**
     * The cut list detection with params would give for output, keeping confirmed cuts and
     * leaving out rejected frames and candidates too close to a confirmed cut (no change made).
     */
    CutList cutListWithCandidates(const DetectionOutput &output, const DetectionParams &params) const override;
    CutList cutListWithCandidates(const DetectionOutput &output) const { return cutListWithCandidates(output, mData.params); }
    /** Runs the current detector on the features; null when there are no features or no such detector. */
    std::shared_ptr<const DetectionOutput> runDetection(const DetectionParams &params, QString *error = nullptr) const;

signals:
    void cutAboutToBeInserted(int index);
    void cutInserted(int index);
    void cutAboutToBeRemoved(int index);
    void cutRemoved(int index);
    void cutMoved(int index, int fromFrame, int toFrame);
    void cutStateChanged(int index);
    void clipAboutToBeInserted(int index);
    void clipInserted(int index);
    void clipAboutToBeRemoved(int index);
    void clipRemoved(int index);
    void clipRangeChanged(int index);
    void clipLabelChanged(int index);
    void clipExcludedChanged(int index);
    void clipLoopChanged(int index);
    void cutsAboutToBeReplaced();
    void cutsReplaced();
    void candidatesReplaced();
    void rejectedChanged();
    void cutsChanged();
    void detectionParamsChanged();
    void detectionOutputChanged();
    /** The label suggestions were replaced (after the cut signals of the same edit). */
    void suggestionsChanged();
    /** proposal() was replaced (a detection run, or its undo; after the cut signals of the same edit). */
    void proposalChanged();
    void featuresChanged();
    void boneMapOverrideChanged();
    void sourceStateChanged();
    void nameChanged();
    void aboutToReset();
    void reset();
    void modifiedChanged(bool modified);
    /** editedMs() changed: an undo entry was pushed, undone or redone (not the library's proposals). */
    void editedChanged();

private:
    friend class Project; // sets mProject while the take is one of its takes

    /** Tells the project, before the document's own signal: the project's bookkeeping and its listeners come before the views of this take. */
    void announce(TakeChange change);

    // EditableTake's mutators, for the commands only; they emit the signals.
    void doSetBoneMap(const BoneMapState &state) override;
    int doInsertCut(const Cut &cut) override;
    CutList::Removed doRemoveCut(int index, const ClipAttributes *merged = nullptr) override;
    int doRestoreCut(const CutList::Removed &removed) override;
    void doMoveCut(int index, int toFrame) override;
    void doSetCutState(int index, CutState state) override;
    void doSetClipLabel(int clipIndex, const QString &label) override;
    void doSetClipExcluded(int clipIndex, bool excluded) override;
    void doSetClipLoop(int clipIndex, const LoopRange &loop) override;
    void doReplaceCuts(CutList cuts, std::shared_ptr<const DetectionOutput> output) override;
    void doSetDetectionParams(const DetectionParams &params) override;
    void doApplyProposal(const CutList &cuts, std::shared_ptr<const DetectionOutput> output, const DetectionParams &params,
                         const SuggestedLabels &suggestions) override;
    void doSetProposal(const ProposalRecord &proposal) override;
    void doSetSuggestions(const SuggestedLabels &suggestions) override;
    void doSetDismissedSuggestions(const DismissedSuggestions &dismissed) override;
    ProposalRecord proposalAfter(const CutList &after, const QString &method) const override;
    bool doSetRejected(int frame, bool rejected) override;

    void setExtraModified(bool modified);
    void updateModified();
    void noteEdited(int index);

    TakeData mData;
    QUndoStack mUndoStack;
    Project *mProject = nullptr;  ///< the project holding the take, which announce() tells
    int mLastDragId = 0;
    int mLastUndoIndex = 0;  ///< the stack's index at the last indexChanged (noteEdited())
    bool mExtraModified = false;
    bool mLastModified = false;
};

} // namespace mocapcut
