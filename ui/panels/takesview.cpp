#include "takesview.h"

#include "takelistmodel.h"

#include <QEvent>
#include <QHeaderView>

namespace mocapcut {

TakesView::TakesView(QWidget *parent)
    : QTreeView(parent)
    , mModel(new TakeListModel(this))
{
    setObjectName(QStringLiteral("takesView"));
    setModel(mModel);
    setRootIsDecorated(false);
    setUniformRowHeights(true);
    setAlternatingRowColors(true);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    header()->setStretchLastSection(false);
    header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    header()->setSectionResizeMode(TakeListModel::NameColumn, QHeaderView::Stretch);
    connect(selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex &current) {
                if (!mSyncing && current.isValid())
                    emit currentTakeChanged(mModel->document(current.row()));
            });
}

void TakesView::setProject(Project *project)
{
    mModel->setProject(project);
}

void TakesView::setCurrentDocument(MotionDocument *doc)
{
    const int row = mModel->project() && doc ? mModel->project()->indexOf(doc) : -1;
    mSyncing = true;
    if (row >= 0)
        selectionModel()->setCurrentIndex(mModel->index(row, 0),
                                          QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    else
        selectionModel()->clear();
    mSyncing = false;
}

void TakesView::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        mModel->headerDataChanged(Qt::Horizontal, 0, TakeListModel::ColumnCount - 1);
    QTreeView::changeEvent(event);
}

} // namespace mocapcut
