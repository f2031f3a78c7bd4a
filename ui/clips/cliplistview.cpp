// SPDX-License-Identifier: GPL-3.0-or-later
#include "cliplistview.h"

#include "cliptablemodel.h"
#include "labeldelegate.h"

#include <QEvent>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QScrollBar>
#include <QStyle>
#include <QTimer>

#include <algorithm>

namespace mocapcut {

ClipListView::ClipListView(QWidget *parent)
    : QTableView(parent)
    , mModel(new ClipTableModel(this))
    , mLabelDelegate(new LabelDelegate(this))
{
    setObjectName(QStringLiteral("clipList"));
    setModel(mModel);
    setItemDelegateForColumn(ClipTableModel::LabelColumn, mLabelDelegate);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed
                    | QAbstractItemView::SelectedClicked);
    setAlternatingRowColors(true);
    setShowGrid(false);
    setWordWrap(false);
    setCornerButtonEnabled(false);
    verticalHeader()->setVisible(false);
    verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 8);
    QHeaderView *h = horizontalHeader();
    h->setHighlightSections(false);
    h->setStretchLastSection(false);
    h->setSectionResizeMode(QHeaderView::ResizeToContents);
    // Not Stretch: a stretched column gets only what the others leave, and a narrow panel then
    // shows "ToeTouc…"; the label column is fitted to its labels instead (fitLabelColumn).
    h->setSectionResizeMode(ClipTableModel::LabelColumn, QHeaderView::Interactive);
    h->setMinimumSectionSize(36);
    connect(mModel, &QAbstractItemModel::modelReset, this, &ClipListView::scheduleFitLabelColumn);
    connect(mModel, &QAbstractItemModel::rowsInserted, this, &ClipListView::scheduleFitLabelColumn);
    connect(mModel, &QAbstractItemModel::dataChanged, this, &ClipListView::scheduleFitLabelColumn);
    connect(this, &QAbstractItemView::doubleClicked, this, &ClipListView::onDoubleClicked);
    connect(selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex &current, const QModelIndex &) { onCurrentRowChanged(current); });
    connect(mModel, &ClipTableModel::editRefused, this, &ClipListView::statusMessage);
}

ClipListView::~ClipListView() = default;

void ClipListView::resizeEvent(QResizeEvent *event)
{
    QTableView::resizeEvent(event);
    fitLabelColumn();
}

void ClipListView::scheduleFitLabelColumn()
{
    // Once per event-loop turn: a re-detection changes hundreds of rows in one go.
    if (mFitPending)
        return;
    mFitPending = true;
    QTimer::singleShot(0, this, [this] {
        mFitPending = false;
        fitLabelColumn();
    });
}

void ClipListView::fitLabelColumn()
{
    QHeaderView *h = horizontalHeader();
    int others = 0;
    for (int c = 0; c < h->count(); ++c)
        if (c != ClipTableModel::LabelColumn && !h->isSectionHidden(c))
            others += h->sectionSize(c);
    const int wanted = std::max(sizeHintForColumn(ClipTableModel::LabelColumn), h->sectionSizeHint(ClipTableModel::LabelColumn));
    h->resizeSection(ClipTableModel::LabelColumn, std::max(wanted, viewport()->width() - others));
}

QSize ClipListView::sizeHint() const
{
    const QHeaderView *h = horizontalHeader();
    const QFontMetrics fm(font());
    // A cell's text plus the delegate's margins, as ResizeToContents measures it.
    const int margins = 2 * (style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, this) + 1) + fm.averageCharWidth();
    auto sample = [&](const QString &text) { return fm.horizontalAdvance(text) + margins; };
    int width = 0;
    for (int c = 0; c < h->count(); ++c) {
        if (h->isSectionHidden(c))
            continue;
        int column = std::max(h->sectionSizeHint(c), sizeHintForColumn(c));
        switch (c) {
        case ClipTableModel::LabelColumn: column = std::max(column, sample(QStringLiteral("ToeTouch"))); break;
        case ClipTableModel::StartColumn:
        case ClipTableModel::EndColumn: column = std::max(column, sample(QStringLiteral("000000"))); break;
        case ClipTableModel::DurationColumn: column = std::max(column, sample(QStringLiteral("000.00"))); break;
        case ClipTableModel::LoopColumn: {
            // Room for a loop range with its icon, which Make Loop adds later.
            const int icon = style()->pixelMetric(QStyle::PM_SmallIconSize, nullptr, this) + 4;
            column = std::max(column, sample(QStringLiteral("0000\u20130000 \u00d79")) + icon);
            break;
        }
        default: column = std::max(column, h->sectionSize(c)); break;
        }
        width += column;
    }
    width += verticalScrollBar()->sizeHint().width() + 2 * frameWidth();
    return {width, QTableView::sizeHint().height()};
}

void ClipListView::setDocument(MotionDocument *document)
{
    mModel->setDocument(document);
}

int ClipListView::currentClip() const
{
    const QModelIndex i = selectionModel()->currentIndex();
    return i.isValid() ? i.row() : -1;
}

void ClipListView::setCurrentClip(int index)
{
    if (index == currentClip())
        return;
    mSyncing = true;
    if (index < 0 || index >= mModel->rowCount()) {
        selectionModel()->clearSelection();
        selectionModel()->setCurrentIndex(QModelIndex(), QItemSelectionModel::Clear);
    } else {
        const QModelIndex i = mModel->index(index, ClipTableModel::IndexColumn);
        selectionModel()->setCurrentIndex(i, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
        scrollTo(i);
    }
    mSyncing = false;
}

void ClipListView::onCurrentRowChanged(const QModelIndex &current)
{
    if (!mSyncing)
        emit clipSelected(current.isValid() ? current.row() : -1);
}

void ClipListView::onDoubleClicked(const QModelIndex &index)
{
    if (index.isValid() && !(mModel->flags(index) & Qt::ItemIsEditable)
        && index.column() != ClipTableModel::ExcludeColumn)
        emit playRequested(index.row());
}

void ClipListView::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        mModel->headerDataChanged(Qt::Horizontal, 0, ClipTableModel::ColumnCount - 1);
    QTableView::changeEvent(event);
}

} // namespace mocapcut
