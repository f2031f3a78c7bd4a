// SPDX-License-Identifier: GPL-3.0-or-later
#include "cliptablemodel.h"

#include "chart/clippalette.h"
#include "chart/loopbrackets.h"
#include "document/motiondocument.h"
#include "icons.h"

#include <QColor>
#include <QFont>
#include <QPoint>

#include <cmath>

namespace mocapcut {

ClipTableModel::ClipTableModel(QObject *parent)
    : QAbstractTableModel(parent)
{
}

ClipTableModel::~ClipTableModel() = default;

void ClipTableModel::setDocument(MotionDocument *document)
{
    if (mDocument == document)
        return;
    beginResetModel();
    for (const auto &c : std::as_const(mConnections))
        disconnect(c);
    mConnections.clear();
    mDocument = document;
    if (auto *d = document) {
        mConnections << connect(d, &MotionDocument::clipAboutToBeInserted, this,
                                [this](int i) { beginInsertRows({}, i, i); });
        mConnections << connect(d, &MotionDocument::clipInserted, this, [this](int i) {
            endInsertRows();
            renumberFrom(i);
        });
        mConnections << connect(d, &MotionDocument::clipAboutToBeRemoved, this,
                                [this](int i) { beginRemoveRows({}, i, i); });
        mConnections << connect(d, &MotionDocument::clipRemoved, this, [this](int i) {
            endRemoveRows();
            renumberFrom(i);
        });
        mConnections << connect(d, &MotionDocument::clipRangeChanged, this, [this](int i) {
            // The label column too: which suggestion a clip shows depends on its frames.
            if (!mResetting && i >= 0 && i < rowCount())
                emit dataChanged(index(i, LabelColumn), index(i, DurationColumn));
        });
        mConnections << connect(d, &MotionDocument::suggestionsChanged, this, [this] {
            if (!mResetting && rowCount() > 0)
                emit dataChanged(index(0, LabelColumn), index(rowCount() - 1, LabelColumn));
        });
        mConnections << connect(d, &MotionDocument::clipLabelChanged, this, [this](int i) {
            if (!mResetting && i >= 0 && i < rowCount())
                emit dataChanged(index(i, IndexColumn), index(i, LabelColumn));
        });
        mConnections << connect(d, &MotionDocument::clipExcludedChanged, this, [this](int i) {
            if (!mResetting && i >= 0 && i < rowCount())
                emit dataChanged(index(i, IndexColumn), index(i, ExcludeColumn));
        });
        mConnections << connect(d, &MotionDocument::clipLoopChanged, this, [this](int i) {
            if (!mResetting && i >= 0 && i < rowCount())
                emit dataChanged(index(i, LoopColumn), index(i, LoopColumn));
        });
        mConnections << connect(d, &MotionDocument::cutsAboutToBeReplaced, this, &ClipTableModel::beginReset);
        mConnections << connect(d, &MotionDocument::cutsReplaced, this, &ClipTableModel::endReset);
        mConnections << connect(d, &MotionDocument::aboutToReset, this, &ClipTableModel::beginReset);
        mConnections << connect(d, &MotionDocument::reset, this, &ClipTableModel::endReset);
        mConnections << connect(d, &QObject::destroyed, this, [this] { setDocument(nullptr); });
    }
    endResetModel();
}

void ClipTableModel::beginReset()
{
    if (mResetting)
        return;
    mResetting = true;
    beginResetModel();
}

void ClipTableModel::endReset()
{
    if (!mResetting)
        return;
    mResetting = false;
    endResetModel();
}

void ClipTableModel::renumberFrom(int row)
{
    // Rows after an insert/remove show new numbers.
    if (row < rowCount())
        emit dataChanged(index(row, IndexColumn), index(rowCount() - 1, IndexColumn), {Qt::DisplayRole});
}

int ClipTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() || !mDocument || mResetting ? 0 : mDocument->clipCount();
}

int ClipTableModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant ClipTableModel::data(const QModelIndex &index, int role) const
{
    if (!mDocument || !index.isValid() || index.row() >= rowCount())
        return {};
    const int row = index.row();
    const Clip clip = mDocument->clip(row);
    const double frameTime = mDocument->frameTime();
    // A suggestion is shown only while the clip has no label: a typed label always wins.
    const SuggestedLabel *suggestion = clip.label.isEmpty() ? mDocument->suggestionFor(row) : nullptr;
    const bool showsSuggestion = suggestion && index.column() == LabelColumn;
    // Only a loop inside the clip counts (export writes it); the document keeps it so.
    const bool loops = clip.hasLoop();
    switch (role) {
    case LoopRangeRole:
        return loops ? QVariant(QPoint(clip.loop.first, clip.loop.last)) : QVariant();
    case SuggestedLabelRole:
        return suggestion ? QVariant(suggestion->label) : QVariant();
    case SuggestionConfidenceRole:
        return suggestion ? QVariant(suggestion->confidence) : QVariant();
    case Qt::FontRole:
        if (showsSuggestion) {
            QFont f;
            f.setItalic(true);
            return f;
        }
        return {};
    case Qt::DisplayRole:
        switch (index.column()) {
        case IndexColumn: return row + 1;
        case LabelColumn:
            // Short, as on the chart's label strip ("Twist?"), so the label fits a narrow panel
            // beside the Loop column; the tooltip says it in words.
            if (suggestion)
                return tr("%1? %2 %", "a label the project's curated takes suggest (shown in grey italics), and its confidence")
                    .arg(suggestion->label)
                    .arg(std::lround(suggestion->confidence * 100.0));
            return clip.label;
        case StartColumn: return clip.first;
        case EndColumn: return clip.last;
        case DurationColumn: return QString::number(clip.frameCount() * frameTime, 'f', 2);
        case LoopColumn:
            if (!loops)
                return {};
            // Short, beside the label in a narrow panel: "180–451 ×2"; the tooltip says it in words.
            if (clip.loop.cycles > 0)
                return tr("%1\u2013%2 \u00d7%3", "a clip's loop range: first and last frame, times its whole cycles")
                    .arg(clip.loop.first)
                    .arg(clip.loop.last)
                    .arg(clip.loop.cycles);
            return tr("%1\u2013%2", "a clip's loop range: first and last frame").arg(clip.loop.first).arg(clip.loop.last);
        default: return {};
        }
    case Qt::EditRole:
        if (index.column() == LabelColumn)
            return clip.label;
        return data(index, Qt::DisplayRole);
    case Qt::CheckStateRole:
        if (index.column() == ExcludeColumn)
            return clip.excluded ? Qt::Checked : Qt::Unchecked;
        return {};
    case Qt::DecorationRole:
        if (index.column() == IndexColumn)
            return clipColor(clip.label, row).lighter(150);
        if (index.column() == LoopColumn && loops)
            return uiIcon("loop");
        return {};
    case Qt::ForegroundRole:
        if (clip.excluded || showsSuggestion)
            return QColor(0x80, 0x84, 0x8a);
        return {};
    case Qt::TextAlignmentRole:
        if (index.column() == LabelColumn)
            return int(Qt::AlignLeft | Qt::AlignVCenter);
        if (index.column() == ExcludeColumn)
            return int(Qt::AlignCenter);
        if (index.column() == LoopColumn)
            return int(Qt::AlignLeft | Qt::AlignVCenter);
        return int(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::ToolTipRole: {
        if (index.column() == LoopColumn) {
            if (!loops)
                return tr("No loop range: export writes the whole clip. Clip \u25b8 Make Loop\u2026 finds one.");
            return LoopBrackets::toolTip(mDocument->cutList(), row, frameTime);
        }
        const QString range = tr("Clip %1: frames %2\u2013%3 (%n frames, %4 s)", nullptr, clip.frameCount())
                                  .arg(row + 1)
                                  .arg(clip.first)
                                  .arg(clip.last)
                                  .arg(clip.frameCount() * frameTime, 0, 'f', 2);
        if (!showsSuggestion)
            return range;
        return range + QLatin1Char('\n')
            + tr("Suggested from the project's curated takes: \u201c%1\u201d, confidence %2 %. "
                 "Accept it, or type another label.")
                  .arg(suggestion->label)
                  .arg(std::lround(suggestion->confidence * 100.0));
    }
    default:
        return {};
    }
}

QVariant ClipTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return {};
    if (role == Qt::DisplayRole) {
        switch (section) {
        case IndexColumn: return tr("#");
        case LabelColumn: return tr("Label");
        case StartColumn: return tr("Start");
        case EndColumn: return tr("End");
        case DurationColumn: return tr("Duration (s)");
        case LoopColumn: return tr("Loop");
        case ExcludeColumn: return tr("Exclude");
        default: return {};
        }
    }
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case StartColumn: return tr("First frame of the clip");
        case EndColumn: return tr("Last frame of the clip (inclusive)");
        case LoopColumn: return tr("The frames export writes as a seamless loop (Clip \u25b8 Make Loop\u2026)");
        case ExcludeColumn: return tr("Leave this clip out of the export");
        default: return {};
        }
    }
    return {};
}

Qt::ItemFlags ClipTableModel::flags(const QModelIndex &index) const
{
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (!index.isValid())
        return f;
    if (index.column() == LabelColumn)
        f |= Qt::ItemIsEditable;
    if (index.column() == ExcludeColumn)
        f |= Qt::ItemIsUserCheckable;
    return f;
}

bool ClipTableModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (!mDocument || !index.isValid())
        return false;
    EditResult r = EditResult::refused(QString());
    if (index.column() == LabelColumn && role == Qt::EditRole) {
        const QString label = value.toString().trimmed();
        if (label == mDocument->clip(index.row()).label)
            return true; // nothing changed: no undo entry
        r = mDocument->setClipLabel(index.row(), label);
    } else if (index.column() == ExcludeColumn && role == Qt::CheckStateRole) {
        const bool excluded = value.toInt() == Qt::Checked;
        if (excluded == mDocument->clip(index.row()).excluded)
            return true;
        r = mDocument->setClipExcluded(index.row(), excluded);
    } else {
        return false;
    }
    if (!r.ok() && !r.reason.isEmpty())
        emit editRefused(r.reason);
    return r.ok();
}

} // namespace mocapcut
