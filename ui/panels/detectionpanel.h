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
QT_END_NAMESPACE

namespace mocapcut {

/**
 * Detection controls: method, the paper's jump parameter (a 0..1 slider that
 * re-detects live while it moves and leaves one undo entry when released),
 * the low-pass cutoff, "Re-detect" (keeps confirmed cuts) and "Accept all
 * candidates". All changes go through the document's requests.
 */
class DetectionPanel : public QWidget {
    Q_OBJECT
public:
    explicit DetectionPanel(QWidget *parent = nullptr);
    void setDocument(MotionDocument *document);
    /** What the (disabled) controls show while no take is open: the settings a new take will get. */
    void setIdleParams(const DetectionParams &params);

    QSlider *paramSlider() const { return mParam; }

signals:
    void statusMessage(const QString &message);

protected:
    void changeEvent(QEvent *event) override;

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
    bool mSyncing = false;
    DetectionParams mIdleParams;
};

} // namespace mocapcut
