// SPDX-License-Identifier: GPL-3.0-or-later
#include "detectionpanel.h"

#include "analysis/detector.h"
#include "library/libraryproposer.h"
#include "icons.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>

namespace mocapcut {

DetectionPanel::DetectionPanel(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("detectionPanel"));
    auto *form = new QFormLayout;
    form->setContentsMargins(0, 0, 0, 0);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setLabelAlignment(Qt::AlignRight | Qt::AlignVCenter);

    mMethod = new QComboBox(this);
    mMethod->setObjectName(QStringLiteral("detectionMethod"));
    mMethodLabel = new QLabel(this);
    form->addRow(mMethodLabel, mMethod);

    auto *paramRow = new QHBoxLayout;
    mParam = new QSlider(Qt::Horizontal, this);
    mParam->setObjectName(QStringLiteral("detectionParam"));
    mParam->setRange(0, 100);
    mParam->setPageStep(5);
    mParamValue = new QLabel(this);
    mParamValue->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("0.00")) + 4);
    mParamValue->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    paramRow->addWidget(mParam, 1);
    paramRow->addWidget(mParamValue);
    mParamLabel = new QLabel(this);
    form->addRow(mParamLabel, paramRow);

    mCutoff = new QDoubleSpinBox(this);
    mCutoff->setObjectName(QStringLiteral("detectionCutoff"));
    mCutoff->setRange(0.05, 10.0);
    mCutoff->setDecimals(2);
    mCutoff->setSingleStep(0.05);
    mCutoff->setSuffix(QStringLiteral(" Hz"));
    mCutoff->setKeyboardTracking(false);
    mCutoffLabel = new QLabel(this);
    form->addRow(mCutoffLabel, mCutoff);

    mRedetect = new QPushButton(uiIcon("detect"), QString(), this);
    mRedetect->setObjectName(QStringLiteral("detectionRedetect"));
    mAcceptAll = new QPushButton(uiIcon("accept"), QString(), this);
    mAcceptAll->setObjectName(QStringLiteral("detectionAcceptAll"));
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(mRedetect);
    buttons->addWidget(mAcceptAll);

    mSummary = new QLabel(this);
    mSummary->setObjectName(QStringLiteral("detectionSummary"));
    mSummary->setWordWrap(true);
    // Room for two lines from the start: a narrow panel (1280×720) wraps the summary of a
    // proposed take ("… · 4 suggested labels"), and the dock, sized for one line, then squeezed
    // the method box and the low-pass field until their text was cut off.
    mSummary->setMinimumHeight(2 * mSummary->fontMetrics().lineSpacing());
    mSummary->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    mProblem = new QLabel(this);
    mProblem->setWordWrap(true);
    // At most three lines, the whole text in the tooltip: a long bone-map warning must not
    // push the panel's controls apart (and the saved layout then keep that height).
    mProblem->setMaximumHeight(3 * mProblem->fontMetrics().lineSpacing() + 2);
    mProblem->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    mProblem->setStyleSheet(QStringLiteral("color: #f2b13a;"));
    mProblem->hide();

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(8, 6, 8, 6);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(mSummary);
    layout->addWidget(mProblem);
    layout->addStretch(1);

    connect(mParam, &QSlider::valueChanged, this, &DetectionPanel::onSliderMoved);
    connect(mParam, &QSlider::sliderReleased, this, &DetectionPanel::onSliderReleased);
    mParam->installEventFilter(this);
    mGestureEnd = new QTimer(this);
    mGestureEnd->setSingleShot(true);
    mGestureEnd->setInterval(kGesturePauseMs);
    connect(mGestureEnd, &QTimer::timeout, this, &DetectionPanel::finishGesture);
    connect(mCutoff, &QDoubleSpinBox::valueChanged, this, [this] {
        if (!mSyncing)
            applyParams(currentParams(), -1);
    });
    connect(mMethod, &QComboBox::currentIndexChanged, this, [this] {
        if (mSyncing)
            return;
        if (mDocument && mProposer && mMethod->currentData().toString() == QLatin1String(kLibraryMethodId)) {
            // In the background; the combo shows the take's method until the proposal lands
            // (or the change-point detector, when the project has nothing to learn from).
            mProposer->propose(mDocument);
            syncFromDocument();
            return;
        }
        applyParams(currentParams(), -1);
    });
    connect(mRedetect, &QPushButton::clicked, this, [this] {
        if (!mDocument)
            return;
        if (mProposer && mDocument->detectionParams().method == QLatin1String(kLibraryMethodId)) {
            mProposer->propose(mDocument);
            return;
        }
        const EditResult r = mDocument->applyDetection();
        if (!r.message().isEmpty())
            emit statusMessage(r.message());
    });
    connect(mAcceptAll, &QPushButton::clicked, this, &DetectionPanel::acceptAll);

    retranslateUi();
    setDocument(nullptr);
}

void DetectionPanel::retranslateUi()
{
    mMethodLabel->setText(tr("&Method"));
    mMethodLabel->setBuddy(mMethod);
    mParamLabel->setBuddy(mParam);
    mCutoffLabel->setText(tr("&Low-pass"));
    mCutoffLabel->setBuddy(mCutoff);
    mCutoff->setToolTip(tr("Cutoff frequency of the zero-phase low-pass filter applied to Q"));
    mRedetect->setText(tr("&Re-detect"));
    mRedetect->setToolTip(tr("Run the detector again; confirmed cuts are kept"));
    mAcceptAll->setText(tr("&Accept All Cuts"));
    mAcceptAll->setToolTip(tr("Confirm every candidate cut"));
    {
        const QSignalBlocker block(mMethod);
        const QString current = mMethod->currentData().toString();
        mMethod->clear();
        for (const DetectionMethod &m : detectionMethods()) {
            if (m.learnsFromProject && !mProposer)
                continue;
            mMethod->addItem(m.displayName, m.id);
            if (!m.toolTip.isEmpty())
                mMethod->setItemData(mMethod->count() - 1, m.toolTip, Qt::ToolTipRole);
        }
        const int i = mMethod->findData(current);
        mMethod->setCurrentIndex(i >= 0 ? i : 0);
    }
    updateParamLabel();
    updateSummary();
}

void DetectionPanel::setLibraryProposer(LibraryProposer *proposer)
{
    mProposer = proposer;
    retranslateUi(); // offers the library method
    syncFromDocument();
}

void DetectionPanel::updateParamLabel()
{
    const std::optional<DetectionMethod> method = detectionMethod(mMethod->currentData().toString());
    if (!method)
        return; // the combo holds only registered methods; it is never empty
    mParamLabel->setText(method->paramLabel);
    mParam->setToolTip(method->paramToolTip);
}

void DetectionPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void DetectionPanel::setDocument(MotionDocument *document)
{
    for (const auto &c : std::as_const(mConnections))
        disconnect(c);
    mConnections.clear();
    finishGesture();
    mDocument = document;
    if (document) {
        mConnections << connect(document, &MotionDocument::detectionParamsChanged, this, &DetectionPanel::syncFromDocument);
        mConnections << connect(document, &MotionDocument::featuresChanged, this, &DetectionPanel::syncFromDocument);
        mConnections << connect(document, &MotionDocument::reset, this, &DetectionPanel::syncFromDocument);
        mConnections << connect(document, &MotionDocument::cutsChanged, this, &DetectionPanel::updateSummary);
        mConnections << connect(document, &MotionDocument::suggestionsChanged, this, &DetectionPanel::updateSummary);
    }
    syncFromDocument();
}

void DetectionPanel::syncFromDocument()
{
    const bool usable = mDocument && mDocument->features();
    for (QWidget *w : {static_cast<QWidget *>(mMethod), static_cast<QWidget *>(mParam),
                       static_cast<QWidget *>(mCutoff), static_cast<QWidget *>(mRedetect)})
        w->setEnabled(usable);
    mAcceptAll->setEnabled(mDocument != nullptr);
    if (mDocument) {
        showParams(mDocument->detectionParams());
        if (const std::optional<DetectionMethod> method = detectionMethod(mDocument->detectionParams().method); method && !method->usesParam)
            mParam->setEnabled(false);
        mProblem->setText(mDocument->featureMessage());
        mProblem->setToolTip(mDocument->featureMessage());
        mProblem->setVisible(!mDocument->featureMessage().isEmpty());
    } else {
        showParams(mIdleParams);
        mProblem->hide();
    }
    updateSummary();
}

void DetectionPanel::setIdleParams(const DetectionParams &params)
{
    mIdleParams = params;
    if (!mDocument)
        syncFromDocument();
}

void DetectionPanel::showParams(const DetectionParams &p)
{
    const QSignalBlocker b1(mMethod), b2(mCutoff), b3(mParam);
    mSyncing = true;
    const int i = mMethod->findData(p.method);
    if (i >= 0)
        mMethod->setCurrentIndex(i);
    updateParamLabel(); // the combo's signals are blocked here
    if (!mParam->isSliderDown())
        mParam->setValue(int(std::lround(p.param * 100)));
    mCutoff->setValue(p.cutoffHz);
    mSyncing = false;
    mParamValue->setText(QString::number(p.param, 'f', 2));
}

void DetectionPanel::updateSummary()
{
    if (!mDocument) {
        mSummary->setText(tr("No take open."));
        return;
    }
    int candidates = 0;
    for (const Cut &c : mDocument->cutList().cuts())
        candidates += c.isConfirmed() ? 0 : 1;
    const int confirmed = mDocument->cutCount() - candidates;
    QString summary = tr("%1 \u00b7 %2 \u00b7 %3", "candidates, confirmed, clips")
                          .arg(tr("%n candidate(s)", nullptr, candidates),
                               tr("%n confirmed", nullptr, confirmed),
                               tr("%n clip(s)", nullptr, mDocument->clipCount()));
    if (const int suggested = mDocument->pendingSuggestionCount(); suggested > 0)
        summary = tr("%1 \u00b7 %2", "the summary, then the number of suggested labels")
                      .arg(summary, tr("%n suggested label(s)", nullptr, suggested));
    mSummary->setText(summary);
    mAcceptAll->setEnabled(candidates > 0);
}

DetectionParams DetectionPanel::currentParams() const
{
    DetectionParams p = mDocument ? mDocument->detectionParams() : DetectionParams{};
    p.method = mMethod->currentData().toString();
    p.param = mParam->value() / 100.0;
    p.cutoffHz = mCutoff->value();
    return p;
}

void DetectionPanel::applyParams(const DetectionParams &params, int mergeId)
{
    if (!mDocument || params == mDocument->detectionParams())
        return;
    const EditResult r = mDocument->setDetectionParams(params, true, mergeId);
    if (!r.message().isEmpty())
        emit statusMessage(r.message());
    if (!r.ok())
        syncFromDocument(); // show the settings the document kept, not the refused ones
}

void DetectionPanel::onSliderMoved(int value)
{
    mParamValue->setText(QString::number(value / 100.0, 'f', 2));
    if (mSyncing || !mDocument)
        return;
    // Live re-detection; every step of one gesture merges into one undo entry.
    if (mMergeId < 0)
        mMergeId = mDocument->newDragId();
    if (!mParam->isSliderDown())
        mGestureEnd->start(); // wheel, keys, groove: the gesture ends at a pause (or on release)
    applyParams(currentParams(), mMergeId);
}

void DetectionPanel::onSliderReleased()
{
    finishGesture();
}

void DetectionPanel::finishGesture()
{
    if (mGestureEnd)
        mGestureEnd->stop();
    if (mDocument && mMergeId >= 0)
        mDocument->finishParamsChange(mMergeId);
    mMergeId = -1;
}

bool DetectionPanel::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == mParam) {
        switch (event->type()) {
        case QEvent::MouseButtonRelease:
            // A press on the groove pages while held; letting go ends that gesture.
            finishGesture();
            break;
        case QEvent::KeyRelease:
            // Tapping on stays one entry; the pause after the last release ends it.
            if (!static_cast<QKeyEvent *>(event)->isAutoRepeat() && mGestureEnd->isActive())
                mGestureEnd->start();
            break;
        case QEvent::FocusOut:
            finishGesture();
            break;
        default:
            break;
        }
    }
    return QWidget::eventFilter(watched, event);
}

void DetectionPanel::acceptAll()
{
    if (!mDocument)
        return;
    QList<int> frames;
    for (const Cut &c : mDocument->cutList().cuts())
        if (!c.isConfirmed())
            frames << c.frame;
    if (frames.isEmpty())
        return;
    const EditResult r = mDocument->confirmCuts(frames);
    if (!r.ok())
        emit statusMessage(r.reason);
}

} // namespace mocapcut
