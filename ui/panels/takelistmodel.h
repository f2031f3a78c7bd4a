#pragma once

#include "document/project.h"

#include <QAbstractTableModel>
#include <QPointer>

namespace mocapcut {

/**
 * The project's takes as table rows: name, frames, clips and state (missing /
 * changed / modified). Rows follow Project's add/remove signals; cells follow
 * each document's name, cut, source and modified signals.
 */
class TakeListModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { NameColumn, FramesColumn, ClipsColumn, StateColumn, ColumnCount };

    explicit TakeListModel(QObject *parent = nullptr);
    void setProject(Project *project);
    Project *project() const { return mProject; }
    MotionDocument *document(int row) const;

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    /** Translated state text of a take ("missing", "changed", "modified" or empty). */
    static QString stateText(const MotionDocument *doc);

private:
    void watch(MotionDocument *doc);
    void rowChanged(MotionDocument *doc);

    QPointer<Project> mProject;
};

} // namespace mocapcut
