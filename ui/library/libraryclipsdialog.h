// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "project/libraryclips.h"

#include <QDialog>
#include <QPointer>

QT_BEGIN_NAMESPACE
class QComboBox;
class QLabel;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;
class QTimer;
QT_END_NAMESPACE

namespace mocapcut {

class LibraryClipsModel;
class Project;

/**
 * Edit ▸ Find Clips by Label: every clip of the project with a label ("all JumpJack"), listed
 * with its take, frames, length and loop (findLibraryClips()). Selecting a row asks the
 * window to show that clip (its take becomes current, the clip selected), Play plays it (its
 * loop when it has one), and Export Selected hands the selected rows to the project's export.
 * The list follows the project's edits (a label typed, a cut moved, a take added).
 */
class LibraryClipsDialog : public QDialog {
    Q_OBJECT
public:
    explicit LibraryClipsDialog(Project *project, QWidget *parent = nullptr);

    /** Lists the clips with label (empty: every labelled clip). */
    void setLabel(const QString &label);
    QString label() const;
    const LibraryClipsModel *model() const { return mModel; }
    QTableView *view() const { return mView; }
    /** The clips of the selected rows, in take and clip order. */
    std::vector<LibraryClip> selectedClips() const;
    /** Selects the row of source row (tests; -1 clears). */
    void selectRow(int row);
    QString summaryText() const;

public slots:
    /** Searches again (debounced edits call it too). */
    void refresh();

signals:
    /** The user picked a clip: show it (take, clip index). */
    void clipActivated(int take, int clip);
    void playRequested(int take, int clip);
    void exportRequested(const std::vector<LibraryClip> &clips);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void rebuildLabels();
    void updateButtons();
    int currentSourceRow() const;

    QPointer<Project> mProject;
    QComboBox *mLabel;
    QLabel *mLabelCaption;
    QLabel *mSummary;
    QTableView *mView;
    LibraryClipsModel *mModel;
    QSortFilterProxyModel *mProxy;
    QPushButton *mPlay;
    QPushButton *mExport;
    QPushButton *mClose;
    QTimer *mRefresh;
};

} // namespace mocapcut
