// SPDX-License-Identifier: GPL-3.0-or-later
#include "makeloopdialog.h"

#include "document/motiondocument.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <map>

namespace mocapcut {

MakeLoopDialog::MakeLoopDialog(const MotionDocument &document, int clipIndex, QWidget *parent)
    : QDialog(parent), mDocument(document), mClip(clipIndex), mSummary(new QLabel(this)), mCycles(new QSpinBox(this)),
      mCandidates(new QTableWidget(this)), mButtons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this))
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
    mCandidates->setObjectName(QStringLiteral("loopCandidates"));
    mCandidates->setColumnCount(3);
    mCandidates->setHorizontalHeaderLabels({tr("Cycles"), tr("Length (s)"), tr("Seam cost")});
    mCandidates->horizontalHeaderItem(2)->setToolTip(
        tr("What the search minimises: how the motion over a short window either side of the seam differs, "
           "in the clip's median frame-to-frame steps (lower is smoother). Automatic takes the longest loop "
           "within one step of the smoothest."));
    mCandidates->verticalHeader()->hide();
    mCandidates->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    mCandidates->setEditTriggers(QAbstractItemView::NoEditTriggers);
    mCandidates->setSelectionBehavior(QAbstractItemView::SelectRows);
    mCandidates->setSelectionMode(QAbstractItemView::SingleSelection);
    // As tall as its rows (a handful of cycle counts), not a fixed block of empty space.
    mCandidates->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    mCandidates->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Maximum);
    layout->addWidget(mCandidates);
    connect(mCandidates, &QTableWidget::itemSelectionChanged, this, [this] {
        const QList<QTableWidgetItem *> items = mCandidates->selectedItems();
        if (!items.isEmpty())
            mCycles->setValue(items.front()->data(Qt::UserRole).toInt());
    });
    mButtons->button(QDialogButtonBox::Ok)->setText(tr("&Make Loop"));
    layout->addWidget(mButtons);
    connect(mButtons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(mButtons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(mCycles, &QSpinBox::valueChanged, this, &MakeLoopDialog::propose);
    setMinimumWidth(420);
    // The proposal is computed here (a 10-s clip takes milliseconds); previewChanged() is
    // first emitted when the dialog shows, once the caller has connected to it.
    propose();
    fillCandidates();
    selectCandidateRow();
}

void MakeLoopDialog::fillCandidates()
{
    // The automatic search tries every cycle count; a fixed count reports only its own.
    LoopProposal automatic = mProposal;
    if (mCycles->value() != 0 && mDocument.features()) {
        const Clip clip = mDocument.clip(mClip);
        automatic = findLoop(mDocument.take(), *mDocument.features(), clip.first, clip.last, LoopOptions());
    }
    std::map<int, LoopCandidate> best; // per cycle count, over the candidate periods
    for (const LoopCandidate &c : automatic.candidates) {
        auto it = best.find(c.cycles);
        if (it == best.end() || c.seamMetric < it->second.seamMetric)
            best[c.cycles] = c;
    }
    mCandidates->setRowCount(static_cast<int>(best.size()));
    mCandidates->setVisible(automatic.found && !best.empty());
    const double frameTime = mDocument.take().motion.frameTime();
    const double unit = automatic.medianMetricStep;
    int row = 0;
    for (const auto &[cycles, c] : best) {
        const QString seam = unit > 0 ? QString::number(c.seamMetric / unit, 'f', 1) : QString::number(c.seamMetric, 'g', 3);
        const QStringList cells{QString::number(cycles), QString::number(c.frameCount() * frameTime, 'f', 2), seam};
        for (int col = 0; col < cells.size(); ++col) {
            auto *item = new QTableWidgetItem(cells.at(col));
            item->setData(Qt::UserRole, cycles);
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            mCandidates->setItem(row, col, item);
        }
        ++row;
    }
}

void MakeLoopDialog::selectCandidateRow()
{
    const QSignalBlocker block(mCandidates);
    mCandidates->clearSelection();
    for (int row = 0; row < mCandidates->rowCount(); ++row)
        if (mProposal.found && mCandidates->item(row, 0)->data(Qt::UserRole).toInt() == mProposal.cycles) {
            mCandidates->selectRow(row);
            mCandidates->scrollToItem(mCandidates->item(row, 0));
        }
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
    selectCandidateRow();
    if (isVisible())
        emit previewChanged(mProposal.found ? mProposal.first : -1, mProposal.found ? mProposal.last : -1);
}

} // namespace mocapcut
