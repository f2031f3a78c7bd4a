// SPDX-License-Identifier: GPL-3.0-or-later
#include "takelistmodel.h"

#include "library/takefilter.h"

#include <QColor>
#include <QDateTime>
#include <QLocale>
#include <cmath>

namespace mocapcut {

TakeListModel::TakeListModel(QObject *parent)
    : QAbstractTableModel(parent)
{
}

void TakeListModel::setProject(Project *project)
{
    beginResetModel();
    if (mProject)
        mProject->disconnect(this);
    mProject = project;
    if (project) {
        // A batch (opening or closing a project) is one model reset: 10,000 row inserts
        // through the sorting and filtering proxy cost more than the takes themselves.
        connect(project, &Project::takesAboutToBeAdded, this, [this] { beginResetModel(); });
        connect(project, &Project::takesAdded, this, [this](int first, int last) {
            mRows.reserve(last + 1);
            for (int i = first; i <= last; ++i) {
                MotionDocument *doc = mProject->take(i);
                mRows.insert(i, summarizeTake(*doc));
            }
            endResetModel();
            emit summariesChanged();
        });
        connect(project, &Project::takesAboutToBeRemoved, this, [this] { beginResetModel(); });
        connect(project, &Project::takesRemoved, this, [this](int first, int last) {
            mRows.remove(first, last - first + 1);
            endResetModel();
            emit summariesChanged();
        });
        connect(project, &Project::takeAboutToBeAdded, this, [this](int i) {
            if (!mProject->isChangingTakesInBatch())
                beginInsertRows({}, i, i);
        });
        connect(project, &Project::takeAdded, this, [this](int i) {
            if (mProject->isChangingTakesInBatch())
                return;
            MotionDocument *doc = mProject->take(i);
            mRows.insert(i, summarizeTake(*doc));
            endInsertRows();
            emit summariesChanged();
        });
        connect(project, &Project::takeAboutToBeRemoved, this, [this](int i) {
            if (mProject->isChangingTakesInBatch())
                return;
            beginRemoveRows({}, i, i);
            mRows.remove(i);
        });
        connect(project, &Project::takeRemoved, this, [this](int) {
            if (mProject->isChangingTakesInBatch())
                return;
            endRemoveRows();
            emit summariesChanged();
        });
        // Every take's changes through one connection (not eight per take).
        connect(project, &Project::takeChanged, this, &TakeListModel::takeChanged);
    }
    rebuild();
    endResetModel();
    emit summariesChanged();
}

void TakeListModel::rebuild()
{
    mRows.clear();
    if (!mProject)
        return;
    mRows.reserve(mProject->takeCount());
    for (const MotionDocument *doc : mProject->takes())
        mRows.push_back(summarizeTake(*doc));
}

void TakeListModel::takeChanged(MotionDocument *doc, TakeChange change)
{
    // Mid-batch the rows are not the takes yet; the batch's end rebuilds them.
    if (mProject && mProject->isChangingTakesInBatch())
        return;
    switch (change) {
    case TakeChange::Name:
    case TakeChange::Cuts:
    case TakeChange::SourceState:
    case TakeChange::Modified:
    case TakeChange::Proposal:
    case TakeChange::Features:
    case TakeChange::Edited:
    case TakeChange::Reset: rowChanged(doc); break;
    case TakeChange::ClipLabel:
    case TakeChange::CutsReplaced:
    case TakeChange::History: break; // cutsChanged() follows, or nothing a row shows changed
    }
}

void TakeListModel::rowChanged(MotionDocument *doc)
{
    const int row = mProject ? mProject->indexOf(doc) : -1;
    if (row < 0 || row >= static_cast<int>(mRows.size()))
        return;
    mRows[row] = summarizeTake(*doc);
    emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
    emit summariesChanged();
}

MotionDocument *TakeListModel::document(int row) const
{
    return mProject ? mProject->take(row) : nullptr;
}

int TakeListModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(mRows.size());
}

int TakeListModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QString TakeListModel::stateText(const TakeSummary &take)
{
    switch (take.source) {
    case SourceState::Missing: return TakeFilter::stateName(TakeFilter::State::Missing);
    case SourceState::Changed: return TakeFilter::stateName(TakeFilter::State::Changed);
    case SourceState::Ok: break;
    }
    switch (take.curation) {
    case CurationState::Curated: return TakeFilter::stateName(TakeFilter::State::Curated);
    case CurationState::Proposed: return TakeFilter::stateName(TakeFilter::State::Proposed);
    case CurationState::Uncurated: break;
    }
    return TakeFilter::stateName(TakeFilter::State::Uncurated);
}

double TakeListModel::shownConfidence(const TakeSummary &take)
{
    return take.curation == CurationState::Curated ? kNoConfidence : take.confidence;
}

QString TakeListModel::confidenceText(const TakeSummary &take)
{
    const double confidence = shownConfidence(take);
    if (confidence < 0.0)
        return {};
    return tr("%1 %", "a proposal's confidence in percent").arg(std::lround(confidence * 100.0));
}

QString TakeListModel::editedText(qint64 editedMs)
{
    if (editedMs <= 0)
        return {};
    // Today's edits by the time, older ones by the date: short enough for a narrow column.
    const QDateTime t = QDateTime::fromMSecsSinceEpoch(editedMs);
    if (t.date() == QDate::currentDate())
        return QLocale().toString(t.time(), QLocale::ShortFormat);
    return QLocale().toString(t.date(), QLocale::ShortFormat);
}

int TakeListModel::stateRank(const TakeSummary &s)
{
    if (s.source != SourceState::Ok)
        return 0;
    switch (s.curation) {
    case CurationState::Uncurated: return 1;
    case CurationState::Proposed: return 2;
    case CurationState::Curated: return 3;
    }
    return 1;
}

QVariant TakeListModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= static_cast<int>(mRows.size()))
        return {};
    const TakeSummary &s = mRows.at(index.row());
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case NameColumn: return s.modified ? tr("%1 *").arg(s.name) : s.name;
        case FramesColumn: return s.frames;
        case ClipsColumn: return s.clips;
        case StateColumn: return stateText(s);
        case ConfidenceColumn: return confidenceText(s);
        case EditedColumn: return editedText(s.editedMs);
        default: return {};
        }
    case Qt::ToolTipRole: {
        if (index.column() == EditedColumn && s.editedMs > 0)
            return QLocale().toString(QDateTime::fromMSecsSinceEpoch(s.editedMs), QLocale::LongFormat);
        const MotionDocument *doc = document(index.row());
        if (!doc)
            return {};
        QString tip = doc->source().absolutePath;
        if (!doc->source().stateMessage.isEmpty())
            tip = tr("%1\n%2").arg(tip, doc->source().stateMessage);
        if (!s.labels.isEmpty())
            tip = tr("%1\nLabels: %2", "tooltip of a take: its path, then its clip labels").arg(tip, s.labels.join(tr(", ")));
        return tip;
    }
    case Qt::ForegroundRole:
        if (index.column() == StateColumn && s.source != SourceState::Ok)
            return QColor(0xf2, 0xb1, 0x3a);
        return {};
    case Qt::TextAlignmentRole:
        if (index.column() == FramesColumn || index.column() == ClipsColumn || index.column() == ConfidenceColumn)
            return int(Qt::AlignRight | Qt::AlignVCenter);
        return {};
    default:
        return {};
    }
}

QVariant TakeListModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return {};
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case StateColumn:
            return tr("Curated: confirmed cuts and at least two labelled clips. Proposed: a detector's proposal awaits review. "
                      "Missing or changed: the source file.");
        case ConfidenceColumn:
            return tr("The least confident label the take's proposal suggested (0 % when it recognised nothing); empty once the take is curated.");
        case EditedColumn: return tr("When someone last edited the take's cuts or labels.");
        default: return {};
        }
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (section) {
    case NameColumn: return tr("Take");
    case FramesColumn: return tr("Frames");
    case ClipsColumn: return tr("Clips");
    case StateColumn: return tr("State");
    case ConfidenceColumn: return tr("Confidence");
    case EditedColumn: return tr("Edited");
    default: return {};
    }
}

} // namespace mocapcut
