// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/detector.h"
#include "chart/signalchart.h"
#include "clips/cliplistview.h"
#include "clips/cliptablemodel.h"
#include "document/project.h"
#include "i18n/translationmanager.h"
#include "project/projectio.h"
#include "project/takeloader.h"
#include "panels/detectionpanel.h"
#include "panels/takelistmodel.h"
#include "panels/takesview.h"
#include "playback/missingsourcenotice.h"
#include "playback/playbackcontroller.h"
#include "uitestutil.h"
#include "window/bonemappingdialog.h"
#include "window/documentcontroller.h"
#include "window/exportformatdialog.h"
#include "window/mainwindow.h"
#include "window/mainwindowactions.h"
#include "window/preferences.h"
#include "window/preferencesdialog.h"
#include "window/shortcutsdialog.h"
#include "window/userguide.h"
#include "skeleton/skeletonview.h"

#include <QComboBox>
#include <QDate>
#include <QLocale>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QScrollBar>
#include <QApplication>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QScrollBar>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTest>
#include <QUndoGroup>
#include <QUndoStack>

using namespace mocapcut;
using namespace mocapcut::uitest;

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("MocapCutTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_mainwindow"));
        QSettings().clear();
        qRegisterMetaType<MotionDocument *>();
    }

    /** The detector for new takes is a preference; the dialog lists every detector and stores the choice. */
    void newTakeDetectorIsAPreference()
    {
        QSettings().remove(QStringLiteral("detection/newTakeMethod"));
        QCOMPARE(Preferences::instance().newTakeMethod(), QStringLiteral("changepoint"));
        PreferencesDialog dialog;
        auto *combo = dialog.findChild<QComboBox *>(QStringLiteral("newTakeMethod"));
        QVERIFY(combo);
        QCOMPARE(combo->count(), static_cast<int>(Detector::all().size()));
        QCOMPARE(combo->currentData().toString(), QStringLiteral("changepoint"));
        combo->setCurrentIndex(combo->findData(QStringLiteral("swing")));
        dialog.accept();
        QCOMPARE(Preferences::instance().newTakeMethod(), QStringLiteral("swing"));
        {
            MainWindow w;
            w.documents()->setInteractive(false);
            QVERIFY(w.openPaths({sampleTakePath()}));
            MotionDocument *doc = w.documents()->currentDocument();
            QVERIFY(doc);
            QCOMPARE(doc->detectionParams().method, QStringLiteral("swing"));
            QVERIFY(doc->cutCount() > 10); // the paper's rule proposes many more candidates
        }
        {
            // With no take open, the disabled panel shows what a new take will get.
            MainWindow w;
            auto *method = w.detectionPanel()->findChild<QComboBox *>(QStringLiteral("detectionMethod"));
            QVERIFY(method);
            QCOMPARE(method->currentData().toString(), QStringLiteral("swing"));
            QCOMPARE(w.detectionPanel()->paramSlider()->value(), 50);
        }
        // An id this version does not know falls back to the default.
        Preferences::instance().setNewTakeMethod(QStringLiteral("no-such-detector"));
        QCOMPARE(Preferences::instance().newTakeMethod(), QStringLiteral("changepoint"));
        QSettings().remove(QStringLiteral("detection/newTakeMethod"));
    }

    /** The slider is the paper's "Jump" for the swing rule and a "Sensitivity" for the other detectors. */
    /** Take > Bone Mapping…: shows the automatic map, presets fill it, OK applies it as one undo entry, a bad map is refused. */
    void boneMappingDialog()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(!w.actions()->boneMapping->isEnabled());
        QVERIFY(w.openPaths({sampleTakePath()}));
        MotionDocument *doc = w.documents()->currentDocument();
        QVERIFY(doc);
        QVERIFY(w.actions()->boneMapping->isEnabled());
        auto *takeMenu = w.menuBar()->findChild<QMenu *>(QStringLiteral("takeMenu"));
        QVERIFY(takeMenu && takeMenu->actions().contains(w.actions()->boneMapping));
        {
            BoneMappingDialog dialog(doc, nullptr, &w);
            // It names the file it maps: several takes may be open.
            QCOMPARE(dialog.windowTitle(), QStringLiteral("Bone Mapping \u2013 13_29.bvh"));
            auto *heading = dialog.findChild<QLabel *>(QStringLiteral("boneMappingTake"));
            QVERIFY(heading && heading->text().contains(QStringLiteral("13_29.bvh")));
            QCOMPARE(heading->toolTip(), QDir::toNativeSeparators(sampleTakePath()));
            auto *central = dialog.findChild<QComboBox *>(QStringLiteral("centralTo"));
            auto *status = dialog.findChild<QLabel *>(QStringLiteral("boneMapStatus"));
            QVERIFY(central && status);
            QCOMPARE(central->currentText(), QStringLiteral("Spine1"));
            QCOMPARE(status->text(), QStringLiteral("Every bone is mapped."));
            // A preset of another convention names joints this skeleton lacks: OK refuses and says which.
            QVERIFY(dialog.applyPreset(QStringLiteral("poser")));
            QVERIFY(status->text().contains(QStringLiteral("left upper arm")));
            dialog.accept();
            QVERIFY(dialog.result() != QDialog::Accepted);
            QVERIFY(!doc->boneMapOverride());
            // The CMU preset maps everything; the chest joint is then chosen by hand.
            QVERIFY(dialog.applyPreset(QStringLiteral("cmu")));
            QCOMPARE(status->text(), QStringLiteral("Every bone is mapped."));
            central->setCurrentIndex(central->findText(QStringLiteral("Neck1")));
            QCOMPARE(dialog.currentRow(), int(FeatureBone::Central));
            const int entries = doc->undoStack()->count();
            dialog.accept();
            QCOMPARE(dialog.result(), int(QDialog::Accepted));
            QCOMPARE(doc->undoStack()->count(), entries + 1);
            QVERIFY(doc->boneMapOverride());
            QCOMPARE((*doc->boneMapOverride())[size_t(FeatureBone::Central)].second, QStringLiteral("Neck1"));
        }
        {
            // Opening it again shows the override; "Automatic" and OK go back to no override.
            BoneMappingDialog dialog(doc, nullptr, &w);
            QCOMPARE(dialog.findChild<QComboBox *>(QStringLiteral("centralTo"))->currentText(), QStringLiteral("Neck1"));
            dialog.applyAutomatic();
            dialog.accept();
            QVERIFY(!doc->boneMapOverride());
        }
        doc->undoStack()->undo();
        QVERIFY(doc->boneMapOverride());
        doc->undoStack()->undo();
        QVERIFY(!doc->boneMapOverride());
    }

    /** Take > Locate Source File: a project whose take moved opens with the take missing; locating it loads the motion and keeps the cuts. */
    void locateMovedSource()
    {
        QTemporaryDir dir;
        const QString take = dir.filePath(QStringLiteral("walk.bvh"));
        QVERIFY(QFile::copy(sampleTakePath(), take));
        const QString projectPath = dir.filePath(QStringLiteral("p.mocapcut"));
        {
            Project project;
            TakeData data;
            LoadError error;
            QVERIFY(loadNewTake(take, data, error, false));
            project.addTake(std::move(data));
            QVERIFY(project.take(0)->insertCut(1200).ok());
            QString why;
            QVERIFY2(saveProject(project, projectPath, &why), qPrintable(why));
        }
        const QString moved = dir.filePath(QStringLiteral("moved.bvh"));
        QVERIFY(QFile::rename(take, moved));
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({projectPath}));
        MotionDocument *doc = w.documents()->currentDocument();
        QVERIFY(doc);
        QCOMPARE(doc->sourceState(), SourceState::Missing);
        QVERIFY(w.actions()->locateSource->isEnabled());
        QVERIFY(!w.actions()->boneMapping->isEnabled());
        // The player says why it is empty, names the file and the menu entry that fixes it.
        auto *notice = w.findChild<MissingSourceNotice *>(QStringLiteral("missingSourceNotice"));
        QVERIFY(notice);
        QVERIFY(notice->isShown());
        QVERIFY2(notice->text().contains(QDir::toNativeSeparators(take)), qPrintable(notice->text()));
        QString locateEntry = w.actions()->locateSource->text();
        locateEntry.remove(QLatin1Char('&'));
        QVERIFY2(notice->text().contains(QStringLiteral("Take \u25b8 ") + locateEntry), qPrintable(notice->text()));
        w.resize(1280, 720);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(notice->isVisible());
        QCOMPARE(notice->geometry(), notice->parentWidget()->rect());
        QVERIFY(notice->width() > 200 && notice->height() > 100);
        {
            TranslationManager tm;
            QVERIFY(tm.setLanguage(QStringLiteral("zh_CN")));
            QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
            QVERIFY2(notice->text().contains(QStringLiteral("\u6e90\u6587\u4ef6")), qPrintable(notice->text())); // 源文件
            QVERIFY(notice->text().contains(QDir::toNativeSeparators(take)));
            QVERIFY(tm.setLanguage(QStringLiteral("en")));
            QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
        }
        QVERIFY(notice->text().startsWith(QStringLiteral("Source file not found")));
        QVERIFY(!w.documents()->locateSource(dir.filePath(QStringLiteral("nothing.bvh"))));
        QCOMPARE(doc->sourceState(), SourceState::Missing);
        QVERIFY(notice->isShown());
        QVERIFY(w.documents()->locateSource(moved));
        QCOMPARE(doc->sourceState(), SourceState::Ok);
        QVERIFY(!notice->isShown());
        QVERIFY(doc->motion().frameCount() > 0);
        QCOMPARE(doc->cutList().cutFrames(), std::vector<int>{1200});
        QVERIFY(!w.actions()->locateSource->isEnabled());
        QVERIFY(w.actions()->boneMapping->isEnabled());
    }

    /** Help > Keyboard Shortcuts lists every window action with a shortcut, as the action has it, then the gestures. */
    void keyboardShortcutsComeFromTheActions()
    {
        MainWindow w;
        const QList<QAction *> actions = w.findChildren<QAction *>();
        ShortcutsDialog dialog(actions, &w);
        const QList<ShortcutRow> &rows = dialog.rows();
        int withKeys = 0;
        for (const QAction *a : actions) {
            if (a->shortcuts().isEmpty())
                continue;
            ++withKeys;
            const QString keys = a->shortcuts().first().toString(QKeySequence::NativeText);
            const bool listed = std::any_of(rows.begin(), rows.end(), [&](const ShortcutRow &r) { return r.keys.contains(keys); });
            QVERIFY2(listed, qPrintable(a->objectName() + QLatin1Char(' ') + keys));
        }
        QVERIFY(withKeys >= 10);
        const auto undo = std::find_if(rows.begin(), rows.end(), [](const ShortcutRow &r) { return r.keys.startsWith(QStringLiteral("Ctrl+Z")); });
        QVERIFY(undo != rows.end());
        QVERIFY2(!undo->what.contains(QLatin1Char('&')), qPrintable(undo->what));
        QCOMPARE(int(rows.size()), withKeys + int(ShortcutsDialog::gestureRows().size()));
        auto *table = dialog.findChild<QTableWidget *>(QStringLiteral("shortcutsTable"));
        QVERIFY(table);
        QCOMPARE(table->rowCount(), int(rows.size()));
    }

    /**
     * The table says what a key does, not what it would undo now ("Undo", never "Undo Insert
     * cut"), lists no key a keyboard lacks (X11's F14 Undo), and Save As has Ctrl+Shift+S on
     * every platform (Qt's binding is empty on plain X11).
     */
    void keyboardShortcutsNameTheKeysNotTheCommand()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath()}));
        QVERIFY(w.documents()->currentDocument()->insertCut(1234).ok());
        QVERIFY(w.actions()->undo->text().size() > QStringLiteral("&Undo").size()); // the menu names the command
        QVERIFY(w.actions()->saveAs->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)));
        ShortcutsDialog dialog(w.findChildren<QAction *>(), &w);
        bool undoListed = false;
        for (const ShortcutRow &r : dialog.rows()) {
            QVERIFY2(!r.keys.contains(QStringLiteral("F14")), qPrintable(r.keys));
            if (r.keys.startsWith(QStringLiteral("Ctrl+Z"))) {
                QCOMPARE(r.what, QStringLiteral("Undo"));
                undoListed = true;
            }
        }
        QVERIFY(undoListed);
    }

    /** Left/Right on the focused sensitivity slider move the slider; elsewhere they step the playhead. */
    void aFocusedSliderKeepsItsArrowKeys()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath()}));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.playback()->setFrame(100);
        QSlider *slider = w.detectionPanel()->paramSlider();
        slider->setValue((slider->minimum() + slider->maximum()) / 2);
        const int value = slider->value();
        slider->setFocus();
        QTest::keyClick(slider, Qt::Key_Right);
        QCOMPARE(w.playback()->currentFrame(), 100);
        QVERIFY(slider->value() > value);
        QTest::keyClick(slider, Qt::Key_Left);
        QCOMPARE(slider->value(), value);
        QCOMPARE(w.playback()->currentFrame(), 100);
        w.chart()->setFocus();
        QTest::keyClick(w.chart(), Qt::Key_Right);
        QCOMPARE(w.playback()->currentFrame(), 101);
    }

    /**
     * The Edit menu's cut shortcuts work wherever the focus is in the window: with the 3D player
     * focused, I and Ins insert a cut at the playhead, Enter confirms the selected cut, Del and
     * Backspace delete it. A focused text field (the clip label editor) keeps I, Backspace, Del
     * and Enter for typing: the cuts stay as they are and Enter commits the label.
     */
    void cutShortcutsWorkWhereverTheFocusIs()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath()}));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        MotionDocument *doc = w.documents()->currentDocument();
        QVERIFY(doc);
        QCOMPARE(w.actions()->insertCut->shortcuts(), (QList<QKeySequence>{QKeySequence(Qt::Key_I), QKeySequence(Qt::Key_Insert)}));
        QCOMPARE(w.actions()->deleteCut->shortcuts().first(), QKeySequence(Qt::Key_Delete));
        QCOMPARE(w.actions()->confirmCut->shortcuts().first(), QKeySequence(Qt::Key_Return));
        int candidate = -1;
        for (const Cut &c : doc->cutList().cuts())
            if (!c.isConfirmed() && candidate < 0)
                candidate = c.frame;
        QVERIFY(candidate > 0);
        int free = 1000;
        while (doc->indexOfCut(free) >= 0 || doc->indexOfCut(free + 500) >= 0)
            ++free;

        // The 3D view, or where it would be without OpenGL (offscreen): the note, made focusable.
        QWidget *player = w.skeletonView();
        if (!player) {
            player = w.findChild<QWidget *>(QStringLiteral("skeletonUnavailable"));
            QVERIFY(player);
            player->setFocusPolicy(Qt::StrongFocus);
        }
        player->setFocus();
        QCOMPARE(QApplication::focusWidget(), player);
        const int cuts = doc->cutCount();
        w.playback()->setFrame(free);
        QTest::keyClick(player, Qt::Key_I);
        QVERIFY(doc->indexOfCut(free) >= 0);
        QVERIFY(doc->cut(doc->indexOfCut(free)).isConfirmed());
        w.playback()->setFrame(free + 500);
        QTest::keyClick(player, Qt::Key_Insert);
        QVERIFY(doc->indexOfCut(free + 500) >= 0);
        QCOMPARE(doc->cutCount(), cuts + 2);
        w.chart()->setSelectedCutFrame(candidate);
        QTest::keyClick(player, Qt::Key_Return);
        QVERIFY(doc->cut(doc->indexOfCut(candidate)).isConfirmed());
        QTest::keyClick(player, Qt::Key_Delete);
        QCOMPARE(doc->indexOfCut(candidate), -1);
        w.chart()->setSelectedCutFrame(free);
        QTest::keyClick(player, Qt::Key_Backspace);
        QCOMPARE(doc->indexOfCut(free), -1);
        QCOMPARE(doc->cutCount(), cuts);
        QCOMPARE(QApplication::focusWidget(), player);

        // The label editor keeps the keys: typing, Backspace, Del, and Enter to commit.
        const int clip = doc->clipAt(free + 500);
        w.chart()->setSelectedCutFrame(free + 500);
        ClipListView *list = w.clipList();
        QVERIFY(list->isVisible());
        const QModelIndex idx = list->clipModel()->index(clip, ClipTableModel::LabelColumn);
        list->setCurrentIndex(idx);
        list->edit(idx);
        auto *editor = list->findChild<QLineEdit *>(QStringLiteral("clipLabelEditor"));
        QVERIFY(editor);
        editor->setFocus();
        QCOMPARE(QApplication::focusWidget(), editor);
        QTest::keyClicks(editor, QStringLiteral("kicks"));
        QTest::keyClick(editor, Qt::Key_Backspace);
        QTest::keyClick(editor, Qt::Key_Home);
        QTest::keyClick(editor, Qt::Key_Delete);
        QTest::keyClick(editor, Qt::Key_I);
        QTest::keyClick(editor, Qt::Key_Insert);
        QCOMPARE(editor->text(), QStringLiteral("iick"));
        QCOMPARE(doc->cutCount(), cuts);
        QVERIFY(doc->indexOfCut(free + 500) >= 0);
        QSignalSpy confirmed(w.actions()->confirmCut, &QAction::triggered);
        QTest::keyClick(editor, Qt::Key_Return);
        QTRY_COMPARE(doc->clip(clip).label, QStringLiteral("iick"));
        QCOMPARE(confirmed.size(), 0);
        QCOMPARE(doc->cutCount(), cuts);
        QVERIFY(doc->indexOfCut(free + 500) >= 0);
    }

    void paramLabelFollowsTheMethod()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath()}));
        MotionDocument *doc = w.documents()->currentDocument();
        QVERIFY(doc);
        QLabel *label = nullptr;
        for (QLabel *l : w.detectionPanel()->findChildren<QLabel *>())
            if (l->buddy() == w.detectionPanel()->paramSlider())
                label = l;
        QVERIFY(label);
        QCOMPARE(doc->detectionParams().method, QStringLiteral("changepoint"));
        QCOMPARE(label->text(), QStringLiteral("&Sensitivity"));
        DetectionParams swing = doc->detectionParams();
        swing.method = QStringLiteral("swing");
        QVERIFY(doc->setDetectionParams(swing).ok());
        QCOMPARE(label->text(), QStringLiteral("&Jump"));
        doc->undoStack()->undo();
        QCOMPARE(label->text(), QStringLiteral("&Sensitivity"));
    }

    void constructsWithDocksAndMenus()
    {
        MainWindow w;
        for (const char *dock : {"playerDock", "signalChartDock", "clipsDock", "takesDock", "detectionDock", "historyDock"})
            QVERIFY2(w.findChild<QDockWidget *>(QLatin1String(dock)), dock);
        for (const char *menu : {"fileMenu", "editMenu", "viewMenu", "playbackMenu", "helpMenu", "recentMenu"})
            QVERIFY2(w.findChild<QMenu *>(QLatin1String(menu)), menu);
        QCOMPARE(w.actions()->save->shortcut(), QKeySequence(QKeySequence::Save));
        QCOMPARE(w.actions()->openTakes->shortcut(), QKeySequence(QKeySequence::Open));
        QVERIFY(!w.actions()->insertCut->isEnabled()); // no take yet
        // Every dock and toolbar has an objectName, so saveState/restoreState work.
        for (QDockWidget *d : w.findChildren<QDockWidget *>())
            QVERIFY(!d->objectName().isEmpty());
        QVERIFY(!w.saveState().isEmpty());
    }

    void defaultLayoutFitsTheScreen_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::newRow("1280x720") << QSize(1280, 720);
        QTest::newRow("1600x1000") << QSize(1600, 1000);
        QTest::newRow("1920x1080") << QSize(1920, 1080);
    }

    /**
     * With no saved layout the docks are sized for the window: at least five takes show, every
     * column of the clip list is whole, and the player keeps a third of the width.
     */
    void defaultLayoutFitsTheScreen()
    {
        QFETCH(QSize, size);
        QSettings().remove(QStringLiteral("mainWindow"));
        MainWindow w;
        w.documents()->setInteractive(false);
        w.resize(size);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QString bvh = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/");
        QVERIFY(w.openPaths({bvh + QStringLiteral("13_29.bvh"), bvh + QStringLiteral("13_30.bvh"), bvh + QStringLiteral("13_31.bvh"),
                             bvh + QStringLiteral("14_14.bvh"), bvh + QStringLiteral("14_20.bvh")}));
        auto *takes = w.findChild<TakesView *>();
        QVERIFY(takes && takes->model()->rowCount() == 5);
        const int row = takes->sizeHintForRow(0);
        QTRY_VERIFY2(takes->viewport()->height() >= 5 * row,
                     qPrintable(QStringLiteral("%1 px for takes of %2 px").arg(takes->viewport()->height()).arg(row)));

        auto *clips = w.findChild<ClipListView *>(QStringLiteral("clipList"));
        QVERIFY(clips && clips->model()->rowCount() > 0);
        QCoreApplication::processEvents();
        QHeaderView *header = clips->horizontalHeader();
        QVERIFY2(!clips->horizontalScrollBar()->isVisible(), "the clip list scrolls sideways");
        for (int c = 0; c < header->count(); ++c) {
            const int right = header->sectionViewportPosition(c) + header->sectionSize(c);
            QVERIFY2(right <= clips->viewport()->width(),
                     qPrintable(QStringLiteral("column %1 ends at %2 of %3 px").arg(c).arg(right).arg(clips->viewport()->width())));
        }
        for (int r = 0; r < clips->model()->rowCount(); ++r) {
            const QString duration = clips->model()->index(r, ClipTableModel::DurationColumn).data().toString();
            QVERIFY2(clips->fontMetrics().horizontalAdvance(duration) < header->sectionSize(ClipTableModel::DurationColumn),
                     qPrintable(duration));
        }

        // From 1920 wide every column of the takes is whole, a date in the last one (Edited) too
        // From 1600 wide every column of the takes is whole, a date in the last one (Edited) too.
        if (size.width() >= 1600) {
            QCoreApplication::processEvents();
            const int last = takes->header()->count() - 1;
            const QString date = QLocale().toString(QDate(2026, 12, 28), QLocale::ShortFormat);
            const int right = takes->header()->sectionViewportPosition(last) + takes->fontMetrics().horizontalAdvance(date)
                + 2 * takes->fontMetrics().averageCharWidth(); // the cell's margins, as the other columns are fitted
            QVERIFY2(right <= takes->viewport()->width(),
                     qPrintable(QStringLiteral("a date in the last take column ends at %1 of %2 px").arg(right).arg(takes->viewport()->width())));
        }

        auto *player = w.findChild<QDockWidget *>(QStringLiteral("playerDock"));
        QVERIFY(player->width() >= size.width() / 3);
        // From 1600 wide the transport has room for the time as well as the frame.
        if (size.width() >= 1600)
            QVERIFY(w.findChild<QLabel *>(QStringLiteral("transportTime"))->isVisible());

        // View ▸ Reset Layout after the docks were rearranged gives the same sizes back.
        auto *takesDock = w.findChild<QDockWidget *>(QStringLiteral("takesDock"));
        auto *detectionDock = w.findChild<QDockWidget *>(QStringLiteral("detectionDock"));
        w.resizeDocks({takesDock, detectionDock}, {40, size.height()}, Qt::Vertical);
        QTRY_VERIFY(takes->viewport()->height() < 5 * row);
        w.actions()->resetLayout->trigger();
        QTRY_VERIFY2(takes->viewport()->height() >= 5 * row,
                     qPrintable(QStringLiteral("%1 px for takes of %2 px after Reset Layout").arg(takes->viewport()->height()).arg(row)));
    }

    /** A layout saved by this build comes back; one saved before the docks changed does not. */
    void savedLayoutOfAnOlderBuildIsNotRestored()
    {
        QSettings settings;
        QByteArray hiddenTakes;
        {
            MainWindow w;
            w.show();
            auto *takes = w.findChild<QDockWidget *>(QStringLiteral("takesDock"));
            QVERIFY(takes && takes->isVisible());
            takes->hide();
            QVERIFY(w.close());
            hiddenTakes = w.saveState(); // what a build without a layout version saved
        }
        {
            MainWindow w; // restores what close() saved
            w.show();
            QVERIFY(!w.findChild<QDockWidget *>(QStringLiteral("takesDock"))->isVisible());
        }
        settings.setValue(QStringLiteral("mainWindow/state"), hiddenTakes);
        {
            MainWindow w;
            w.show();
            QVERIFY(w.findChild<QDockWidget *>(QStringLiteral("takesDock"))->isVisible());
        }
        settings.remove(QStringLiteral("mainWindow/state"));
    }

    /** The feature-cache analysis shows its progress beside the messages, never over them. */
    void analysisProgressLeavesTheMessagesAlone()
    {
        MainWindow w;
        w.show();
        auto *progress = w.findChild<QWidget *>(QStringLiteral("analysisProgress"));
        QVERIFY(progress);
        QVERIFY(!progress->isVisible());
        TakeLoader *loader = w.documents()->takeLoader();
        w.statusBar()->showMessage(QStringLiteral("Saved library.mocapcut"), 6000);
        emit loader->analysisProgress(312, 1000);
        QVERIFY(progress->isVisible());
        const QList<QLabel *> labels = progress->findChildren<QLabel *>();
        QCOMPARE(labels.size(), 1);
        QCOMPARE(labels.first()->text(), QStringLiteral("Analysing takes for the feature cache: 312 of 1,000"));
        emit loader->analysisProgress(313, 1000);
        QCOMPARE(w.statusBar()->currentMessage(), QStringLiteral("Saved library.mocapcut"));
        emit loader->analysisFinished(1000);
        QVERIFY(!progress->isVisible());
        QCOMPARE(w.statusBar()->currentMessage(), QStringLiteral("Feature cache: 1000 take(s) analysed"));
    }

    void opensSampleTakeThroughTheLoader()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QSignalSpy current(w.documents(), &DocumentController::currentDocumentChanged);
        QVERIFY(w.openPaths({sampleTakePath()}));
        QCOMPARE(current.count(), 1);
        MotionDocument *doc = w.documents()->currentDocument();
        QVERIFY(doc);
        QCOMPARE(doc->frameCount(), 4593);
        // A new take gets the preferred detector's candidates: by default the change points
        // (13_29: one per exercise change, 4-6), not the swing rule's dozens.
        QCOMPARE(doc->detectionParams().method, QStringLiteral("changepoint"));
        QVERIFY2(doc->cutCount() >= 4 && doc->cutCount() <= 6, qPrintable(QString::number(doc->cutCount())));
        QCOMPARE(w.chart()->document(), doc);
        QCOMPARE(w.clipList()->clipModel()->rowCount(), doc->clipCount());
        QCOMPARE(w.takesView()->takeModel()->rowCount(), 1);
        QCOMPARE(w.playback()->frameCount(), 4593);
        QVERIFY(w.actions()->insertCut->isEnabled());
        QCOMPARE(w.documents()->project()->undoGroup()->activeStack(), doc->undoStack());

        // Playback drives the chart's playhead.
        w.playback()->setFrame(321);
        QCOMPARE(w.chart()->playheadFrame(), 321);
        // Selecting a clip in the list selects it in the chart and sets the loop range.
        emit w.clipList()->clipSelected(3);
        QCOMPARE(w.chart()->selectedClip(), 3);
        QCOMPARE(w.playback()->rangeFirst(), doc->clip(3).first);
        QCOMPARE(w.playback()->currentFrame(), doc->clip(3).first);

        // An edit from the Edit menu action lands on the take's stack, undo via the group.
        w.playback()->setFrame(doc->clip(3).first + 5);
        const int cuts = doc->cutCount();
        w.actions()->insertCut->trigger();
        QCOMPARE(doc->cutCount(), cuts + 1);
        QVERIFY(doc->isModified());
        QVERIFY(w.isWindowModified());
        w.actions()->undo->trigger();
        QCOMPARE(doc->cutCount(), cuts);

        // Opening the same file again switches to it instead of adding a copy.
        QVERIFY(w.openPaths({sampleTakePath()}));
        QCOMPARE(w.documents()->project()->takeCount(), 1);
    }

    void errorsAreReportedWithTheReadersMessage()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QSignalSpy errors(w.documents(), &DocumentController::errorOccurred);
        QTemporaryDir dir;
        const QString bad = dir.filePath(QStringLiteral("broken.bvh"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0\n");
        f.close();
        QVERIFY(!w.openPaths({bad}));
        QCOMPARE(errors.count(), 1);
        QVERIFY2(errors.first().at(0).toString().contains(QStringLiteral("broken.bvh")),
                 qPrintable(errors.first().at(0).toString()));
        QVERIFY(!w.documents()->currentDocument());
    }

    /** Help ▸ User Guide shows the guide of the current language, found where the build (or the installation) put it. */
    void userGuideIsFoundAndShown()
    {
        const QString english = UserGuideWindow::findGuide(QStringLiteral("en"));
        QVERIFY2(english.endsWith(QStringLiteral("/share/doc/mocapcut/USER-GUIDE.md")), qPrintable(english));
        const QString chinese = UserGuideWindow::findGuide(QStringLiteral("zh_CN"));
        QVERIFY2(chinese.endsWith(QStringLiteral("/share/doc/mocapcut/USER-GUIDE.zh_CN.md")), qPrintable(chinese));
        // A language without a guide of its own reads the English one.
        QCOMPARE(UserGuideWindow::findGuide(QStringLiteral("xx")), english);
        QCOMPARE(QFileInfo(english).size(), QFileInfo(QStringLiteral(MOCAPCUT_SOURCE_DIR "/docs/USER-GUIDE.md")).size());

        MainWindow w;
        auto *helpMenu = w.menuBar()->findChild<QMenu *>(QStringLiteral("helpMenu"));
        QVERIFY(helpMenu && helpMenu->actions().contains(w.actions()->userGuide));
        QVERIFY(w.actions()->userGuide->shortcuts().contains(QKeySequence(Qt::Key_F1)));
        QVERIFY(w.actions()->closeProject->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_W)));
        w.actions()->userGuide->trigger();
        auto *guide = w.findChild<UserGuideWindow *>(QStringLiteral("userGuide"));
        QVERIFY(guide && guide->isVisible());
        QCOMPARE(guide->guidePath(), english);
        // Rendered, not shown as Markdown source: headings lose their '#', the screenshots load.
        const QString text = guide->browser()->toPlainText();
        QVERIFY2(text.contains(QStringLiteral("The command line")) && !text.contains(QStringLiteral("## ")), qPrintable(text.left(300)));
        const QVariant image = guide->browser()->document()->resource(QTextDocument::ImageResource, QUrl(QStringLiteral("screenshot-editor.png")));
        QVERIFY(image.isValid());
        // A link to a heading of the guide goes to it (Qt's Markdown gives headings no anchors).
        QCOMPARE(guide->browser()->verticalScrollBar()->value(), 0);
        guide->browser()->setSource(QUrl(QStringLiteral("#browse-a-library")));
        QTRY_VERIFY(guide->browser()->verticalScrollBar()->value() > 0);
        QCOMPARE(guide->browser()->textCursor().block().text(), QStringLiteral("Browse a library"));
        guide->close();
    }

    void twoTakesKeepTheirOwnHistory()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath(), QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/14_14.bvh")}));
        Project *p = w.documents()->project();
        QCOMPARE(p->takeCount(), 2);
        MotionDocument *a = p->take(0), *b = p->take(1);
        QCOMPARE(w.documents()->currentDocument(), b);
        QVERIFY(b->insertCut(50).ok() || b->insertCut(51).ok());
        w.documents()->setCurrentDocument(a);
        QCOMPARE(w.chart()->document(), a);
        QCOMPARE(p->undoGroup()->activeStack(), a->undoStack());
        QVERIFY(a->insertCut(60).ok() || a->insertCut(61).ok());
        QCOMPARE(a->undoStack()->count(), 1);
        QCOMPARE(b->undoStack()->count(), 1);
        w.documents()->setCurrentDocument(b);
        QCOMPARE(p->undoGroup()->activeStack(), b->undoStack());
        QCOMPARE(b->undoStack()->count(), 1);
        QVERIFY(w.takesView()->takeModel()->data(w.takesView()->takeModel()->index(0, TakeListModel::NameColumn)).toString().endsWith(
            QLatin1String(" *")));
    }

    void detectionSliderIsOneUndoEntry()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath()}));
        MotionDocument *doc = w.documents()->currentDocument();
        QSlider *slider = w.detectionPanel()->paramSlider();
        QVERIFY(slider->isEnabled());
        const int before = doc->undoStack()->count();
        const int cutsBefore = doc->cutCount();
        slider->setSliderDown(true);
        for (int v = 50; v >= 20; v -= 5)
            slider->setValue(v);
        slider->setSliderDown(false);
        emit slider->sliderReleased();
        QCOMPARE(doc->detectionParams().param, 0.2);
        QCOMPARE(doc->undoStack()->count(), before + 1);
        QVERIFY(doc->cutCount() != cutsBefore);
        doc->undoStack()->undo();
        QCOMPARE(doc->detectionParams().param, 0.5);
        QCOMPARE(doc->cutCount(), cutsBefore);
    }

    void savesProject()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath()}));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("p.mocapcut"));
        w.documents()->project()->setPath(path);
        QVERIFY(w.documents()->save());
        QVERIFY(QFile::exists(path));
        QVERIFY(!w.documents()->project()->isModified());
        QVERIFY(w.documents()->recentFiles().contains(path));
        // Export of every clip and of one clip.
        const QString out = dir.filePath(QStringLiteral("clips"));
        QDir().mkpath(out);
        QVERIFY(w.documents()->exportClips(out));
        QVERIFY(QDir(out).entryList({QStringLiteral("*.bvh")}).size() >= 2);
    }

    /** An FBX opens like a BVH; the export dialog's glTF choice gives one .glb holding every clip. */
    void opensFbxAndExportsOneGlb()
    {
        ExportFormatDialog dialog(true);
        auto *format = dialog.findChild<QComboBox *>(QStringLiteral("exportFormat"));
        auto *layout = dialog.findChild<QComboBox *>(QStringLiteral("exportLayout"));
        QVERIFY(format && layout);
        QVERIFY(!layout->isEnabled()); // BVH is the default: one motion per file
        format->setCurrentIndex(format->findData(QStringLiteral("glb")));
        QVERIFY(layout->isEnabled());
        layout->setCurrentIndex(1);
        dialog.accept();
        QCOMPARE(Preferences::instance().exportOptions().format, ExportFormat::Glb);
        QVERIFY(Preferences::instance().exportOptions().oneFilePerTake);

        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/formats/cmu_13_29_first6s_blender.fbx")}));
        MotionDocument *doc = w.documents()->currentDocument();
        QVERIFY(doc);
        QCOMPARE(doc->motion().frameCount(), 721);
        QVERIFY(doc->clipCount() >= 2);
        QTemporaryDir dir;
        QVERIFY(w.documents()->exportClips(dir.path()));
        QCOMPARE(QDir(dir.path()).entryList({QStringLiteral("*.glb")}), QStringList{QStringLiteral("cmu_13_29_first6s_blender.glb")});
        Preferences::instance().setExportFormat(ExportFormat::Bvh, false);
        QCOMPARE(Preferences::instance().exportOptions().format, ExportFormat::Bvh);
    }

    /** The export dialog offers FBX, with the layout choice; the editor's export then writes .fbx files. */
    void exportsFbxFromTheDialog()
    {
        {
            ExportFormatDialog dialog(true);
            auto *format = dialog.findChild<QComboBox *>(QStringLiteral("exportFormat"));
            auto *layout = dialog.findChild<QComboBox *>(QStringLiteral("exportLayout"));
            QVERIFY(format && layout);
            const int fbx = format->findData(QStringLiteral("fbx"));
            QVERIFY(fbx >= 0);
            QCOMPARE(format->itemText(fbx), QStringLiteral("FBX 7.4 binary (.fbx)"));
            format->setCurrentIndex(fbx);
            QVERIFY(layout->isEnabled());
            layout->setCurrentIndex(0); // a file per clip
            dialog.accept();
        }
        QCOMPARE(Preferences::instance().exportOptions().format, ExportFormat::Fbx);
        QVERIFY(!Preferences::instance().exportOptions().oneFilePerTake);
        {
            ExportFormatDialog again(true); // remembered
            QCOMPARE(again.findChild<QComboBox *>(QStringLiteral("exportFormat"))->currentData().toString(), QStringLiteral("fbx"));
        }

        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/formats/cmu_13_29_first6s.bvh")}));
        MotionDocument *doc = w.documents()->currentDocument();
        QVERIFY(doc && doc->clipCount() >= 2);
        QTemporaryDir dir;
        QVERIFY(w.documents()->exportClips(dir.path()));
        QCOMPARE(QDir(dir.path()).entryList({QStringLiteral("*.fbx")}).size(), doc->clipCount());
        Preferences::instance().setExportFormat(ExportFormat::Bvh, false);
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
