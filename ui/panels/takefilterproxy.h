// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "library/takefilter.h"

#include <QSortFilterProxyModel>

namespace mocapcut {

class TakeListModel;

/**
 * The Takes panel's filter and sort over a TakeListModel: rows by TakeFilter on the
 * rows' summaries (no document is read), sorted by the value a column shows (the State
 * column by TakeListModel::stateRank()), ties in project order.
 */
class TakeFilterProxy : public QSortFilterProxyModel {
    Q_OBJECT
public:
    explicit TakeFilterProxy(TakeListModel *source, QObject *parent = nullptr);

    void setFilterText(const QString &text);
    const QString &filterText() const { return mText; }

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex &sourceParent) const override;
    bool lessThan(const QModelIndex &left, const QModelIndex &right) const override;

private:
    TakeListModel *mSource;
    QString mText;
    TakeFilter mFilter;
};

} // namespace mocapcut
