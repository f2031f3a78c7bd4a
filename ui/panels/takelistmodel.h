// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/project.h"
#include "library/takesummary.h"

#include <QAbstractTableModel>
#include <QList>
#include <QPointer>
#include <vector>

namespace mocapcut {

/**
 * The project's takes as table rows: name, frames, clips, state (curated / proposed /
 * uncurated, or a source problem), the proposal's confidence and when the take was last
 * edited. Each row keeps the take's TakeSummary, refreshed when the document signals a
 * change, so filtering and sorting thousands of takes reads no document. Rows follow
 * Project's add/remove signals.
 */
class TakeListModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { NameColumn, FramesColumn, ClipsColumn, StateColumn, ConfidenceColumn, EditedColumn, ColumnCount };

    explicit TakeListModel(QObject *parent = nullptr);
    void setProject(Project *project);
    Project *project() const { return mProject; }
    MotionDocument *document(int row) const;
    /** The summary of the take in row (valid rows only). */
    const TakeSummary &summary(int row) const { return mRows.at(row); }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    /** Translated state text of a take: its source problem ("missing", "changed") or its curation state. */
    static QString stateText(const TakeSummary &take);
    /** The order the State column sorts in: source problems, uncurated, proposed, curated (the takes that need work first). */
    static int stateRank(const TakeSummary &take);
    /** When a take was last edited, short: the time for today, else the date (the tooltip has both). */
    static QString editedText(qint64 editedMs);
    /** "62 %", or empty without a proposal. */
    static QString confidenceText(const TakeSummary &take);
    /**
     * The confidence the Confidence column shows and sorts by: none (kNoConfidence) for a curated
     * take, whose review is done (How the Proposals Did keeps its proposal's record).
     */
    static double shownConfidence(const TakeSummary &take);

signals:
    /** A row's summary changed (or rows came or went): the progress line recounts. */
    void summariesChanged();

private:
    /** One of the project's takes changed: its row follows what it shows. */
    void takeChanged(MotionDocument *doc, TakeChange change);
    void rowChanged(MotionDocument *doc);
    void rebuild();

    QPointer<Project> mProject;
    QList<TakeSummary> mRows; // one per row, in the project's take order
};

} // namespace mocapcut
