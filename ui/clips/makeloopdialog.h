// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "analysis/loopfinder.h"
#include "model/clip.h"

#include <QDialog>

class QLabel;
class QSpinBox;
class QDialogButtonBox;
class QTableWidget;

namespace mocapcut {

class MotionDocument;

/**
 * "Make Loop…": proposes the loop of one clip (findLoop()) and lets the user change the
 * number of cycles, with a table of the best loop of every cycle count tried (its length
 * and seam) to compare them; choosing a row chooses its count. Every proposal is announced through previewChanged() so the window
 * can show it on the chart and play it as a loop in the 3D view while the dialog is open;
 * accepting it is the caller's undoable edit (MotionDocument::setClipLoop()).
 */
class MakeLoopDialog : public QDialog {
    Q_OBJECT
public:
    MakeLoopDialog(const MotionDocument &document, int clipIndex, QWidget *parent = nullptr);

    /** The proposed loop (unset when the clip has none to propose). */
    LoopRange range() const;
    const LoopProposal &proposal() const { return mProposal; }

signals:
    /** A new proposal, frames [first, last] of the take; (-1, -1) when there is none. */
    void previewChanged(int first, int last);

protected:
    void showEvent(QShowEvent *event) override;

private:
    void propose();
    /** The table: the best loop per cycle count of the automatic search. */
    void fillCandidates();
    /** Selects the table row of the current proposal's cycle count (no signal loop). */
    void selectCandidateRow();

    const MotionDocument &mDocument;
    int mClip;
    LoopProposal mProposal;
    QLabel *mSummary;
    QSpinBox *mCycles;
    QTableWidget *mCandidates;
    QDialogButtonBox *mButtons;
};

} // namespace mocapcut
