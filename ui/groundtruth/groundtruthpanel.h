// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "analysis/evaluation.h"

#include <QPointer>
#include <QWidget>
#include <array>

QT_BEGIN_NAMESPACE
class QLabel;
class QTableWidget;
QT_END_NAMESPACE

namespace mocapcut {

class GroundTruthController;
class MotionDocument;

/**
 * Scores of the current take's cuts against its imported ground truth
 *: precision, recall, F1 and mean offset at the protocol's
 * tolerances, and the edits still needed to reach the truth from the current
 * cuts, from the detector's candidates and from an empty timeline.
 * Recomputed on every cut change (matching a few hundred cuts is cheap).
 */
class GroundTruthPanel : public QWidget {
    Q_OBJECT
public:
    explicit GroundTruthPanel(GroundTruthController *controller, QWidget *parent = nullptr);
    ~GroundTruthPanel() override;

    /** Scores of the current cuts at kEvaluationTolerances[i] (zero counts without truth). */
    const MatchCounts &counts(size_t toleranceIndex) const { return mCounts.at(toleranceIndex); }
    /** Edits at the headline tolerance (0.5 s) from the current cuts. */
    const EditCount &editsFromCuts() const { return mFromCuts; }
    /** Edits at 0.5 s from the detector's candidates alone. */
    const EditCount &editsFromCandidates() const { return mFromCandidates; }
    const EditCount &editsFromEmpty() const { return mFromEmpty; }
    /** False when there is no take or no truth for it. */
    bool hasScores() const { return mHasScores; }

public slots:
    /** Recomputes from the controller's current take and truth. */
    void refresh();

protected:
    void changeEvent(QEvent *event) override;

private:
    void watchDocument(MotionDocument *doc);
    void retranslateUi();
    void showScores();
    QString editText(const EditCount &e) const;

    GroundTruthController *mController;
    QPointer<MotionDocument> mDocument;
    QList<QMetaObject::Connection> mConnections;
    QLabel *mSource = nullptr;
    QTableWidget *mTable = nullptr;
    QLabel *mEdits = nullptr;
    std::array<MatchCounts, kEvaluationTolerances.size()> mCounts{};
    EditCount mFromCuts, mFromCandidates, mFromEmpty;
    bool mHasScores = false;
    bool mHasCandidates = false;
};

} // namespace mocapcut
