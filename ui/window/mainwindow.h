// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMainWindow>
#include <QPointer>

QT_BEGIN_NAMESPACE
class QDockWidget;
class QLabel;
class QMenu;
class QUndoView;
QT_END_NAMESPACE

namespace mocapcut {

class ClipListView;
class ClipsPanel;
class LibraryClipsDialog;
class LibraryProposer;
class ProposalStatsDialog;
class MakeLoopController;
class DetectionPanel;
class DocumentController;
class GroundTruthController;
class GroundTruthPanel;
class SimilarityPanel;
class MainWindowActions;
class MotionDocument;
class PlaybackController;
class ReviewController;
class SignalChart;
class SignalChartPanel;
class SkeletonView;
class TakesPanel;
class TakesView;
class TransportBar;
class MissingSourceNotice;
class DefaultDockSizes;
class TruthMarkers;
class UserGuideWindow;

/**
 * The editor window. It only builds and wires components: file operations
 * live in DocumentController, actions in MainWindowActions, the clock in
 * PlaybackController, and every view edits the document through its requests.
 */
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    DocumentController *documents() const { return mDocuments; }
    PlaybackController *playback() const { return mPlayback; }
    MainWindowActions *actions() const { return mActions; }
    SignalChart *chart() const;
    ClipListView *clipList() const { return mClipList; }
    ClipsPanel *clipsPanel() const { return mClipsPanel; }
    /** Keeps the library detector's proposals of the project's takes up to date. */
    LibraryProposer *libraryProposer() const { return mProposer; }
    /** The 3D view, or null when this machine has no usable OpenGL 3.3 (a note is shown instead). */
    SkeletonView *skeletonView() const { return mSkeleton; }
    DetectionPanel *detectionPanel() const { return mDetection; }
    TakesView *takesView() const { return mTakes; }
    TakesPanel *takesPanel() const { return mTakesPanel; }
    GroundTruthController *groundTruth() const { return mGroundTruth; }
    GroundTruthPanel *groundTruthPanel() const { return mGroundTruthPanel; }
    TruthMarkers *truthMarkers() const { return mTruthMarkers; }
    /** Take ▸ Review Proposals. */
    ReviewController *reviewController() const { return mReview; }
    /** Edit ▸ Find Clips by Label (null until first shown). */
    LibraryClipsDialog *libraryClipsDialog() const;
    QAction *findClipsAction() const { return mFindClipsAction; }

    /** Help ▸ User Guide: the guide of the current language in a window of its own (made when first shown). */
    UserGuideWindow *showUserGuide();

    /** Opens files given on the command line or dropped on the window. */
    bool openPaths(const QStringList &paths);

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    /**
     * The dock layout's version in the saved settings: raise it when docks are added or their
     * default sizes change, so that a layout saved before is not restored over the new default.
     */
    static constexpr int kLayoutVersion = 2;

    void createDocks();
    void createMenus();
    void createToolBar();
    void createStatusBar();
    void connectActions();
    void retranslateUi();
    void restoreLayout();
    void resetLayout();
    void rebuildRecentMenu();
    void updateTitle();
    void updateStatus();
    /** The status bar names the cut selected on the chart. */
    void updateCutStatus();
    void updateActions();
    /** A message in the status bar for as long as it takes to read (6 to 20 s). */
    void showStatus(const QString &text);
    void onCurrentDocumentChanged(MotionDocument *doc);
    void onFrameChanged(int frame);
    void selectClip(int index, bool seekToStart);
    void showPreferences();
    /** Take > Bone Mapping… for the current take. */
    void showBoneMapping();
    void exportClips(bool selectedOnly);
    void offerAutosaveRecovery();
    /** M: a confirmed cut at the playhead minus the reaction time (see MotionDocument::markCutWhileWatching). */
    void markCutWhileWatching();
    /** Edit ▸ Find Clips by Label: the clips of every take with a label; picking one shows (or plays) it here. */
    void showLibraryClips();
    void showLibraryClip(int take, int clip, bool play);

    DocumentController *mDocuments;
    PlaybackController *mPlayback;
    MainWindowActions *mActions;
    QPointer<MotionDocument> mDocument;
    QByteArray mDefaultState;

    SkeletonView *mSkeleton = nullptr;  ///< null when OpenGL 3.3 is unavailable (see glsupport.h)
    QLabel *mGlNote = nullptr;          ///< shown instead of the 3D view then
    TransportBar *mTransport = nullptr;
    MissingSourceNotice *mSourceNotice = nullptr; ///< over the 3D view while the take's file is missing
    DefaultDockSizes *mDefaultSizes = nullptr;   ///< the default arrangement's sizes for the window's size
    SignalChartPanel *mChartPanel = nullptr;
    ClipListView *mClipList = nullptr;
    ClipsPanel *mClipsPanel = nullptr;
    LibraryProposer *mProposer = nullptr;
    MakeLoopController *mMakeLoop = nullptr;
    ReviewController *mReview = nullptr;
    DetectionPanel *mDetection = nullptr;
    TakesPanel *mTakesPanel = nullptr;
    TakesView *mTakes = nullptr;  ///< the panel's list
    QUndoView *mUndoView = nullptr;
    QDockWidget *mPlayerDock = nullptr;
    QDockWidget *mChartDock = nullptr;
    QDockWidget *mClipsDock = nullptr;
    QDockWidget *mDetectionDock = nullptr;
    QDockWidget *mTakesDock = nullptr;
    QDockWidget *mHistoryDock = nullptr;
    GroundTruthController *mGroundTruth = nullptr;
    GroundTruthPanel *mGroundTruthPanel = nullptr;
    SimilarityPanel *mSimilarity = nullptr;  // owned by its dock
    QDockWidget *mSimilarityDock = nullptr;
    QAction *mFindSimilarAction = nullptr;
    TruthMarkers *mTruthMarkers = nullptr;
    QDockWidget *mGroundTruthDock = nullptr;
    QPointer<ProposalStatsDialog> mProposalStats; ///< made when first shown
    QAction *mFindClipsAction = nullptr;          ///< Edit ▸ Find Clips by Label
    QPointer<LibraryClipsDialog> mLibraryClips;   ///< made when first shown
    QPointer<UserGuideWindow> mUserGuide;         ///< made when first shown

    QMenu *mFileMenu = nullptr;
    QMenu *mRecentMenu = nullptr;
    QMenu *mEditMenu = nullptr;
    QMenu *mTakeMenu = nullptr;
    QMenu *mClipMenu = nullptr;
    QMenu *mViewMenu = nullptr;
    QMenu *mPanelsMenu = nullptr;  ///< View ▸ Panels: show or hide each dock
    QMenu *mPlaybackMenu = nullptr;
    QMenu *mHelpMenu = nullptr;
    QToolBar *mToolBar = nullptr;
    QLabel *mStatusFrame = nullptr;
    QLabel *mStatusTime = nullptr;
    QLabel *mStatusClip = nullptr;
    QLabel *mStatusCut = nullptr;
    QList<QMetaObject::Connection> mDocConnections;
};

} // namespace mocapcut
