// SPDX-License-Identifier: GPL-3.0-or-later
#include "takefilterproxy.h"

#include "takelistmodel.h"

namespace mocapcut {

TakeFilterProxy::TakeFilterProxy(TakeListModel *source, QObject *parent)
    : QSortFilterProxyModel(parent)
    , mSource(source)
{
    setSourceModel(source);
    // A take's state or clips change while it is edited: keep it where the filter and sort say.
    setDynamicSortFilter(true);
}

void TakeFilterProxy::setFilterText(const QString &text)
{
    if (text == mText)
        return;
    mText = text;
    // Qt 6.4 has no beginFilterChange(); invalidateFilter() re-runs filterAcceptsRow() on every row.
    mFilter = TakeFilter(text);
    invalidateFilter();
}

bool TakeFilterProxy::filterAcceptsRow(int sourceRow, const QModelIndex &sourceParent) const
{
    return !sourceParent.isValid() && (mFilter.isEmpty() || mFilter.matches(mSource->summary(sourceRow)));
}

bool TakeFilterProxy::lessThan(const QModelIndex &left, const QModelIndex &right) const
{
    const TakeSummary &a = mSource->summary(left.row());
    const TakeSummary &b = mSource->summary(right.row());
    int c = 0;
    switch (left.column()) {
    case TakeListModel::NameColumn: c = QString::localeAwareCompare(a.name, b.name); break;
    case TakeListModel::FramesColumn: c = a.frames - b.frames; break;
    case TakeListModel::ClipsColumn: c = a.clips - b.clips; break;
    case TakeListModel::StateColumn: c = TakeListModel::stateRank(a) - TakeListModel::stateRank(b); break;
    case TakeListModel::ConfidenceColumn: {
        const double ca = TakeListModel::shownConfidence(a), cb = TakeListModel::shownConfidence(b);
        c = ca < cb ? -1 : ca > cb ? 1 : 0;
        break;
    }
    case TakeListModel::EditedColumn: c = a.editedMs < b.editedMs ? -1 : a.editedMs > b.editedMs ? 1 : 0; break;
    default: break;
    }
    if (c != 0)
        return c < 0;
    // Ties stay in project order. A descending sort asks lessThan(right, left), so the project
    // order is asked the other way round there: else reversing a sort reversed the takes that
    // share a value too (a library's "proposed" takes last-added first).
    return sortOrder() == Qt::AscendingOrder ? left.row() < right.row() : left.row() > right.row();
}

} // namespace mocapcut
