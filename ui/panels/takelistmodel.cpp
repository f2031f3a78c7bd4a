#include "takelistmodel.h"

#include <QColor>
#include <QFileInfo>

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
        connect(project, &Project::takeAboutToBeAdded, this, [this](int i) { beginInsertRows({}, i, i); });
        connect(project, &Project::takeAdded, this, [this](int i) {
            watch(mProject->take(i));
            endInsertRows();
        });
        connect(project, &Project::takeAboutToBeRemoved, this, [this](int i) { beginRemoveRows({}, i, i); });
        connect(project, &Project::takeRemoved, this, [this](int) { endRemoveRows(); });
        for (MotionDocument *doc : project->takes())
            watch(doc);
    }
    endResetModel();
}

void TakeListModel::watch(MotionDocument *doc)
{
    if (!doc)
        return;
    auto changed = [this, doc] { rowChanged(doc); };
    connect(doc, &MotionDocument::nameChanged, this, changed);
    connect(doc, &MotionDocument::cutsChanged, this, changed);
    connect(doc, &MotionDocument::sourceStateChanged, this, changed);
    connect(doc, &MotionDocument::modifiedChanged, this, changed);
    connect(doc, &MotionDocument::reset, this, changed);
}

void TakeListModel::rowChanged(MotionDocument *doc)
{
    const int row = mProject ? mProject->indexOf(doc) : -1;
    if (row >= 0)
        emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
}

MotionDocument *TakeListModel::document(int row) const
{
    return mProject ? mProject->take(row) : nullptr;
}

int TakeListModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() || !mProject ? 0 : mProject->takeCount();
}

int TakeListModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QString TakeListModel::stateText(const MotionDocument *doc)
{
    switch (doc->sourceState()) {
    case SourceState::Missing: return tr("missing");
    case SourceState::Changed: return tr("changed");
    case SourceState::Ok: break;
    }
    return doc->isModified() ? tr("modified") : QString();
}

QVariant TakeListModel::data(const QModelIndex &index, int role) const
{
    const MotionDocument *doc = index.isValid() ? document(index.row()) : nullptr;
    if (!doc)
        return {};
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case NameColumn: return doc->isModified() ? tr("%1 *").arg(doc->name()) : doc->name();
        case FramesColumn: return doc->frameCount();
        case ClipsColumn: return doc->clipCount();
        case StateColumn: return stateText(doc);
        default: return {};
        }
    case Qt::ToolTipRole: {
        QString tip = doc->source().absolutePath;
        if (!doc->source().stateMessage.isEmpty())
            tip = tr("%1\n%2").arg(tip, doc->source().stateMessage);
        return tip;
    }
    case Qt::ForegroundRole:
        if (index.column() == StateColumn && doc->sourceState() != SourceState::Ok)
            return QColor(0xf2, 0xb1, 0x3a);
        return {};
    case Qt::TextAlignmentRole:
        if (index.column() == FramesColumn || index.column() == ClipsColumn)
            return int(Qt::AlignRight | Qt::AlignVCenter);
        return {};
    default:
        return {};
    }
}

QVariant TakeListModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case NameColumn: return tr("Take");
    case FramesColumn: return tr("Frames");
    case ClipsColumn: return tr("Clips");
    case StateColumn: return tr("State");
    default: return {};
    }
}

} // namespace mocapcut
