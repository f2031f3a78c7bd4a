// SPDX-License-Identifier: GPL-3.0-or-later
#include "libraryclipsmodel.h"

namespace mocapcut {

void LibraryClipsModel::setClips(std::vector<LibraryClip> clips)
{
    beginResetModel();
    mClips = std::move(clips);
    endResetModel();
}

int LibraryClipsModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(mClips.size());
}

int LibraryClipsModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant LibraryClipsModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const LibraryClip &c = clipAt(index.row());
    if (role == SortRole) {
        switch (index.column()) {
        case TakeColumn: return c.take;
        case ClipColumn: return c.clip;
        case RangeColumn: return c.first;
        case LengthColumn: return c.seconds();
        case LoopColumn: return c.loop.isSet() ? c.loop.frameCount() : -1;
        case LabelColumn: return c.label;
        default: return {};
        }
    }
    if (role == Qt::TextAlignmentRole && index.column() != TakeColumn && index.column() != LabelColumn && index.column() != LoopColumn)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ToolTipRole && c.excluded)
        return tr("Excluded from export in its take; Export Selected writes it all the same");
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case TakeColumn: return c.takeName;
    case ClipColumn: return c.clip + 1;
    case RangeColumn: return tr("%1\u2013%2").arg(c.first).arg(c.last);
    case LengthColumn: return tr("%1 s").arg(c.seconds(), 0, 'f', 2);
    case LoopColumn:
        if (!c.loop.isSet())
            return QStringLiteral("\u2013");
        return c.loop.cycles > 0 ? tr("%1\u2013%2, %n cycle(s)", nullptr, c.loop.cycles).arg(c.loop.first).arg(c.loop.last)
                                 : tr("%1\u2013%2").arg(c.loop.first).arg(c.loop.last);
    case LabelColumn: return c.excluded ? tr("%1 (excluded)").arg(c.label) : c.label;
    default: return {};
    }
}

QVariant LibraryClipsModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case TakeColumn: return tr("Take");
    case ClipColumn: return tr("Clip");
    case RangeColumn: return tr("Frames");
    case LengthColumn: return tr("Length");
    case LoopColumn: return tr("Loop");
    case LabelColumn: return tr("Label");
    default: return {};
    }
}

void LibraryClipsModel::retranslate()
{
    emit headerDataChanged(Qt::Horizontal, 0, ColumnCount - 1);
    if (!mClips.empty())
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

} // namespace mocapcut
