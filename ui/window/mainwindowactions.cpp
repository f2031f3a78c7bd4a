// SPDX-License-Identifier: GPL-3.0-or-later
#include "mainwindowactions.h"

#include "commands/commandtext.h"
#include "icons.h"

#include <QAction>
#include <QUndoGroup>
#include <QUndoStack>

namespace mocapcut {

namespace {

// QUndoGroup's own undo/redo actions keep the "Undo %1" prefix of the language they were
// created in; these texts follow a language switch (see retranslate()).
void setUndoText(QAction *action, bool redo, const QString &command)
{
    // What the action is, without the command it would undo now (Help > Keyboard Shortcuts).
    action->setProperty("shortcutName", redo ? MainWindowActions::tr("&Redo") : MainWindowActions::tr("&Undo"));
    if (command.isEmpty())
        action->setText(redo ? MainWindowActions::tr("&Redo") : MainWindowActions::tr("&Undo"));
    else
        action->setText((redo ? MainWindowActions::tr("&Redo %1") : MainWindowActions::tr("&Undo %1")).arg(command));
}

} // namespace

MainWindowActions::MainWindowActions(QUndoGroup *undoGroup, QObject *parent)
    : QObject(parent)
    , mUndoGroup(undoGroup)
{
    auto make = [this](const char *name, const char *icon, const QList<QKeySequence> &keys) {
        auto *a = new QAction(this);
        a->setObjectName(QLatin1String(name));
        if (icon)
            a->setIcon(uiIcon(icon));
        a->setShortcuts(keys);
        return a;
    };
    newProject = make("actionNewProject", "new-project", QKeySequence::keyBindings(QKeySequence::New));
    openTakes = make("actionOpenTakes", "open-take", QKeySequence::keyBindings(QKeySequence::Open));
    openProject = make("actionOpenProject", "open-project", {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O)});
    save = make("actionSave", "save", QKeySequence::keyBindings(QKeySequence::Save));
    // Qt's Save As binding is empty on plain X11 (no desktop theme): Ctrl+Shift+S everywhere.
    QList<QKeySequence> saveAsKeys = QKeySequence::keyBindings(QKeySequence::SaveAs);
    if (!saveAsKeys.contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)))
        saveAsKeys.append(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    saveAs = make("actionSaveAs", nullptr, saveAsKeys);
    // As Save As: the platform's keys where it has them, and the common ones everywhere.
    const auto withKey = [](QKeySequence::StandardKey standard, const QKeySequence &common) {
        QList<QKeySequence> keys = QKeySequence::keyBindings(standard);
        if (!keys.contains(common))
            keys.append(common);
        return keys;
    };
    closeProject = make("actionCloseProject", nullptr, withKey(QKeySequence::Close, QKeySequence(Qt::CTRL | Qt::Key_W)));
    exportClips = make("actionExportClips", "export", {QKeySequence(Qt::CTRL | Qt::Key_E)});
    exportSelectedClip = make("actionExportSelectedClip", nullptr, {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E)});
    exportAllTakes = make("actionExportAllTakes", nullptr, {QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_E)});
    importGroundTruth = make("actionImportGroundTruth", nullptr, {});
    clearGroundTruth = make("actionClearGroundTruth", nullptr, {});
    showGroundTruth = make("actionShowGroundTruth", nullptr, {});
    showGroundTruth->setCheckable(true);
    showGroundTruth->setChecked(true);
    quit = make("actionQuit", nullptr, QKeySequence::keyBindings(QKeySequence::Quit));
    quit->setMenuRole(QAction::QuitRole);

    undo = undoGroup->createUndoAction(this);
    undo->setObjectName(QStringLiteral("actionUndo"));
    undo->setIcon(uiIcon("undo"));
    undo->setShortcuts(QKeySequence::Undo);
    redo = undoGroup->createRedoAction(this);
    redo->setObjectName(QStringLiteral("actionRedo"));
    redo->setIcon(uiIcon("redo"));
    // Ctrl+Y as well as the platform's own (Ctrl+Shift+Z on Linux): both are what people expect.
    QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
    for (const QKeySequence &k : {QKeySequence(Qt::CTRL | Qt::Key_Y), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)})
        if (!redoKeys.contains(k))
            redoKeys.append(k);
    redo->setShortcuts(redoKeys);
    // Connected after QUndoGroup's own handlers, so these texts win.
    connect(undoGroup, &QUndoGroup::undoTextChanged, undo, [this](const QString &t) { setUndoText(undo, false, t); });
    connect(undoGroup, &QUndoGroup::redoTextChanged, redo, [this](const QString &t) { setUndoText(redo, true, t); });

    // Cut edits: window-wide, wherever the focus is (the chart, the 3D player, the clip list);
    // a focused text field keeps I, Del, Backspace and Enter for typing (TextFieldKeysFilter).
    insertCut = make("actionInsertCut", "insert-cut", {QKeySequence(Qt::Key_I), QKeySequence(Qt::Key_Insert)});
    markCut = make("actionMarkCut", nullptr, {QKeySequence(Qt::Key_M)});
    deleteCut = make("actionDeleteCut", "delete-cut", {QKeySequence(Qt::Key_Delete), QKeySequence(Qt::Key_Backspace)});
    confirmCut = make("actionConfirmCut", "accept", {QKeySequence(Qt::Key_Return), QKeySequence(Qt::Key_Enter)});
    previousCut = make("actionPreviousCut", "prev-cut", {QKeySequence(Qt::CTRL | Qt::Key_Left)});
    nextCut = make("actionNextCut", "next-cut", {QKeySequence(Qt::CTRL | Qt::Key_Right)});

    preferences = make("actionPreferences", nullptr, QKeySequence::keyBindings(QKeySequence::Preferences));
    preferences->setMenuRole(QAction::PreferencesRole);
    boneMapping = make("actionBoneMapping", nullptr, {});
    locateSource = make("actionLocateSource", nullptr, {});
    nextTakeToReview = make("actionNextTakeToReview", nullptr, {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N)});
    resetLayout = make("actionResetLayout", nullptr, {});
    proposalStats = make("actionProposalStats", nullptr, {});
    frameSkeleton = make("actionFrameSkeleton", "fit", {QKeySequence(Qt::SHIFT | Qt::Key_F)});
    keyboardShortcuts = make("actionKeyboardShortcuts", nullptr, {});
    userGuide = make("actionUserGuide", nullptr, withKey(QKeySequence::HelpContents, QKeySequence(Qt::Key_F1)));
    about = make("actionAbout", nullptr, {});
    about->setMenuRole(QAction::AboutRole);
    aboutQt = make("actionAboutQt", nullptr, {});
    aboutQt->setMenuRole(QAction::AboutQtRole);
    clearRecent = make("actionClearRecent", nullptr, {});
    retranslate();
}

void MainWindowActions::retranslate()
{
    newProject->setText(tr("&New Project"));
    newProject->setToolTip(tr("Start an empty project"));
    openTakes->setText(tr("&Open Take(s)\u2026"));
    openTakes->setToolTip(tr("Add BVH or ASF/AMC takes to the project"));
    openProject->setText(tr("Open &Project\u2026"));
    save->setText(tr("&Save"));
    save->setToolTip(tr("Save the project"));
    saveAs->setText(tr("Save &As\u2026"));
    closeProject->setText(tr("&Close Project"));
    closeProject->setToolTip(tr("Close the project (asking to save its changes) and leave the window empty"));
    exportClips->setText(tr("&Export Clips\u2026"));
    exportClips->setToolTip(tr("Write every clip that is not excluded as BVH, glTF or FBX files"));
    exportSelectedClip->setText(tr("Export Se&lected Clip\u2026"));
    exportSelectedClip->setToolTip(tr("Write the selected clip (or the one under the playhead) as a BVH file"));
    exportAllTakes->setText(tr("Export All Ta&kes\u2026"));
    exportAllTakes->setToolTip(tr("Write every clip of every take in the project that is not excluded, with one manifest"));
    importGroundTruth->setText(tr("Import &Ground Truth\u2026"));
    importGroundTruth->setToolTip(tr("Read the true cuts of the current take from a JSON file and score the cuts against them"));
    clearGroundTruth->setText(tr("Forget Ground &Truth"));
    showGroundTruth->setText(tr("Show &Ground Truth"));
    quit->setText(tr("&Quit"));
    // The history (QUndoView) and these two actions show the command texts: translate them
    // first, in every take's stack (the others are shown when the user switches takes).
    for (QUndoStack *stack : mUndoGroup->stacks())
        retranslateCommands(stack);
    setUndoText(undo, false, mUndoGroup->undoText());
    setUndoText(redo, true, mUndoGroup->redoText());
    insertCut->setText(tr("&Insert Cut at Playhead"));
    markCut->setText(tr("&Mark Cut While Watching"));
    markCut->setToolTip(tr("Press M while the take plays: a confirmed cut where you saw the change "
                           "(the reaction time before, see Preferences), snapped to a detected change when Snap is on"));
    deleteCut->setText(tr("&Delete Selected Cut"));
    confirmCut->setText(tr("&Confirm Selected Cut"));
    previousCut->setText(tr("&Previous Cut"));
    nextCut->setText(tr("&Next Cut"));
    preferences->setText(tr("Pre&ferences\u2026"));
    boneMapping->setText(tr("&Bone Mapping\u2026"));
    boneMapping->setToolTip(tr("Choose the joints of the 8 limb bones and the spine axis the feature is measured on"));
    locateSource->setText(tr("&Locate Source File\u2026"));
    locateSource->setToolTip(tr("Point a take whose file moved or changed to the file it should use; cuts and labels are kept"));
    nextTakeToReview->setText(tr("Ne&xt Take to Review"));
    nextTakeToReview->setToolTip(tr("Go to the next take that is not curated, least confident proposal first (among the takes the filter shows)"));
    resetLayout->setText(tr("Rese&t Layout"));
    proposalStats->setText(tr("How the Pr&oposals Did\u2026"));
    proposalStats->setToolTip(tr("Per take and pooled: how far the detectors' proposals were from the takes you curated"));
    frameSkeleton->setText(tr("Frame S&keleton"));
    keyboardShortcuts->setText(tr("&Keyboard Shortcuts"));
    userGuide->setText(tr("&User Guide"));
    userGuide->setToolTip(tr("Read the user guide: every panel, gesture and shortcut, and the command-line tool"));
    about->setText(tr("&About MocapCut"));
    aboutQt->setText(tr("About &Qt"));
    clearRecent->setText(tr("&Clear Recent Files"));
}

} // namespace mocapcut
