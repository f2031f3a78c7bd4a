// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "project/libraryclips.h"

#include <QAbstractTableModel>

namespace mocapcut {

/** The rows of LibraryClipsDialog: one labelled clip of the project per row. */
class LibraryClipsModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { TakeColumn, ClipColumn, RangeColumn, LengthColumn, LoopColumn, LabelColumn, ColumnCount };
    /** Qt::UserRole + 1: the value a column sorts by (numbers for the numeric columns). */
    static constexpr int SortRole = Qt::UserRole + 1;

    using QAbstractTableModel::QAbstractTableModel;

    void setClips(std::vector<LibraryClip> clips);
    const std::vector<LibraryClip> &clips() const { return mClips; }
    const LibraryClip &clipAt(int row) const { return mClips[size_t(row)]; }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    /** Header texts follow a language switch. */
    void retranslate();

private:
    std::vector<LibraryClip> mClips;
};

} // namespace mocapcut
