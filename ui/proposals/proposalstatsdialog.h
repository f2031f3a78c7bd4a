// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDialog>
#include <QPointer>
#include <QTimer>

QT_BEGIN_NAMESPACE
class QLabel;
class QTableWidget;
QT_END_NAMESPACE

namespace mocapcut {

class LibraryProposer;
class MotionDocument;
class Project;
struct ProposalEdits;

/**
 * View ▸ How the Proposals Did: per take of the project that kept its proposal, how far the
 * proposal was from what the user curated (cuts kept, moved, deleted, inserted; edits against
 * cutting by hand; labels accepted), and the curated takes pooled (library/proposalstats.h,
 * the numbers of `mocapcut-cli project stats`). Takes not curated yet are listed greyed,
 * unscored. Follows the project live: any edit, added or removed take refreshes it.
 */
class ProposalStatsDialog : public QDialog {
    Q_OBJECT
public:
    explicit ProposalStatsDialog(Project *project, QWidget *parent = nullptr);

    /**
     * The project's learner: the view then also says which detector Automatic chose for added
     * takes and why (the status bar says it only for a moment, when a take gets it).
     */
    void setProposer(LibraryProposer *proposer);

    /** Recomputes and redraws at once (normally a moment after the last change). */
    void refresh();

signals:
    /** A row was double-clicked: show that take. */
    void takeActivated(MotionDocument *doc);

protected:
    void changeEvent(QEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    void scheduleRefresh();
    void retranslate();
    void setColumnSizing();
    void fillRow(int row, const QString &take, const QString &method, const ProposalEdits *edits, bool pooled);

    QPointer<Project> mProject;
    QPointer<LibraryProposer> mProposer;
    QLabel *mSummary = nullptr;
    QLabel *mChoice = nullptr;
    QTableWidget *mTable = nullptr;
    QLabel *mNote = nullptr;
    QTimer mRefresh;
};

} // namespace mocapcut
