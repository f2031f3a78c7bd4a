#include "makeloopdialog.h"

#include "document/motiondocument.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace mocapcut {

MakeLoopDialog::MakeLoopDialog(const MotionDocument &document, int clipIndex, QWidget *parent)
    : QDialog(parent), mDocument(document), mClip(clipIndex), mSummary(new QLabel(this)), mCycles(new QSpinBox(this)),
      mButtons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this))
{
    setObjectName(QStringLiteral("makeLoopDialog"));
    const Clip clip = document.clip(clipIndex);
    setWindowTitle(tr("Make Loop"));
    auto *layout = new QVBoxLayout(this);
    auto *intro = new QLabel(tr("Clip %1 (frames %2-%3%4): the whole cycles whose last frame flows best into the first. "
                                "The chart shows the range and the player loops it.")
                                 .arg(clipIndex + 1)
                                 .arg(clip.first)
                                 .arg(clip.last)
                                 .arg(clip.label.isEmpty() ? QString() : tr(", %1").arg(clip.label)),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    auto *form = new QFormLayout;
    mCycles->setObjectName(QStringLiteral("loopCycles"));
    mCycles->setRange(0, LoopOptions().maxCycles);
    mCycles->setSpecialValueText(tr("Automatic"));
    mCycles->setToolTip(tr("Whole cycles in the loop; Automatic takes the longest loop whose seam is nearly the smoothest"));
    form->addRow(tr("&Cycles:"), mCycles);
    layout->addLayout(form);
    mSummary->setObjectName(QStringLiteral("loopSummary"));
    mSummary->setWordWrap(true);
    mSummary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(mSummary);
    mButtons->button(QDialogButtonBox::Ok)->setText(tr("&Make Loop"));
    layout->addWidget(mButtons);
    connect(mButtons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(mButtons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(mCycles, &QSpinBox::valueChanged, this, &MakeLoopDialog::propose);
    setMinimumWidth(420);
    // The proposal is computed here (a 10-s clip takes milliseconds); previewChanged() is
    // first emitted when the dialog shows, once the caller has connected to it.
    propose();
}

LoopRange MakeLoopDialog::range() const
{
    return mProposal.found ? LoopRange{mProposal.first, mProposal.last, mProposal.cycles} : LoopRange{};
}

void MakeLoopDialog::showEvent(QShowEvent *event)
{
    QDialog::showEvent(event);
    emit previewChanged(mProposal.found ? mProposal.first : -1, mProposal.found ? mProposal.last : -1);
}

void MakeLoopDialog::propose()
{
    const Clip clip = mDocument.clip(mClip);
    LoopOptions options;
    options.cycles = mCycles->value();
    if (!mDocument.features()) {
        mProposal = LoopProposal();
        mProposal.reason = mDocument.featureMessage();
    } else {
        mProposal = findLoop(mDocument.take(), *mDocument.features(), clip.first, clip.last, options);
    }
    mButtons->button(QDialogButtonBox::Ok)->setEnabled(mProposal.found);
    if (!mProposal.found) {
        mSummary->setText(mProposal.reason);
    } else {
        const double seconds = mProposal.frameCount() * mDocument.take().motion.frameTime();
        mSummary->setText(tr("Loop: frames %1-%2 (%3 s, %n cycle(s)).", nullptr, mProposal.cycles)
                              .arg(mProposal.first)
                              .arg(mProposal.last)
                              .arg(seconds, 0, 'f', 2)
                          + QLatin1Char('\n')
                          + tr("Seam jump: %1x the clip's median frame-to-frame change (the clip as cut: %2x).")
                                .arg(mProposal.seamRatio(), 0, 'f', 1)
                                .arg(mProposal.naiveSeamRatio(), 0, 'f', 1));
    }
    if (isVisible())
        emit previewChanged(mProposal.found ? mProposal.first : -1, mProposal.found ? mProposal.last : -1);
}

} // namespace mocapcut
