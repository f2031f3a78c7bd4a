// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/motiondocument.h"

#include <QPointer>
#include <QWidget>

QT_BEGIN_NAMESPACE
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;
QT_END_NAMESPACE

namespace mocapcut {

class LibraryProposer;

/**
 * Detection controls: method, the paper's jump parameter (a 0..1 slider that
 * re-detects live while it moves and leaves one undo entry per gesture: a drag, a
 * press on the groove until release, a wheel turn, a key held or tapped without pause),
 * the low-pass cutoff, "Re-detect" (keeps confirmed cuts) and "Accept all
 * candidates". All changes go through the document's requests.
 *
 * "Learned from this project" (the library method) is computed by the LibraryProposer in the
 * background: choosing it or pressing Re-detect asks the proposer; the slider does not apply
 * (the library learns its settings from the curated takes), the low-pass only changes the chart.
 */
class DetectionPanel : public QWidget {
    Q_OBJECT
public:
    explicit DetectionPanel(QWidget *parent = nullptr);
    void setDocument(MotionDocument *document);
    /** What the (disabled) controls show while no take is open: the settings a new take will get. */
    void setIdleParams(const DetectionParams &params);
    /** Where the library method's proposals come from (may be null: the method is not offered). */
    void setLibraryProposer(LibraryProposer *proposer);

    QSlider *paramSlider() const { return mParam; }

    /** A wheel turn or key presses without a pause longer than this make one undo entry. */
    static constexpr int kGesturePauseMs = 600;

signals:
    void statusMessage(const QString &message);

protected:
    void changeEvent(QEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void retranslateUi();
    /** Shows params in the controls without applying them. */
    void showParams(const DetectionParams &params);
    /** The slider's name and tooltip: the paper's jump parameter for the swing rule, a sensitivity otherwise. */
    void updateParamLabel();
    void syncFromDocument();
    void updateSummary();
    void applyParams(const DetectionParams &params, int mergeId);
    DetectionParams currentParams() const;
    void onSliderMoved(int value);
    void onSliderReleased();
    /** The slider gesture (drag, groove press, wheel turn, held key) ended: its undo entry is complete. */
    void finishGesture();
    void acceptAll();

    QPointer<MotionDocument> mDocument;
    QList<QMetaObject::Connection> mConnections;
    QLabel *mMethodLabel = nullptr;
    QComboBox *mMethod = nullptr;
    QLabel *mParamLabel = nullptr;
    QSlider *mParam = nullptr;
    QLabel *mParamValue = nullptr;
    QLabel *mCutoffLabel = nullptr;
    QDoubleSpinBox *mCutoff = nullptr;
    QPushButton *mRedetect = nullptr;
    QPushButton *mAcceptAll = nullptr;
    QLabel *mSummary = nullptr;
    QLabel *mProblem = nullptr;
    int mMergeId = -1;
    QTimer *mGestureEnd = nullptr;
    bool mSyncing = false;
    DetectionParams mIdleParams;
    QPointer<LibraryProposer> mProposer;
};

} // namespace mocapcut
