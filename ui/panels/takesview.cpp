// SPDX-License-Identifier: GPL-3.0-or-later
#include "takesview.h"

#include "takefilterproxy.h"
#include "takelistmodel.h"

#include <QDate>
#include <QEvent>
#include <QLocale>
#include <QTime>
#include <QHeaderView>
#include <QScrollBar>
#include <algorithm>

namespace mocapcut {

TakesView::TakesView(QWidget *parent)
    : QTreeView(parent)
    , mModel(new TakeListModel(this))
    , mProxy(new TakeFilterProxy(mModel, this))
{
    setObjectName(QStringLiteral("takesView"));
    setModel(mProxy);
    setRootIsDecorated(false);
    setUniformRowHeights(true);
    setAlternatingRowColors(true);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    // Unsorted (project order) until the user clicks a header.
    header()->setSortIndicator(-1, Qt::AscendingOrder);
    setSortingEnabled(true);
    // Sized from the header texts and a typical value (fitColumns): sizing to contents would measure
    // thousands of rows on every change. The last column takes what is left; a narrow dock
    // scrolls sideways rather than squeezing the names.
    header()->setSectionResizeMode(QHeaderView::Interactive);
    header()->setStretchLastSection(true);
    header()->setMinimumSectionSize(24);
    fitColumns(false);
    // The sort arrow takes room beside the title of the sorted column only: that column grows
    // when it is sorted by, instead of every column keeping room for an arrow it may never show.
    connect(header(), &QHeaderView::sortIndicatorChanged, this, [this] { fitColumns(true); });
    connect(selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex &current) {
                if (mSyncing || !current.isValid())
                    return;
                mCurrent = mModel->document(mProxy->mapToSource(current).row());
                emit currentTakeChanged(mCurrent);
            });
}

void TakesView::fitColumns(bool growOnly)
{
    const QFontMetrics fm(font());
    auto fit = [&](int column, const QString &sample) {
        const QString title = mModel->headerData(column, Qt::Horizontal).toString();
        const int arrow = column == header()->sortIndicatorSection() ? fm.height() : 0; // beside the sorted column's title
        const int wanted = std::max(fm.horizontalAdvance(sample), fm.horizontalAdvance(title) + arrow) + 2 * fm.averageCharWidth();
        header()->resizeSection(column, growOnly ? std::max(wanted, header()->sectionSize(column)) : wanted);
    };
    fit(TakeListModel::NameColumn, QStringLiteral("take-00000 *"));
    fit(TakeListModel::FramesColumn, QStringLiteral("00000"));
    fit(TakeListModel::ClipsColumn, QStringLiteral("00"));
    fit(TakeListModel::StateColumn, TakeFilter::stateName(TakeFilter::State::Uncurated));
    fit(TakeListModel::ConfidenceColumn, QStringLiteral("100 %"));
    // The last column stretches, so it is not resized; the dock asks for room for a date in it
    // (today's edits show the time, older ones the date: the longer of the two in this locale).
    const QLocale locale;
    const QString date = locale.toString(QDate(2026, 12, 28), QLocale::ShortFormat);
    const QString time = locale.toString(QTime(23, 59), QLocale::ShortFormat);
    mEditedWidth = std::max(fm.horizontalAdvance(date), fm.horizontalAdvance(time)) + 2 * fm.averageCharWidth();
}

QSize TakesView::sizeHint() const
{
    // The last column stretches: count it at its own width, not at what it stretched to.
    const int last = header()->count() - 1;
    int width = 0;
    for (int c = 0; c < last; ++c)
        width += header()->isSectionHidden(c) ? 0 : header()->sectionSize(c);
    width += std::max(header()->sectionSizeHint(last), last == TakeListModel::EditedColumn ? mEditedWidth : 0);
    return {width + verticalScrollBar()->sizeHint().width() + 2 * frameWidth(), QTreeView::sizeHint().height()};
}

void TakesView::setProject(Project *project)
{
    mModel->setProject(project);
}

void TakesView::setFilterText(const QString &text)
{
    // Filtering may hide the current take; it stays current in the editor and is selected
    // again when the filter shows it.
    mSyncing = true;
    mProxy->setFilterText(text);
    mSyncing = false;
    setCurrentDocument(mCurrent);
}

MotionDocument *TakesView::nextTakeToReview() const
{
    std::vector<int> shown;
    shown.reserve(static_cast<size_t>(mProxy->rowCount()));
    for (int r = 0; r < mProxy->rowCount(); ++r)
        shown.push_back(mProxy->mapToSource(mProxy->index(r, 0)).row());
    const int current = mModel->project() && mCurrent ? mModel->project()->indexOf(mCurrent) : -1;
    const int next = mocapcut::nextTakeToReview([this](int row) -> const TakeSummary & { return mModel->summary(row); }, shown, current);
    return next >= 0 ? mModel->document(next) : nullptr;
}

void TakesView::setCurrentDocument(MotionDocument *doc)
{
    mCurrent = doc;
    const int row = mModel->project() && doc ? mModel->project()->indexOf(doc) : -1;
    const QModelIndex shown = row >= 0 ? mProxy->mapFromSource(mModel->index(row, 0)) : QModelIndex();
    mSyncing = true;
    if (shown.isValid()) {
        selectionModel()->setCurrentIndex(shown, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
        scrollTo(shown);
    } else {
        selectionModel()->clear();
    }
    mSyncing = false;
}

void TakesView::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        mModel->headerDataChanged(Qt::Horizontal, 0, TakeListModel::ColumnCount - 1);
        // The titles of the other language may be wider ("Clips" is "运动片段"); a column the
        // user widened stays as wide.
        fitColumns(true);
    }
    QTreeView::changeEvent(event);
}

} // namespace mocapcut
