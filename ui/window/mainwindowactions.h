// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>

QT_BEGIN_NAMESPACE
class QAction;
class QMenu;
class QUndoGroup;
QT_END_NAMESPACE

namespace mocapcut {

/**
 * The main window's menu and toolbar actions with their standard shortcuts
 * and icons, created and retranslated in one place. The window connects them;
 * this class only owns them.
 */
class MainWindowActions : public QObject {
    Q_OBJECT
public:
    MainWindowActions(QUndoGroup *undoGroup, QObject *parent);

    QAction *newProject = nullptr;
    QAction *openTakes = nullptr;
    QAction *openProject = nullptr;
    QAction *save = nullptr;
    QAction *saveAs = nullptr;
    QAction *closeProject = nullptr; ///< File ▸ Close Project: back to the empty window
    QAction *exportClips = nullptr;
    QAction *exportSelectedClip = nullptr;
    QAction *exportAllTakes = nullptr;  ///< every take of the project into one folder
    QAction *importGroundTruth = nullptr;
    QAction *clearGroundTruth = nullptr;
    QAction *showGroundTruth = nullptr; ///< checkable: the chart's true-cut row
    QAction *quit = nullptr;
    QAction *undo = nullptr;
    QAction *redo = nullptr;
    QAction *insertCut = nullptr;
    QAction *markCut = nullptr; ///< M: a confirmed cut where the user saw the change (while playing)
    QAction *deleteCut = nullptr;
    QAction *confirmCut = nullptr;
    QAction *previousCut = nullptr;
    QAction *nextCut = nullptr;
    QAction *preferences = nullptr;
    QAction *boneMapping = nullptr;
    QAction *locateSource = nullptr;
    QAction *nextTakeToReview = nullptr; ///< Take ▸ Next Take to Review: the next uncurated take, least confident first
    QAction *resetLayout = nullptr;
    QAction *proposalStats = nullptr; ///< View ▸ How the Proposals Did (ProposalStatsDialog)
    QAction *frameSkeleton = nullptr;
    QAction *keyboardShortcuts = nullptr;
    QAction *userGuide = nullptr; ///< Help ▸ User Guide (UserGuideWindow)
    QAction *about = nullptr;
    QAction *aboutQt = nullptr;
    QAction *clearRecent = nullptr;

    /** Retranslates every action (call on QEvent::LanguageChange). */
    /** The texts in the language installed now; the undo history's command texts too. */
    void retranslate();

private:
    QUndoGroup *mUndoGroup;
};

} // namespace mocapcut
