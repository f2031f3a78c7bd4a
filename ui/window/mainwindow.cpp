// SPDX-License-Identifier: GPL-3.0-or-later
#include "mainwindow.h"

#include "analysisprogress.h"
#include "chart/signalchart.h"
#include "chart/signalchartpanel.h"
#include "chart/truthmarkers.h"
#include "clips/cliplistview.h"
#include "clips/clipspanel.h"
#include "clips/labeldelegate.h"
#include "clips/makeloopcontroller.h"
#include "library/libraryproposer.h"
#include "document/project.h"
#include "groundtruth/groundtruthcontroller.h"
#include "groundtruth/groundtruthpanel.h"
#include "icons.h"
#include "languagemenu.h"
#include "library/libraryclipsdialog.h"
#include "panels/detectionpanel.h"
#include "panels/takefilterproxy.h"
#include "panels/takespanel.h"
#include "panels/takesview.h"
#include "playback/missingsourcenotice.h"
#include "playback/playbackcontroller.h"
#include "proposals/proposalstatsdialog.h"
#include "review/reviewbar.h"
#include "review/reviewcontroller.h"
#include "playback/transportbar.h"
#include "similarity/similaritypanel.h"
#include "skeleton/glsupport.h"
#include "skeleton/skeletonview.h"
#include "window/bonemappingdialog.h"
#include "window/defaultdocksizes.h"
#include "window/documentcontroller.h"
#include "window/libraryprogress.h"
#include "window/mainwindowactions.h"
#include "window/preferences.h"
#include "window/preferencesdialog.h"
#include "window/shortcutsdialog.h"
#include "window/sliderkeysfilter.h"
#include "window/textfieldkeysfilter.h"
#include "window/userguide.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoGroup>
#include <QUndoView>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace mocapcut {

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , mDocuments(new DocumentController(this, this))
    , mPlayback(new PlaybackController(this))
    , mActions(new MainWindowActions(mDocuments->project()->undoGroup(), this))
    , mProposer(new LibraryProposer(mDocuments->project(), this))
{
    setObjectName(QStringLiteral("mainWindow"));
    setWindowIcon(uiIcon("app"));
    setAcceptDrops(true);
    setDockNestingEnabled(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks | QMainWindow::AllowTabbedDocks);
    qApp->installEventFilter(new SliderKeysFilter(this));
    qApp->installEventFilter(new TextFieldKeysFilter(this));
    createDocks();
    createToolBar();
    createMenus();
    createStatusBar();
    connectActions();
    retranslateUi();
    mDefaultState = saveState(kLayoutVersion);
    restoreLayout();
    onCurrentDocumentChanged(nullptr);
    const Preferences &preferences = Preferences::instance();
    chart()->setSnapping(preferences.snapping());
    chart()->setShowRejected(preferences.showRejected());
    mDetection->setIdleParams(preferences.newTakeParams());
    connect(&preferences, &Preferences::snappingChanged, this, [this](bool on) { chart()->setSnapping(on); });
    connect(&preferences, &Preferences::newTakeMethodChanged, this,
            [this] { mDetection->setIdleParams(Preferences::instance().newTakeParams()); });
    mProposer->setAutomatic(preferences.learnFromProject());
    connect(&preferences, &Preferences::learnFromProjectChanged, mProposer, &LibraryProposer::setAutomatic);
    QMetaObject::invokeMethod(this, &MainWindow::offerAutosaveRecovery, Qt::QueuedConnection);
}

MainWindow::~MainWindow()
{
    // Its worker reads the takes' motion: stop it before the project deletes them.
    delete mProposer;
}

SignalChart *MainWindow::chart() const { return mChartPanel->chart(); }

void MainWindow::createDocks()
{
    // The player (3D view + transport) is a dock like every other panel, so users can
    // rearrange all of them; the central widget is an empty zero-size widget (see the end).
    auto *player = new QWidget(this);
    player->setObjectName(QStringLiteral("player"));
    // Without a usable OpenGL 3.3 context the player keeps its transport and shows why the
    // 3D view is missing; everything else works (Qt would crash on the failed view).
    if (openGlUnavailableReason().isEmpty()) {
        mSkeleton = new SkeletonView(player);
    } else {
        mGlNote = new QLabel(player);
        mGlNote->setObjectName(QStringLiteral("skeletonUnavailable"));
        mGlNote->setAlignment(Qt::AlignCenter);
        mGlNote->setWordWrap(true);
        mGlNote->setMargin(24);
    }
    mTransport = new TransportBar(mPlayback, player);
    auto *pl = new QVBoxLayout(player);
    pl->setContentsMargins(0, 0, 0, 0);
    pl->setSpacing(0);
    pl->addWidget(mSkeleton ? static_cast<QWidget *>(mSkeleton) : mGlNote, 1);
    mSourceNotice = new MissingSourceNotice(mSkeleton ? static_cast<QWidget *>(mSkeleton) : mGlNote);
    connect(mSourceNotice, &MissingSourceNotice::locateRequested, mActions->locateSource, &QAction::trigger);
    pl->addWidget(mTransport);
    addActions(mTransport->transportActions());

    auto makeDock = [this](const char *name, QWidget *w, Qt::DockWidgetArea area) {
        auto *d = new QDockWidget(this);
        d->setObjectName(QLatin1String(name));
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    mPlayerDock = makeDock("playerDock", player, Qt::TopDockWidgetArea);
    mPlayerDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    mChartPanel = new SignalChartPanel(this);
    mChartDock = makeDock("signalChartDock", mChartPanel, Qt::BottomDockWidgetArea);
    mTakesPanel = new TakesPanel(this);
    mTakes = mTakesPanel->view();
    mTakes->setProject(mDocuments->project());
    mTakesDock = makeDock("takesDock", mTakesPanel, Qt::LeftDockWidgetArea);
    mDetection = new DetectionPanel(this);
    mDetectionDock = makeDock("detectionDock", mDetection, Qt::LeftDockWidgetArea);
    mClipsPanel = new ClipsPanel(this);
    mClipList = mClipsPanel->view();
    mClipList->labelDelegate()->setVocabularyProvider(
        [this] { return mDocuments->project()->labelVocabulary(); });
    mClipsDock = makeDock("clipsDock", mClipsPanel, Qt::RightDockWidgetArea);
    mMakeLoop = new MakeLoopController(chart(), mPlayback, mClipList, this);
    mReview = new ReviewController(chart(), mPlayback, this);
    mChartPanel->addBanner(mReview->bar());
    mUndoView = new QUndoView(mDocuments->project()->undoGroup(), this);
    mUndoView->setObjectName(QStringLiteral("undoView"));
    mHistoryDock = makeDock("historyDock", mUndoView, Qt::RightDockWidgetArea);
    // Ground truth is view state of the window, not part of the project.
    mGroundTruth = new GroundTruthController(this, this);
    mTruthMarkers = new TruthMarkers(chart());
    mGroundTruthPanel = new GroundTruthPanel(mGroundTruth, this);
    mGroundTruthDock = makeDock("groundTruthDock", mGroundTruthPanel, Qt::LeftDockWidgetArea);
    // Find similar motions: the panel tells which take/range to open, the window opens it.
    mSimilarity = new SimilarityPanel(this);
    mSimilarity->setProject(mDocuments->project());
    mSimilarityDock = makeDock("similarityDock", mSimilarity, Qt::RightDockWidgetArea);
    connect(mSimilarity, &SimilarityPanel::message, this, [this](const QString &text) { statusBar()->showMessage(text, 5000); });
    connect(mSimilarity, &SimilarityPanel::matchActivated, this, [this](int take, int first, int last) {
        if (MotionDocument *doc = mDocuments->project()->take(take)) {
            mDocuments->setCurrentDocument(doc);
            mPlayback->setRange(first, last);
            mPlayback->setFrame(first);
            chart()->setPlayheadFrame(first);
            chart()->setSelectedRange(first, last);
        }
    });

    setCorner(Qt::BottomLeftCorner, Qt::BottomDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
    setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
    splitDockWidget(mTakesDock, mDetectionDock, Qt::Vertical);
    splitDockWidget(mClipsDock, mHistoryDock, Qt::Vertical);
    tabifyDockWidget(mDetectionDock, mGroundTruthDock);
    // With the clips (the taller half of the right column), so its results have room.
    tabifyDockWidget(mClipsDock, mSimilarityDock);
    mClipsDock->raise();
    mHistoryDock->raise();
    mDetectionDock->raise();
    resizeDocks({mTakesDock, mClipsDock}, {380, 380}, Qt::Horizontal);
    resizeDocks({mChartDock}, {330}, Qt::Vertical);
    resizeDocks({mTakesDock, mDetectionDock}, {300, 220}, Qt::Vertical);
    resizeDocks({mClipsDock, mHistoryDock}, {440, 110}, Qt::Vertical);
    mDefaultSizes = new DefaultDockSizes(this, {mPlayerDock, mChartDock, mTakesDock, mDetectionDock, mClipsDock, mHistoryDock}, mTakes);
    // The main window needs a central widget for sensible resizing; the player dock
    // takes the top area, so the central one is an empty widget of no height. Its width
    // is free: the player above it takes the width the side columns leave, instead of
    // staying at its minimum while the columns share the rest.
    auto *central = new QWidget(this);
    central->setObjectName(QStringLiteral("centralPlaceholder"));
    central->setMaximumHeight(0);
    setCentralWidget(central);
}

void MainWindow::createToolBar()
{
    mToolBar = addToolBar(QString());
    mToolBar->setObjectName(QStringLiteral("mainToolBar"));
    mToolBar->setIconSize(QSize(20, 20));
    mToolBar->setMovable(false);
    mToolBar->addAction(mActions->newProject);
    mToolBar->addAction(mActions->openTakes);
    mToolBar->addAction(mActions->openProject);
    mToolBar->addAction(mActions->save);
    mToolBar->addSeparator();
    mToolBar->addAction(mActions->undo);
    mToolBar->addAction(mActions->redo);
    mToolBar->addSeparator();
    mToolBar->addAction(mActions->insertCut);
    mToolBar->addAction(mActions->deleteCut);
    mToolBar->addAction(mActions->confirmCut);
    mToolBar->addAction(mActions->previousCut);
    mToolBar->addAction(mActions->nextCut);
    mToolBar->addSeparator();
    // Export: a click exports the current take; the arrow offers the selected clip and all takes.
    auto *exportButton = new QToolButton(mToolBar);
    exportButton->setObjectName(QStringLiteral("exportToolButton"));
    exportButton->setDefaultAction(mActions->exportClips);
    exportButton->setPopupMode(QToolButton::MenuButtonPopup);
    exportButton->setToolButtonStyle(mToolBar->toolButtonStyle());
    connect(mToolBar, &QToolBar::toolButtonStyleChanged, exportButton, &QToolButton::setToolButtonStyle);
    auto *exportMenu = new QMenu(exportButton);
    exportMenu->setObjectName(QStringLiteral("exportMenu"));
    exportMenu->addAction(mActions->exportClips);
    exportMenu->addAction(mActions->exportSelectedClip);
    exportMenu->addAction(mActions->exportAllTakes);
    exportButton->setMenu(exportMenu);
    mToolBar->addWidget(exportButton);
}

void MainWindow::createMenus()
{
    mFileMenu = menuBar()->addMenu(QString());
    mFileMenu->setObjectName(QStringLiteral("fileMenu"));
    mFileMenu->addAction(mActions->newProject);
    mFileMenu->addAction(mActions->openTakes);
    mFileMenu->addAction(mActions->openProject);
    mRecentMenu = mFileMenu->addMenu(QString());
    mRecentMenu->setObjectName(QStringLiteral("recentMenu"));
    mFileMenu->addSeparator();
    mFileMenu->addAction(mActions->save);
    mFileMenu->addAction(mActions->saveAs);
    mFileMenu->addAction(mActions->closeProject);
    mFileMenu->addSeparator();
    mFileMenu->addAction(mActions->exportClips);
    mFileMenu->addAction(mActions->exportSelectedClip);
    mFileMenu->addAction(mActions->exportAllTakes);
    mFileMenu->addSeparator();
    mFileMenu->addAction(mActions->importGroundTruth);
    mFileMenu->addAction(mActions->clearGroundTruth);
    mFileMenu->addSeparator();
    mFileMenu->addAction(mActions->quit);

    mEditMenu = menuBar()->addMenu(QString());
    mEditMenu->setObjectName(QStringLiteral("editMenu"));
    mEditMenu->addAction(mActions->undo);
    mEditMenu->addAction(mActions->redo);
    mEditMenu->addSeparator();
    mEditMenu->addAction(mActions->insertCut);
    mEditMenu->addAction(mActions->markCut);
    mEditMenu->addAction(mActions->deleteCut);
    mEditMenu->addAction(mActions->confirmCut);
    mEditMenu->addAction(mActions->previousCut);
    mEditMenu->addAction(mActions->nextCut);
    mEditMenu->addSeparator();
    mFindSimilarAction = mEditMenu->addAction(QString());
    mFindSimilarAction->setObjectName(QStringLiteral("findSimilarMotions"));
    connect(mFindSimilarAction, &QAction::triggered, this, [this] {
        mSimilarityDock->show();
        mSimilarityDock->raise();
        mSimilarity->findSimilar();
    });
    mFindClipsAction = mEditMenu->addAction(QString());
    mFindClipsAction->setObjectName(QStringLiteral("findClipsByLabel"));
    mFindClipsAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L));
    connect(mFindClipsAction, &QAction::triggered, this, &MainWindow::showLibraryClips);
    mEditMenu->addSeparator();
    mEditMenu->addAction(mActions->preferences);

    mTakeMenu = menuBar()->addMenu(QString());
    mTakeMenu->setObjectName(QStringLiteral("takeMenu"));
    mTakeMenu->addAction(mReview->action());
    mTakeMenu->addSeparator();
    mTakeMenu->addAction(mActions->boneMapping);
    mTakeMenu->addAction(mActions->locateSource);
    mTakeMenu->addSeparator();
    mTakeMenu->addAction(mActions->nextTakeToReview);

    mClipMenu = menuBar()->addMenu(QString());
    mClipMenu->setObjectName(QStringLiteral("clipMenu"));
    mClipMenu->addAction(mMakeLoop->action());

    mViewMenu = menuBar()->addMenu(QString());
    mViewMenu->setObjectName(QStringLiteral("viewMenu"));
    mViewMenu->addAction(chart()->fitAllAction());
    mViewMenu->addAction(chart()->rawSignalAction());
    mViewMenu->addAction(chart()->boneAnglesAction());
    mViewMenu->addAction(chart()->snapAction());
    mViewMenu->addAction(chart()->showRejectedAction());
    mViewMenu->addAction(mActions->showGroundTruth);
    mViewMenu->addSeparator();
    mViewMenu->addAction(mActions->frameSkeleton);
    mViewMenu->addSeparator();
    mViewMenu->addAction(mActions->proposalStats);
    mViewMenu->addSeparator();
    mPanelsMenu = mViewMenu->addMenu(QString());
    mPanelsMenu->setObjectName(QStringLiteral("panelsMenu"));
    for (QDockWidget *d : {mPlayerDock, mChartDock, mClipsDock, mTakesDock, mDetectionDock, mGroundTruthDock, mHistoryDock,
                           mSimilarityDock})
        mPanelsMenu->addAction(d->toggleViewAction());
    mViewMenu->addAction(mActions->resetLayout);
    mViewMenu->addSeparator();
    mViewMenu->addMenu(new LanguageMenu(mViewMenu)); // retranslates itself

    mPlaybackMenu = menuBar()->addMenu(QString());
    mPlaybackMenu->setObjectName(QStringLiteral("playbackMenu"));
    mPlaybackMenu->addActions(mTransport->transportActions());

    mHelpMenu = menuBar()->addMenu(QString());
    mHelpMenu->setObjectName(QStringLiteral("helpMenu"));
    mHelpMenu->addAction(mActions->userGuide);
    mHelpMenu->addAction(mActions->keyboardShortcuts);
    mHelpMenu->addSeparator();
    mHelpMenu->addAction(mActions->about);
    mHelpMenu->addAction(mActions->aboutQt);
    rebuildRecentMenu();
}

void MainWindow::createStatusBar()
{
    mStatusFrame = new QLabel(this);
    mStatusTime = new QLabel(this);
    mStatusClip = new QLabel(this);
    mStatusClip->setMinimumWidth(180);
    statusBar()->addPermanentWidget(new LibraryProgress(mProposer, this));
    auto *analysis = new AnalysisProgress(mDocuments->takeLoader(), this);
    connect(mDocuments, &DocumentController::projectReplaced, analysis, &AnalysisProgress::reset);
    statusBar()->addPermanentWidget(analysis);
    mStatusCut = new QLabel(this);
    mStatusCut->setObjectName(QStringLiteral("statusCut"));
    statusBar()->addPermanentWidget(mStatusCut);
    statusBar()->addPermanentWidget(mStatusClip);
    statusBar()->addPermanentWidget(mStatusFrame);
    statusBar()->addPermanentWidget(mStatusTime);
}

void MainWindow::connectActions()
{
    DocumentController *dc = mDocuments;
    connect(mActions->newProject, &QAction::triggered, dc, &DocumentController::newProject);
    connect(mActions->openTakes, &QAction::triggered, dc, &DocumentController::openTakesDialog);
    connect(mActions->openProject, &QAction::triggered, dc, &DocumentController::openProjectDialog);
    connect(mActions->save, &QAction::triggered, dc, &DocumentController::save);
    connect(mActions->saveAs, &QAction::triggered, dc, &DocumentController::saveAs);
    connect(mActions->closeProject, &QAction::triggered, dc, &DocumentController::closeProject);
    connect(dc, &DocumentController::projectReplaced, this, &MainWindow::updateActions);
    connect(mActions->quit, &QAction::triggered, this, &QWidget::close);
    connect(mActions->exportClips, &QAction::triggered, this, [this] { exportClips(false); });
    connect(mActions->exportSelectedClip, &QAction::triggered, this, [this] { exportClips(true); });
    connect(mActions->exportAllTakes, &QAction::triggered, dc, &DocumentController::exportProjectDialog);
    connect(dc->project(), &Project::takeAdded, this, &MainWindow::updateActions);
    connect(dc->project(), &Project::takeRemoved, this, &MainWindow::updateActions);
    connect(mActions->insertCut, &QAction::triggered, chart(), &SignalChart::insertCutAtPlayhead);
    connect(mActions->markCut, &QAction::triggered, this, &MainWindow::markCutWhileWatching);
    connect(mActions->deleteCut, &QAction::triggered, chart(), &SignalChart::removeSelectedCut);
    connect(mActions->confirmCut, &QAction::triggered, chart(), &SignalChart::confirmSelectedCut);
    connect(mActions->previousCut, &QAction::triggered, chart(), &SignalChart::jumpToPreviousCut);
    connect(mActions->nextCut, &QAction::triggered, chart(), &SignalChart::jumpToNextCut);
    connect(mActions->preferences, &QAction::triggered, this, &MainWindow::showPreferences);
    connect(mActions->boneMapping, &QAction::triggered, this, &MainWindow::showBoneMapping);
    connect(mActions->locateSource, &QAction::triggered, dc, &DocumentController::locateSourceDialog);
    connect(mActions->keyboardShortcuts, &QAction::triggered, this, [this] {
        ShortcutsDialog dialog(findChildren<QAction *>(), this);
        dialog.exec();
    });
    connect(mActions->userGuide, &QAction::triggered, this, &MainWindow::showUserGuide);
    connect(mActions->resetLayout, &QAction::triggered, this, &MainWindow::resetLayout);
    connect(mActions->proposalStats, &QAction::triggered, this, [this, dc] {
        if (!mProposalStats) {
            mProposalStats = new ProposalStatsDialog(dc->project(), this);
            mProposalStats->setProposer(mProposer);
            connect(mProposalStats, &ProposalStatsDialog::takeActivated, dc, &DocumentController::setCurrentDocument);
        }
        mProposalStats->show();
        mProposalStats->raise();
        mProposalStats->activateWindow();
    });
    if (mSkeleton)
        connect(mActions->frameSkeleton, &QAction::triggered, mSkeleton, &SkeletonView::frameAll);
    else
        mActions->frameSkeleton->setEnabled(false);
    connect(mActions->about, &QAction::triggered, this, [this] { showAboutDialog(this); });
    connect(mActions->aboutQt, &QAction::triggered, qApp, &QApplication::aboutQt);
    connect(mActions->clearRecent, &QAction::triggered, dc, &DocumentController::clearRecentFiles);
    connect(chart()->snapAction(), &QAction::toggled, &Preferences::instance(), &Preferences::setSnapping);
    connect(chart()->showRejectedAction(), &QAction::toggled, &Preferences::instance(), &Preferences::setShowRejected);
    connect(mActions->importGroundTruth, &QAction::triggered, mGroundTruth, &GroundTruthController::importDialog);
    connect(mGroundTruth, &GroundTruthController::truthImported, mGroundTruthDock, &QWidget::raise);
    connect(mActions->clearGroundTruth, &QAction::triggered, mGroundTruth, &GroundTruthController::clearCurrent);
    connect(mActions->showGroundTruth, &QAction::toggled, mGroundTruth, &GroundTruthController::setMarkersVisible);
    connect(mGroundTruth, &GroundTruthController::markersVisibleChanged, mTruthMarkers, &TruthMarkers::setMarkersShown);
    connect(mGroundTruth, &GroundTruthController::truthChanged, this, [this] {
        mTruthMarkers->setTruth(mGroundTruth->currentTruth());
        updateActions();
    });
    connect(mGroundTruth, &GroundTruthController::statusMessage, this, [this](const QString &m) { showStatus(m); });

    connect(dc, &DocumentController::currentDocumentChanged, this, &MainWindow::onCurrentDocumentChanged);
    connect(dc, &DocumentController::recentFilesChanged, this, &MainWindow::rebuildRecentMenu);
    connect(dc, &DocumentController::statusMessage, this, [this](const QString &m) { showStatus(m); });
    connect(dc, &DocumentController::projectReplaced, this, &MainWindow::updateTitle);
    connect(dc, &DocumentController::readOnlyChanged, this, &MainWindow::updateTitle);
    connect(dc->project(), &Project::modifiedChanged, this, &MainWindow::updateTitle);
    connect(dc->project(), &Project::pathChanged, this, &MainWindow::updateTitle);
    connect(mTakes, &TakesView::currentTakeChanged, dc, &DocumentController::setCurrentDocument);
    connect(mActions->nextTakeToReview, &QAction::triggered, this, [this] {
        if (MotionDocument *next = mTakes->nextTakeToReview())
            mDocuments->setCurrentDocument(next);
        else
            showStatus(mTakes->filterProxy()->filterText().trimmed().isEmpty()
                           ? tr("No take is left to review: every take is curated or its file is missing.")
                           : tr("No take the filter shows is left to review."));
    });

    auto status = [this](const QString &m) { showStatus(m); };
    connect(chart(), &SignalChart::statusMessage, this, status);
    connect(mClipList, &ClipListView::statusMessage, this, status);
    connect(mMakeLoop, &MakeLoopController::statusMessage, this, status);
    connect(mReview, &ReviewController::statusMessage, this, status);
    connect(mDetection, &DetectionPanel::statusMessage, this, status);
    connect(mClipsPanel, &ClipsPanel::statusMessage, this, status);
    // New takes learn from the project's curated takes; an opened project shows what was saved.
    mDetection->setLibraryProposer(mProposer);
    connect(dc, &DocumentController::takeOpened, mProposer, &LibraryProposer::takeOpened);
    connect(dc, &DocumentController::projectReplaced, mProposer, &LibraryProposer::resetBaseline);
    connect(mProposer, &LibraryProposer::message, this, status);

    connect(mPlayback, &PlaybackController::frameChanged, this, &MainWindow::onFrameChanged);
    connect(chart(), &SignalChart::playheadScrubbed, mPlayback, &PlaybackController::setFrame);
    connect(chart(), &SignalChart::clipSelected, this, [this](int i) { selectClip(i, false); });
    connect(chart(), &SignalChart::selectedCutChanged, this, &MainWindow::updateCutStatus);
    // A frame range selected on the chart is a similarity query just as a selected clip is.
    connect(chart(), &SignalChart::rangeSelected, this, [this](int first, int last) {
        if (mDocument)
            mSimilarity->setQuery(mDocuments->project()->indexOf(mDocument), first, last);
    });
    connect(chart(), &SignalChart::findSimilarRequested, this, [this](int first, int last) {
        if (!mDocument)
            return;
        mSimilarity->setQuery(mDocuments->project()->indexOf(mDocument), first, last);
        mSimilarityDock->show();
        mSimilarityDock->raise();
        mSimilarity->findSimilar();
    });
    connect(mClipList, &ClipListView::clipSelected, this, [this](int i) { selectClip(i, true); });
    connect(mClipList, &ClipListView::playRequested, this, [this](int i) {
        if (mDocument && i >= 0 && i < mDocument->clipCount()) {
            selectClip(i, false);
            const Clip c = mDocument->clip(i);
            mPlayback->playRange(c.first, c.last);
        }
    });
}

void MainWindow::retranslateUi()
{
    mActions->retranslate();
    mFileMenu->setTitle(tr("&File"));
    mRecentMenu->setTitle(tr("Open &Recent"));
    mEditMenu->setTitle(tr("&Edit"));
    mTakeMenu->setTitle(tr("&Take"));
    mClipMenu->setTitle(tr("&Clip"));
    mMakeLoop->retranslate();
    mReview->retranslate();
    mViewMenu->setTitle(tr("&View"));
    mPanelsMenu->setTitle(tr("P&anels"));
    mPlaybackMenu->setTitle(tr("&Playback"));
    mHelpMenu->setTitle(tr("&Help"));
    mToolBar->setWindowTitle(tr("Main Toolbar"));
    mPlayerDock->setWindowTitle(tr("Player"));
    mChartDock->setWindowTitle(tr("Signal"));
    mClipsDock->setWindowTitle(tr("Clips"));
    mTakesDock->setWindowTitle(tr("Takes"));
    mDetectionDock->setWindowTitle(tr("Detection"));
    mHistoryDock->setWindowTitle(tr("History"));
    mGroundTruthDock->setWindowTitle(tr("Ground Truth"));
    mSimilarityDock->setWindowTitle(tr("Similar Motions"));
    mFindSimilarAction->setText(tr("Find Similar Motions"));
    mFindClipsAction->setText(tr("Find Clips by &Label\u2026"));
    mFindClipsAction->setToolTip(tr("List every clip of the project with a label, across all takes: show, play or export them"));
    mUndoView->setEmptyLabel(tr("<opened take>"));
    if (mGlNote)
        mGlNote->setText(tr("The 3D view is not available: %1.\n\nThe signal chart, the clips and playback work as usual.")
                             .arg(openGlUnavailableReason()));
    updateTitle();
    updateStatus();
    rebuildRecentMenu();
}

void MainWindow::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QMainWindow::changeEvent(event);
}

void MainWindow::restoreLayout()
{
    QSettings settings;
    const QByteArray geometry = settings.value(QStringLiteral("mainWindow/geometry")).toByteArray();
    if (geometry.isEmpty() || !restoreGeometry(geometry)) {
        const QRect avail = screen() ? screen()->availableGeometry() : QRect(0, 0, 1600, 1000);
        resize(avail.size().boundedTo(QSize(1920, 1200)));
        move(avail.topLeft());
    }
    // A layout saved by a build with other docks (or other default sizes) is ignored: the
    // default arrangement is better than a stale one that squeezes the newer docks.
    if (!restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray(), kLayoutVersion))
        mDefaultSizes->apply();
}

void MainWindow::resetLayout()
{
    restoreState(mDefaultState, kLayoutVersion);
    for (QDockWidget *d : {mPlayerDock, mChartDock, mClipsDock, mTakesDock, mDetectionDock, mGroundTruthDock, mHistoryDock, mSimilarityDock})
        d->show();
    mDefaultSizes->apply();
}

void MainWindow::rebuildRecentMenu()
{
    if (!mRecentMenu)
        return;
    mRecentMenu->clear();
    const QStringList files = mDocuments->recentFiles();
    int n = 0;
    for (const QString &f : files) {
        ++n;
        QAction *a = mRecentMenu->addAction(tr("&%1 %2").arg(n).arg(QFileInfo(f).fileName()));
        a->setToolTip(f);
        connect(a, &QAction::triggered, this, [this, f] { openPaths({f}); });
    }
    if (files.isEmpty())
        mRecentMenu->addAction(tr("(none)"))->setEnabled(false);
    mRecentMenu->addSeparator();
    mRecentMenu->addAction(mActions->clearRecent);
    mActions->clearRecent->setEnabled(!files.isEmpty());
}

void MainWindow::updateTitle()
{
    Project *p = mDocuments->project();
    QString name = p->path().isEmpty() ? tr("Untitled") : QFileInfo(p->path()).completeBaseName();
    if (mDocuments->isReadOnly())
        name = tr("%1 (read-only)", "window title: a project another window has open").arg(name);
    if (mDocument)
        setWindowTitle(tr("%1[*] \u2013 %2 \u2013 MocapCut").arg(name, mDocument->name()));
    else
        setWindowTitle(tr("%1[*] \u2013 MocapCut").arg(name));
    setWindowModified(p->isModified());
}

void MainWindow::markCutWhileWatching()
{
    if (!mDocument)
        return;
    // While playing, the change the user reacted to was a reaction time ago; paused, it is
    // where the playhead stands.
    const double reaction = mPlayback->isPlaying() ? Preferences::instance().reactionSeconds() : 0.0;
    int frame = -1;
    const EditResult r = mDocument->markCutWhileWatching(mPlayback->currentFrame(), reaction, chart()->snapping(), &frame);
    if (r.ok() && !r.notice.isEmpty())
        showStatus(r.notice);  // the cut cleared a loop range: worth more than the frame
    else if (r.ok())
        statusBar()->showMessage(tr("Marked a cut at frame %1").arg(frame), 3000);
    else
        statusBar()->showMessage(r.reason, 5000);
}

LibraryClipsDialog *MainWindow::libraryClipsDialog() const
{
    return mLibraryClips;
}

void MainWindow::showLibraryClips()
{
    if (!mLibraryClips) {
        mLibraryClips = new LibraryClipsDialog(mDocuments->project(), this);
        connect(mLibraryClips, &LibraryClipsDialog::clipActivated, this, [this](int take, int clip) { showLibraryClip(take, clip, false); });
        connect(mLibraryClips, &LibraryClipsDialog::playRequested, this, [this](int take, int clip) { showLibraryClip(take, clip, true); });
        connect(mLibraryClips, &LibraryClipsDialog::exportRequested, mDocuments, &DocumentController::exportLibraryClipsDialog);
    }
    // The label of the clip being looked at is the likeliest question ("all of these").
    if (mLibraryClips->label().isEmpty() && mDocument) {
        const int clip = chart()->selectedClip() >= 0 ? chart()->selectedClip() : mDocument->clipAt(mPlayback->currentFrame());
        if (clip >= 0)
            mLibraryClips->setLabel(mDocument->clip(clip).label);
    }
    mLibraryClips->refresh();
    mLibraryClips->show();
    mLibraryClips->raise();
    mLibraryClips->activateWindow();
}

void MainWindow::showLibraryClip(int take, int clip, bool play)
{
    MotionDocument *doc = mDocuments->project()->take(take);
    if (!doc)
        return;
    if (doc != mDocument)
        mDocuments->setCurrentDocument(doc);
    if (clip < 0 || clip >= doc->clipCount())
        return;
    selectClip(clip, true);
    const Clip c = doc->clip(clip);
    const int first = c.hasLoop() ? c.loop.first : c.first;
    const int last = c.hasLoop() ? c.loop.last : c.last;
    chart()->setVisibleRange(first - 0.1 * c.frameCount(), last + 0.1 * c.frameCount());
    if (play)
        mPlayback->playRange(first, last); // what export writes: the loop range when there is one
}

void MainWindow::updateActions()
{
    const bool hasDoc = mDocument && mDocument->frameCount() > 0;
    for (QAction *a : {mActions->insertCut, mActions->markCut, mActions->deleteCut, mActions->confirmCut, mActions->previousCut,
                       mActions->nextCut, mActions->exportClips, mActions->exportSelectedClip})
        a->setEnabled(hasDoc);
    mActions->importGroundTruth->setEnabled(hasDoc);
    mActions->exportAllTakes->setEnabled(mDocuments->project()->takeCount() > 0);
    mActions->closeProject->setEnabled(mDocuments->project()->takeCount() > 0 || !mDocuments->project()->path().isEmpty());
    mFindClipsAction->setEnabled(mDocuments->project()->takeCount() > 0);
    mActions->boneMapping->setEnabled(mDocument && mDocument->motion().frameCount() > 0);
    mActions->locateSource->setEnabled(mDocument && mDocument->sourceState() != SourceState::Ok);
    mActions->clearGroundTruth->setEnabled(mGroundTruth->currentTruth() != nullptr);
    for (QAction *a : mTransport->transportActions())
        a->setEnabled(hasDoc);
}

void MainWindow::showStatus(const QString &text)
{
    // Long enough to read: a proposal's summary runs to two or three sentences. A CJK character
    // counts as a short word.
    int weight = 0;
    for (const QChar c : text)
        weight += c.unicode() >= 0x2E80 ? 3 : 1;
    statusBar()->showMessage(text, std::clamp(weight * 60, 6000, 20000));
}

void MainWindow::onCurrentDocumentChanged(MotionDocument *doc)
{
    for (const auto &c : std::as_const(mDocConnections))
        disconnect(c);
    mDocConnections.clear();
    mDocument = doc;
    chart()->setDocument(doc);
    mClipsPanel->setDocument(doc);
    mMakeLoop->setDocument(doc);
    mReview->setDocument(doc);
    mSourceNotice->setDocument(doc);
    mDetection->setDocument(doc);
    mTakes->setCurrentDocument(doc);
    mGroundTruth->setCurrentDocument(doc);
    auto showTake = [this] {
        if (mSkeleton && mDocument && mDocument->motion().frameCount() > 0) {
            const auto &features = mDocument->features();
            mSkeleton->setTake(mDocument->skeleton(), &mDocument->motion(), mDocument->take().upAxis,
                               features ? features->boneMap : BoneMap{});
        } else if (mSkeleton) {
            mSkeleton->clear();
        }
        mPlayback->setTake(mDocument ? mDocument->frameCount() : 0, mDocument ? mDocument->frameTime() : 0.0);
        onFrameChanged(mPlayback->currentFrame());
    };
    showTake();
    if (doc) {
        mDocConnections << connect(doc, &MotionDocument::reset, this, showTake);
        mDocConnections << connect(doc, &MotionDocument::cutsChanged, this, [this] {
            selectClip(chart()->selectedClip(), false);
            updateStatus();
        });
        mDocConnections << connect(doc, &MotionDocument::clipLabelChanged, this, &MainWindow::updateStatus);
        mDocConnections << connect(doc, &MotionDocument::nameChanged, this, &MainWindow::updateTitle);
        mDocConnections << connect(doc, &MotionDocument::sourceStateChanged, this, &MainWindow::updateActions);
        // A new bone map recolours the feature bones; the camera stays where the user put it.
        mDocConnections << connect(doc, &MotionDocument::featuresChanged, this, [this] {
            if (mSkeleton && mDocument && mDocument->features())
                mSkeleton->setBoneColours(mDocument->skeleton(), mDocument->features()->boneMap);
        });
    }
    updateActions();
    updateTitle();
}

void MainWindow::selectClip(int index, bool seekToStart)
{
    if (!mDocument || index < 0 || index >= mDocument->clipCount()) {
        chart()->setSelectedClip(-1);
        mClipList->setCurrentClip(-1);
        mPlayback->setRange(-1, -1);
        return;
    }
    chart()->setSelectedClip(index);
    mClipList->setCurrentClip(index);
    const Clip c = mDocument->clip(index);
    mPlayback->setRange(c.first, c.last);
    mSimilarity->setQuery(mDocuments->project()->indexOf(mDocument), c.first, c.last);
    if (seekToStart) {
        mPlayback->setFrame(c.first);
        chart()->setPlayheadFrame(c.first);
    }
}

void MainWindow::onFrameChanged(int frame)
{
    chart()->setPlayheadFrame(frame);
    if (mSkeleton)
        mSkeleton->setFrame(frame);
    int before = -1, after = -1;
    if (mDocument && mDocument->cutCount() > 0) {
        // Ghost poses around the cut under the playhead (within 0.3 s) help judge the cut.
        const int window = std::max(1, int(std::lround(0.3 / mDocument->frameTime())));
        const CutList &cuts = mDocument->cutList();
        const int i = cuts.lowerBound(frame - window);
        if (i < cuts.cutCount() && std::abs(cuts.cut(i).frame - frame) <= window) {
            const int c = cuts.cut(i).frame;
            before = std::max(0, c - window);
            after = std::min(mDocument->frameCount() - 1, c + window);
        }
    }
    if (mSkeleton)
        mSkeleton->setGhostFrames(before, after);
    updateStatus();
}

void MainWindow::updateCutStatus()
{
    if (!mStatusCut)
        return;
    const int frame = mDocument ? chart()->selectedCutFrame() : -1;
    const int index = frame >= 0 ? mDocument->indexOfCut(frame) : -1;
    if (index < 0) {
        mStatusCut->clear();
        return;
    }
    const bool confirmed = mDocument->cut(index).isConfirmed();
    mStatusCut->setText(confirmed ? tr("Selected: cut %1 of %2 at frame %3 (confirmed)").arg(index + 1).arg(mDocument->cutCount()).arg(frame)
                                  : tr("Selected: cut %1 of %2 at frame %3 (candidate)").arg(index + 1).arg(mDocument->cutCount()).arg(frame));
}

void MainWindow::updateStatus()
{
    updateCutStatus();
    if (!mStatusFrame)
        return;
    if (!mDocument || mDocument->frameCount() == 0) {
        mStatusFrame->setText(tr("No take"));
        mStatusTime->clear();
        mStatusClip->clear();
        return;
    }
    const int frame = mPlayback->currentFrame();
    // The same convention as the transport and the Takes list: frames from 0, total = number of frames.
    mStatusFrame->setText(tr("Frame %1 of %2").arg(frame).arg(mDocument->frameCount()));
    mStatusTime->setText(tr("%1 s").arg(frame * mDocument->frameTime(), 0, 'f', 3));
    const int clip = mDocument->clipAt(frame);
    if (clip >= 0) {
        const QString label = mDocument->clip(clip).label;
        mStatusClip->setText(label.isEmpty() ? tr("Clip %1 of %2").arg(clip + 1).arg(mDocument->clipCount())
                                             : tr("Clip %1 of %2: %3").arg(clip + 1).arg(mDocument->clipCount()).arg(label));
    } else {
        mStatusClip->clear();
    }
}

bool MainWindow::openPaths(const QStringList &paths)
{
    return mDocuments->openPaths(paths);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!mDocuments->maybeSave()) {
        event->ignore();
        return;
    }
    mPlayback->pause();
    QSettings settings;
    settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), saveState(kLayoutVersion));
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    const QMimeData *mime = event->mimeData();
    if (!mime->hasUrls())
        return;
    for (const QUrl &url : mime->urls()) {
        const QString path = url.toLocalFile();
        // A folder opens every take below it (DocumentController::openPaths).
        if (DocumentController::isTakePath(path) || DocumentController::isProjectPath(path) || QFileInfo(path).isDir()) {
            event->acceptProposedAction();
            return;
        }
    }
}

void MainWindow::dropEvent(QDropEvent *event)
{
    QStringList paths;
    for (const QUrl &url : event->mimeData()->urls())
        if (url.isLocalFile())
            paths << url.toLocalFile();
    event->acceptProposedAction();
    // Open after the drop returns so the drag source is not kept waiting by a progress dialog.
    QMetaObject::invokeMethod(this, [this, paths] { openPaths(paths); }, Qt::QueuedConnection);
}

void MainWindow::showBoneMapping()
{
    if (!mDocument || mDocument->motion().frameCount() == 0)
        return;
    BoneMappingDialog dialog(mDocument, mSkeleton, this);
    dialog.exec();
}

UserGuideWindow *MainWindow::showUserGuide()
{
    if (!mUserGuide)
        mUserGuide = new UserGuideWindow(this);
    mUserGuide->showGuide();
    mUserGuide->show();
    mUserGuide->raise();
    mUserGuide->activateWindow();
    return mUserGuide;
}

void MainWindow::showPreferences()
{
    // The dialog writes Preferences on OK; everything that depends on them follows its signals.
    PreferencesDialog dialog(this);
    dialog.exec();
}

void MainWindow::exportClips(bool selectedOnly)
{
    if (selectedOnly) {
        int clip = chart()->selectedClip();
        if (clip < 0 && mDocument)
            clip = mDocument->clipAt(mPlayback->currentFrame()); // the clip under the playhead
        mDocuments->exportClipDialog(clip);
    } else {
        mDocuments->exportClipsDialog();
    }
}

void MainWindow::offerAutosaveRecovery()
{
    mDocuments->offerRecovery();
}

} // namespace mocapcut
