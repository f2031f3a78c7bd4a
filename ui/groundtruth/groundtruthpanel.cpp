// SPDX-License-Identifier: GPL-3.0-or-later
#include "groundtruthpanel.h"

#include "document/motiondocument.h"
#include "groundtruthcontroller.h"

#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace mocapcut {

namespace {
constexpr size_t kHeadline = 1; // +-0.5 s, the tolerance of the paper's Table 1
constexpr int kColumns = 5;
} // namespace

GroundTruthPanel::GroundTruthPanel(GroundTruthController *controller, QWidget *parent)
    : QWidget(parent)
    , mController(controller)
{
    setObjectName(QStringLiteral("groundTruthPanel"));
    auto *layout = new QVBoxLayout(this);
    mSource = new QLabel(this);
    mSource->setWordWrap(true);
    mSource->setTextInteractionFlags(Qt::TextSelectableByMouse);
    mTable = new QTableWidget(int(kEvaluationTolerances.size()), kColumns, this);
    mTable->setObjectName(QStringLiteral("groundTruthScores"));
    mTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    mTable->setSelectionMode(QAbstractItemView::NoSelection);
    mTable->setFocusPolicy(Qt::NoFocus);
    // Headers are never cut ("Mean offset" was, in English); all three tolerance rows always show.
    mTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    mTable->horizontalHeader()->setStretchLastSection(true);
    mTable->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    mTable->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    mTable->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    mTable->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    for (int r = 0; r < mTable->rowCount(); ++r)
        for (int c = 0; c < kColumns; ++c) {
            auto *item = new QTableWidgetItem;
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            mTable->setItem(r, c, item);
        }
    mTable->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    mTable->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    mEdits = new QLabel(this);
    mEdits->setWordWrap(true);
    mEdits->setObjectName(QStringLiteral("groundTruthEdits"));
    layout->addWidget(mSource);
    layout->addWidget(mTable);
    layout->addWidget(mEdits);
    layout->addStretch(1);
    connect(controller, &GroundTruthController::truthChanged, this, &GroundTruthPanel::refresh);
    retranslateUi();
    refresh();
}

GroundTruthPanel::~GroundTruthPanel() = default;

void GroundTruthPanel::watchDocument(MotionDocument *doc)
{
    if (mDocument == doc)
        return;
    for (const auto &c : std::as_const(mConnections))
        disconnect(c);
    mConnections.clear();
    mDocument = doc;
    if (doc) {
        mConnections << connect(doc, &MotionDocument::cutsChanged, this, &GroundTruthPanel::refresh);
        mConnections << connect(doc, &MotionDocument::detectionOutputChanged, this, &GroundTruthPanel::refresh);
        mConnections << connect(doc, &MotionDocument::reset, this, &GroundTruthPanel::refresh);
    }
}

void GroundTruthPanel::refresh()
{
    MotionDocument *doc = mController->currentDocument();
    watchDocument(doc);
    const GroundTruth *truth = mController->currentTruth();
    mHasScores = doc && truth;
    mCounts.fill(MatchCounts{});
    mFromCuts = mFromCandidates = mFromEmpty = EditCount{};
    mHasCandidates = false;
    if (mHasScores) {
        std::vector<int> cuts;
        cuts.reserve(size_t(doc->cutCount()));
        for (const Cut &c : doc->cutList().cuts())
            cuts.push_back(c.frame);
        for (size_t i = 0; i < kEvaluationTolerances.size(); ++i) {
            const MatchResult r = matchCuts(*truth, cuts, kEvaluationTolerances[i]);
            mCounts[i] = r.counts;
            if (i == kHeadline) {
                mFromCuts = r.editsFromCandidates(kDefaultDragToleranceSeconds);
                mFromEmpty = r.editsFromEmpty();
            }
        }
        if (const auto &det = doc->detection()) {
            std::vector<int> candidates;
            candidates.reserve(det->candidates.size());
            for (const Candidate &c : det->candidates)
                candidates.push_back(c.frame);
            mFromCandidates = matchCuts(*truth, std::move(candidates), kEvaluationTolerances[kHeadline])
                                  .editsFromCandidates(kDefaultDragToleranceSeconds);
            mHasCandidates = true;
        }
    }
    showScores();
}

QString GroundTruthPanel::editText(const EditCount &e) const
{
    // Verbs, not counted nouns: "1 inserts" would need a plural per number.
    return tr("%1 (delete %2, insert %3, drag %4)").arg(e.total()).arg(e.deletes).arg(e.inserts).arg(e.drags);
}

void GroundTruthPanel::showScores()
{
    if (!mController->currentDocument())
        mSource->setText(tr("No take."));
    else if (!mHasScores)
        mSource->setText(tr("No ground truth for this take. Use File \u25b8 Import Ground Truth\u2026"));
    else
        mSource->setText(tr("%1: %n true cut(s)", nullptr, mCounts[0].truth)
                             .arg(QFileInfo(mController->currentPath()).fileName()));
    mSource->setToolTip(QDir::toNativeSeparators(mController->currentPath()));
    mTable->setVisible(mHasScores);
    mEdits->setVisible(mHasScores);
    for (int r = 0; r < mTable->rowCount(); ++r) {
        const MatchCounts &c = mCounts[size_t(r)];
        mTable->item(r, 0)->setText(QString::number(c.precision(), 'f', 3));
        mTable->item(r, 1)->setText(QString::number(c.recall(), 'f', 3));
        mTable->item(r, 2)->setText(QString::number(c.f1(), 'f', 3));
        mTable->item(r, 3)->setText(c.meanAbsOffsetSeconds() < 0
                                        ? tr("\u2013")
                                        : tr("%1 s").arg(c.meanAbsOffsetSeconds(), 0, 'f', 3));
        mTable->item(r, 4)->setText(tr("%1 / %2 / %3").arg(c.matched).arg(c.detected).arg(c.truth));
    }
    if (mHasScores) {
        QString text = tr("Edits to reach the truth (\u00b1%1 s):").arg(kEvaluationTolerances[kHeadline]);
        text += QLatin1Char('\n') + tr("from the current cuts: %1").arg(editText(mFromCuts));
        if (mHasCandidates)
            text += QLatin1Char('\n') + tr("from the detector's candidates: %1").arg(editText(mFromCandidates));
        text += QLatin1Char('\n') + tr("from an empty timeline: %1").arg(editText(mFromEmpty));
        mEdits->setText(text);
    }
}

void GroundTruthPanel::retranslateUi()
{
    mTable->setHorizontalHeaderLabels({tr("Precision"), tr("Recall"), tr("F1"), tr("Mean\noffset"),
                                       tr("Matched /\ncuts / true")}); // two lines: fits the dock in English
    QStringList rows;
    for (const double tol : kEvaluationTolerances)
        rows << tr("\u00b1%1 s").arg(tol);
    mTable->setVerticalHeaderLabels(rows);
    showScores();
}

void GroundTruthPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace mocapcut
