// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/clip.h"
#include "model/cut.h"
#include "model/cutlist.h"
#include "model/detectionparams.h"
#include "model/featuresignal.h"
#include "model/proposalrecord.h"
#include "model/suggestedlabel.h"

#include <QString>
#include <memory>

namespace mocapcut {

struct BoneMapState;

/**
 * The take an undo command edits, as the commands see it: what they read to remember the
 * state before them, and the mutators that change the take and emit its signals (in the order
 * the document's signal contract gives). MotionDocument implements it, privately: only its
 * request methods hand a command its take, so nothing else reaches the mutators, and the
 * commands know nothing of the document that creates them.
 */
class EditableTake {
public:
    // --- reading ---------------------------------------------------------------
    virtual const CutList &cutList() const = 0;
    virtual double frameTime() const = 0;
    virtual const std::shared_ptr<const DetectionOutput> &detection() const = 0;
    virtual const DetectionParams &detectionParams() const = 0;
    virtual const SuggestedLabels &suggestions() const = 0;
    virtual const DismissedSuggestions &dismissedSuggestions() const = 0;
    virtual const ProposalRecord &proposal() const = 0;
    /** The cut list detection with params would give for output (see MotionDocument). */
    virtual CutList cutListWithCandidates(const DetectionOutput &output, const DetectionParams &params) const = 0;
    CutList cutListWithCandidates(const DetectionOutput &output) const { return cutListWithCandidates(output, detectionParams()); }
    /**
     * The record of a detection with method that leaves `after` on the take: its candidates when
     * method is a detector of its own; the current record for "library", whose proposals come
     * through applyProposal() (runDetection() only redraws its chart from the cuts there are).
     */
    virtual ProposalRecord proposalAfter(const CutList &after, const QString &method) const = 0;
    const Cut &cut(int index) const { return cutList().cut(index); }
    Clip clip(int index) const { return cutList().clip(index); }
    int clipAt(int frame) const { return cutList().clipAt(frame); }
    int indexOfCut(int frame) const { return cutList().indexOf(frame); }

    // --- changing: each emits the signals of its change ----------------------
    virtual void doSetBoneMap(const BoneMapState &state) = 0;
    virtual int doInsertCut(const Cut &cut) = 0;
    /** merged: the attributes the merged clip gets instead of CutList::remove()'s rule (undo of an insert). */
    virtual CutList::Removed doRemoveCut(int index, const ClipAttributes *merged = nullptr) = 0;
    virtual int doRestoreCut(const CutList::Removed &removed) = 0;
    virtual void doMoveCut(int index, int toFrame) = 0;
    virtual void doSetCutState(int index, CutState state) = 0;
    virtual void doSetClipLabel(int clipIndex, const QString &label) = 0;
    virtual void doSetClipExcluded(int clipIndex, bool excluded) = 0;
    virtual void doSetClipLoop(int clipIndex, const LoopRange &loop) = 0;
    virtual void doReplaceCuts(CutList cuts, std::shared_ptr<const DetectionOutput> output) = 0;
    virtual void doSetDetectionParams(const DetectionParams &params) = 0;
    virtual void doApplyProposal(const CutList &cuts, std::shared_ptr<const DetectionOutput> output, const DetectionParams &params,
                                 const SuggestedLabels &suggestions) = 0;
    virtual void doSetProposal(const ProposalRecord &proposal) = 0;
    virtual void doSetSuggestions(const SuggestedLabels &suggestions) = 0;
    virtual void doSetDismissedSuggestions(const DismissedSuggestions &dismissed) = 0;
    /** Adds or removes a rejected frame; returns whether anything changed. */
    virtual bool doSetRejected(int frame, bool rejected) = 0;

protected:
    ~EditableTake() = default;
};

} // namespace mocapcut
