// SPDX-License-Identifier: GPL-3.0-or-later
// The editing workflow as a new user meets it: undo keys and slider gestures, rejected
// cuts on the chart, the recovery question, frame numbers, cut tooltips, where Save As
// starts, marking while watching and one project in one window.
#include "chart/clippalette.h"
#include "chart/signalchart.h"
#include "i18n/translationmanager.h"
#include "project/autosavemanager.h"
#include "document/project.h"
#include "project/projectio.h"
#include "project/projectlock.h"
#include "panels/detectionpanel.h"
#include "panels/takelistmodel.h"
#include "playback/playbackcontroller.h"
#include "playback/transportbar.h"
#include "uitestutil.h"
#include "window/documentcontroller.h"
#include "window/mainwindow.h"
#include "window/mainwindowactions.h"
#include "window/preferences.h"

#include <QAbstractButton>
#include <QContextMenuEvent>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolTip>
#include <QUndoStack>
#include <QWheelEvent>

using namespace mocapcut;
using namespace mocapcut::uitest;

namespace {

QString stripMnemonic(QString s)
{
    return s.remove(QLatin1Char('&'));
}

int firstCandidateIndex(const MotionDocument &doc, int from = 0)
{
    for (int i = from; i < doc.cutCount(); ++i)
        if (!doc.cut(i).isConfirmed())
            return i;
    return -1;
}

} // namespace

class TestEditingWorkflow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("MocapCutTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_editingworkflow"));
        QSettings().clear();
        QVERIFY(mRecovery.isValid());
        AutosaveManager::setRecoveryDirectory(mRecovery.path());
    }

    // --- undo ------------------------------------------------------------------

    void ctrlYRedoes()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath()}));
        QVERIFY(w.actions()->redo->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_Y)));
        QVERIFY(w.actions()->redo->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        MotionDocument *doc = w.documents()->currentDocument();
        const int cuts = doc->cutCount();
        QVERIFY(doc->insertCut(1234).ok());
        doc->undoStack()->undo();
        QCOMPARE(doc->cutCount(), cuts);
        QTest::keyClick(&w, Qt::Key_Y, Qt::ControlModifier);
        QCOMPARE(doc->cutCount(), cuts + 1);
    }

    void aSliderGestureIsOneUndoEntry()
    {
        auto doc = loadDocument();
        DetectionPanel panel;
        panel.setDocument(doc.get());
        panel.resize(320, 200);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QSlider *slider = panel.paramSlider();
        QUndoStack *stack = doc->undoStack();
        QCOMPARE(stack->count(), 0);

        // Three key presses without a pause: one entry.
        slider->setFocus();
        for (int i = 0; i < 3; ++i)
            QTest::keyClick(slider, Qt::Key_Right);
        QCOMPARE(slider->value(), 53);
        QCOMPARE(stack->count(), 1);
        QTest::qWait(DetectionPanel::kGesturePauseMs + 200);

        // A wheel turn of three notches: one more entry.
        const QPoint centre = slider->rect().center();
        for (int i = 0; i < 3; ++i) {
            QWheelEvent wheel(centre, slider->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton,
                              Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(slider, &wheel);
        }
        QVERIFY(slider->value() > 53);
        QCOMPARE(stack->count(), 2);
        QTest::qWait(DetectionPanel::kGesturePauseMs + 200);

        // Pressing the groove (far from the handle) and holding it pages several times: one entry.
        const int before = slider->value();
        const QPoint groove(slider->width() - 3, slider->height() / 2);
        QTest::mousePress(slider, Qt::LeftButton, Qt::NoModifier, groove);
        QTest::qWait(900); // the slider repeats the page step while held
        QTest::mouseRelease(slider, Qt::LeftButton, Qt::NoModifier, groove);
        QVERIFY2(slider->value() >= before + 2 * slider->pageStep(), qPrintable(QString::number(slider->value())));
        QCOMPARE(stack->count(), 3);
        // Released: the next key press is a new entry.
        QTest::keyClick(slider, Qt::Key_Left);
        QCOMPARE(stack->count(), 4);
        stack->undo();
        stack->undo();
        QCOMPARE(slider->value(), before);
    }

    // --- rejected candidates on the chart ----------------------------------------

    void rejectedCutsCanBeShownAndRestored()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath()}));
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        MotionDocument *doc = w.documents()->currentDocument();
        SignalChart *chart = w.chart();
        const int index = firstCandidateIndex(*doc);
        QVERIFY(index >= 0);
        const int frame = doc->cut(index).frame;
        QVERIFY(doc->removeCut(frame).ok());
        QCOMPARE(doc->rejectedFrames(), std::vector<int>{frame});

        QAction *toggle = chart->showRejectedAction();
        QVERIFY(toggle && toggle->isCheckable());
        QVERIFY(!chart->showRejected());
        toggle->setChecked(true);
        QVERIFY(chart->showRejected());

        // Right-click on the rejected mark: "Restore" puts the candidate back (one undo entry).
        QCoreApplication::processEvents();
        const int x = int(std::lround(chart->xOfFrame(frame)));
        const int y = int(chart->plotRect().center().y());
        bool offered = false;
        QTimer::singleShot(100, this, [&] {
            auto *menu = qobject_cast<QMenu *>(QApplication::activePopupWidget());
            QVERIFY(menu);
            for (QAction *a : menu->actions())
                if (stripMnemonic(a->text()).startsWith(QStringLiteral("Restore"))) {
                    offered = true;
                    a->trigger();
                }
            menu->close();
        });
        QContextMenuEvent event(QContextMenuEvent::Mouse, QPoint(x, y), chart->viewport()->mapToGlobal(QPoint(x, y)));
        QApplication::sendEvent(chart->viewport(), &event);
        QVERIFY(offered);
        QVERIFY(doc->rejectedFrames().empty());
        QVERIFY(doc->indexOfCut(frame) >= 0);
        QVERIFY(!doc->cut(doc->indexOfCut(frame)).isConfirmed());
        doc->undoStack()->undo();
        QCOMPARE(doc->rejectedFrames(), std::vector<int>{frame});
    }

    // --- recovery ----------------------------------------------------------------

    void theRecoveryQuestionSaysWhatEachAnswerDoes()
    {
        RecoveryInfo info;
        info.projectPath = QStringLiteral("/tmp/library.mocapcut");
        info.takeCount = 2;
        info.savedAt = QDateTime::currentDateTimeUtc();
        std::unique_ptr<QMessageBox> box(DocumentController::createRecoveryQuestion(nullptr, info));
        const QString yes = stripMnemonic(box->button(QMessageBox::Yes)->text());
        const QString no = stripMnemonic(box->button(QMessageBox::No)->text());
        const QString later = stripMnemonic(box->button(QMessageBox::Ignore)->text());
        for (const QString &generic : {QStringLiteral("Yes"), QStringLiteral("No"), QStringLiteral("Ignore")})
            QVERIFY2(yes != generic && no != generic && later != generic, qPrintable(generic));
        const QString words = box->informativeText();
        QVERIFY2(words.contains(yes) && words.contains(no) && words.contains(later), qPrintable(words));
        QVERIFY(words.contains(QStringLiteral("asks again")));
        QVERIFY(words.contains(QStringLiteral("throws the autosaved copy away")));
    }

    /**
     * The recovery question of an untitled project in Chinese: one sentence, without the spaces
     * that set a path apart ("发现了 未命名项目 中" read as a gap between Han characters).
     */
    void recoveringAnUntitledProjectReadsInChinese()
    {
        RecoveryInfo info;
        info.takeCount = 299;
        info.savedAt = QDateTime::currentDateTimeUtc();
        TranslationManager tm;
        QVERIFY(tm.setLanguage(QStringLiteral("zh_CN")));
        std::unique_ptr<QMessageBox> untitled(DocumentController::createRecoveryQuestion(nullptr, info));
        info.projectPath = QStringLiteral("/tmp/library.mocapcut");
        std::unique_ptr<QMessageBox> saved(DocumentController::createRecoveryQuestion(nullptr, info));
        QVERIFY(tm.setLanguage(QStringLiteral("en")));
        static const QRegularExpression spaceBetweenHan(QStringLiteral("\\p{Han} +\\p{Han}"));
        QVERIFY2(untitled->text().contains(QStringLiteral("未命名项目中")), qPrintable(untitled->text()));
        QVERIFY2(!spaceBetweenHan.match(untitled->text()).hasMatch(), qPrintable(untitled->text()));
        QVERIFY2(untitled->text().contains(QStringLiteral("299 个运动序列")), qPrintable(untitled->text()));
        // A path keeps its spaces: Latin text beside Chinese.
        QVERIFY2(saved->text().contains(QStringLiteral(" /tmp/library.mocapcut ")), qPrintable(saved->text()));
    }

    /** Changes thrown away when quitting are not offered for recovery at the next start. */
    void discardingOnQuitLeavesNothingToRecover()
    {
        MainWindow w;
        w.show();
        QVERIFY(w.openPaths({sampleTakePath()}));
        MotionDocument *doc = w.documents()->currentDocument();
        QVERIFY(doc && doc->insertCut(1234).ok());
        auto *autosave = w.findChild<AutosaveManager *>();
        QVERIFY(autosave && autosave->saveNow());
        const QString recovery = autosave->recoveryFile();
        QVERIFY(QFile::exists(recovery));
        bool asked = false;
        QTimer::singleShot(100, this, [&] {
            auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
            QVERIFY(box && box->button(QMessageBox::Discard));
            asked = true;
            box->button(QMessageBox::Discard)->click();
        });
        QVERIFY(w.close());
        QVERIFY(asked);
        QVERIFY2(!QFile::exists(recovery), qPrintable(recovery));
    }

    /** A take only looked at (opened, played) in an untitled project: quitting asks nothing; one edit, and it asks. */
    void quittingAfterOnlyLookingAsksNothing()
    {
        {
            MainWindow w;
            w.show();
            QVERIFY(w.openPaths({sampleTakePath()}));
            QVERIFY(w.documents()->project()->isModified()); // the take is in no project file yet
            QVERIFY(!w.documents()->hasWorkToLose());
            bool asked = false;
            QTimer::singleShot(500, this, [&] {
                if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget())) {
                    asked = true;
                    box->button(QMessageBox::Cancel)->click();
                }
            });
            QVERIFY(w.close());
            QVERIFY(!asked);
        }
        {
            MainWindow w;
            w.show();
            QVERIFY(w.openPaths({sampleTakePath()}));
            QVERIFY(w.documents()->currentDocument()->insertCut(1234).ok());
            QVERIFY(w.documents()->hasWorkToLose());
        }
        // An edit that leaves no undo entry (the file located elsewhere keeps the cuts, clears
        // the stack) is still work.
        QTemporaryDir dir;
        const QString copy = dir.filePath(QStringLiteral("moved.bvh"));
        QVERIFY(QFile::copy(sampleTakePath(), copy));
        MainWindow w;
        w.show();
        QVERIFY(w.openPaths({sampleTakePath()}));
        MotionDocument *doc = w.documents()->currentDocument();
        QVERIFY(doc->insertCut(1234).ok());
        QVERIFY(doc->relocate(copy));
        QCOMPARE(doc->undoStack()->count(), 0);
        QVERIFY(w.documents()->hasWorkToLose());
    }

    void aRecoveredTakeShowsAsModified()
    {
        RecoveryInfo info;
        {
            Project project;
            TakeData data;
            LoadError error;
            QVERIFY(loadNewTake(sampleTakePath(), data, error, true));
            project.addTake(std::move(data));
            QVERIFY(project.take(0)->insertCut(1234).ok());
            AutosaveManager autosave(&project);
            QVERIFY(autosave.saveNow());
            info.recoveryFile = autosave.recoveryFile();
            autosave.setEnabled(false);
        }
        Project restored;
        LoadError error;
        QVERIFY(AutosaveManager::restore(info, restored, error));
        TakeListModel model;
        model.setProject(&restored);
        // Modified: the name's star (the State column says where curation stands).
        QVERIFY(model.data(model.index(0, TakeListModel::NameColumn)).toString().endsWith(QLatin1String(" *")));
        QVERIFY(model.summary(0).modified);
        AutosaveManager(&restored).discard();
    }

    void aLabelKeepsItsColour()
    {
        // From the text (FNV-1a of the case-folded label picks the hue it prefers): the same
        // in every clip, whatever its position.
        QCOMPARE(labelHash(QStringLiteral("walk")), labelHash(QStringLiteral(" Walk ")));
        const QColor walk = clipColor(QStringLiteral("walk"), 0);
        QCOMPARE(clipColor(QStringLiteral(" Walk "), 3), walk);
        for (int i : {1, 2, 7, 100})
            QCOMPARE(clipColor(QStringLiteral("walk"), i), walk);
        QVERIFY(clipColor(QString(), 0) != clipColor(QString(), 1)); // unlabelled clips alternate
        // Twist and KneeRaise prefer the same hue; the labels of a take still all differ.
        QCOMPARE(labelHash(QStringLiteral("Twist")) % 10, labelHash(QStringLiteral("KneeRaise")) % 10);
        QSet<QRgb> colours;
        for (const char *label : {"JumpJack", "Twist", "ArmCircle", "ToeTouchOneHand", "KneeRaise", "Squat"})
            colours.insert(clipColor(QString::fromLatin1(label), 0).rgb());
        QCOMPARE(colours.size(), 6);
        QCOMPARE(clipColor(QStringLiteral("KneeRaise"), 5), clipColor(QStringLiteral("KneeRaise"), 0));
    }

    // --- frame numbers -------------------------------------------------------------

    void theTransportCountsFramesLikeTheTakesList()
    {
        auto doc = loadDocument();
        PlaybackController playback;
        playback.setTake(doc->frameCount(), doc->frameTime());
        TransportBar bar(&playback);
        QStringList texts;
        for (const QLabel *l : bar.findChildren<QLabel *>())
            texts << l->text();
        QVERIFY2(texts.contains(QStringLiteral("Frame")), qPrintable(texts.join(QLatin1Char('|'))));
        QVERIFY2(texts.contains(QStringLiteral("of 4593")), qPrintable(texts.join(QLatin1Char('|'))));
        auto *spin = bar.findChild<QSpinBox *>(QStringLiteral("transportFrame"));
        QVERIFY(spin);
        QCOMPARE(spin->minimum(), 0);
        QCOMPARE(spin->maximum(), 4592);
        QCOMPARE(TakeListModel().headerData(TakeListModel::FramesColumn, Qt::Horizontal).toString().isEmpty(), false);
    }

    // --- cut tooltips ------------------------------------------------------------

    void aCutTooltipSpeaksPlainlyAndStays()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath()}));
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        MotionDocument *doc = w.documents()->currentDocument();
        SignalChart *chart = w.chart();
        const int index = firstCandidateIndex(*doc);
        QVERIFY(index >= 0);
        const QStringList lines = chart->cutToolTip(index).split(QLatin1Char('\n'));
        QCOMPARE(lines.size(), 2);
        QVERIFY2(lines[0].startsWith(QStringLiteral("Proposed here: the motion changes")), qPrintable(lines[0]));
        for (const char *jargon : {"MMD", "rad", "penalty", "ratio", "frame"})
            QVERIFY2(!lines[0].contains(QLatin1String(jargon)), qPrintable(lines[0]));
        QVERIFY2(lines[1].contains(QString::number(doc->cut(index).frame)), qPrintable(lines[1]));
        QVERIFY(doc->insertCut(2000).ok());
        QVERIFY(chart->cutToolTip(doc->indexOfCut(2000)).startsWith(QStringLiteral("Your cut")));

        // Hover the candidate and rest: the tooltip is still there after Qt's usual 10 s.
        QCoreApplication::processEvents();
        const QPoint at(int(std::lround(chart->xOfFrame(doc->cut(index).frame))), int(chart->plotRect().center().y()));
        QTest::mouseMove(chart->viewport(), at);
        sendMouse(chart->viewport(), QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton);
        QTRY_VERIFY(QToolTip::isVisible());
        QVERIFY(QToolTip::text().startsWith(QStringLiteral("Proposed here")));
        QTest::qWait(11000);
        QVERIFY(QToolTip::isVisible());
        QToolTip::hideText();
    }

    // --- Save As ---------------------------------------------------------------------

    void saveAsStartsInTheLastProjectFolderOrDocuments()
    {
        QSettings().remove(QStringLiteral("lastProjectDir"));
        QTemporaryDir tmp, home;
        const QByteArray oldHome = qgetenv("HOME");
        qputenv("HOME", QFile::encodeName(home.path()));
        const auto restoreHome = qScopeGuard([&] { qputenv("HOME", oldHome); });
        QVERIFY(QDir(home.path()).mkpath(QStringLiteral("Documents")));
        {
            DocumentController c(nullptr);
            c.setInteractive(false);
            QVERIFY(c.openTakes({sampleTakePath()}));
            const QString proposed = c.proposedSavePath();
            QCOMPARE(QFileInfo(proposed).absolutePath(),
                     QFileInfo(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation)).absoluteFilePath());
            QVERIFY(!proposed.startsWith(QFileInfo(sampleTakePath()).absolutePath()));
            QCOMPARE(QFileInfo(proposed).fileName(), QStringLiteral("13_29.mocapcut"));
            QString why;
            QVERIFY(saveProject(*c.project(), tmp.filePath(QStringLiteral("first.mocapcut")), &why));
            QVERIFY(c.save()); // the project has a path now: saved in place
        }
        DocumentController c(nullptr);
        c.setInteractive(false);
        QVERIFY(c.openTakes({sampleTakePath()}));
        QCOMPARE(QFileInfo(c.proposedSavePath()).absolutePath(), QFileInfo(tmp.path()).absoluteFilePath());
    }

    /** A fresh home without a Documents folder: the take's folder, never the working folder. */
    void saveAsWithoutDocumentsStartsBesideTheTake()
    {
        QSettings().remove(QStringLiteral("lastProjectDir"));
        QTemporaryDir home, takes;
        const QByteArray oldHome = qgetenv("HOME");
        qputenv("HOME", QFile::encodeName(home.path()));
        const auto restoreHome = qScopeGuard([&] { qputenv("HOME", oldHome); });
        QVERIFY(!QFileInfo(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation)).isDir());
        const QString take = takes.filePath(QStringLiteral("13_29.bvh"));
        QVERIFY(QFile::copy(sampleTakePath(), take));
        QString proposed;
        {
            DocumentController c(nullptr);
            c.setInteractive(false);
            QVERIFY(c.openTakes({take}));
            proposed = c.proposedSavePath();
        }
        QCOMPARE(QFileInfo(proposed).absolutePath(), QFileInfo(takes.path()).absoluteFilePath());
    }

    // --- marking while watching --------------------------------------------------------

    void mDuringPlaybackMarksACutAReactionTimeEarlier()
    {
        QCOMPARE(Preferences::instance().reactionSeconds(), 0.25);
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({sampleTakePath()}));
        MotionDocument *doc = w.documents()->currentDocument();
        QCOMPARE(w.actions()->markCut->shortcut(), QKeySequence(Qt::Key_M));
        w.chart()->setSnapping(false);
        const int entries = doc->undoStack()->count();
        w.playback()->setFrame(3000);
        w.playback()->play();
        w.actions()->markCut->trigger(); // no event loop in between: the playhead is still at 3000
        w.playback()->pause();
        QVERIFY(doc->indexOfCut(3000 - 30) >= 0);
        QVERIFY(doc->cut(doc->indexOfCut(2970)).isConfirmed());
        QCOMPARE(doc->undoStack()->count(), entries + 1);
        // The reaction time is a preference.
        Preferences::instance().setReactionSeconds(0.5);
        w.playback()->setFrame(4000);
        w.playback()->play();
        w.actions()->markCut->trigger();
        w.playback()->pause();
        QVERIFY(doc->indexOfCut(4000 - 60) >= 0);
        Preferences::instance().setReactionSeconds(Preferences::kDefaultReactionSeconds);
        w.chart()->setSnapping(true);
    }

    // --- one project, one window ----------------------------------------------------------

    void aProjectOpenElsewhereOpensReadOnlyOrAnyway()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("shared.mocapcut"));
        {
            Project p;
            TakeData data;
            LoadError error;
            QVERIFY(loadNewTake(sampleTakePath(), data, error, true));
            p.addTake(std::move(data));
            QString why;
            QVERIFY2(saveProject(p, path, &why), qPrintable(why));
        }
        DocumentController first(nullptr);
        first.setInteractive(false);
        QVERIFY(first.openProject(path));
        QVERIFY(!first.isReadOnly());
        QVERIFY(QFile::exists(ProjectLock::lockPathFor(path)));

        DocumentController second(nullptr);
        second.setInteractive(false);
        QSignalSpy errors(&second, &DocumentController::errorOccurred);
        QVERIFY(second.openProject(path));
        QVERIFY(second.isReadOnly());
        const QByteArray before = [&] { QFile f(path); f.open(QIODevice::ReadOnly); return f.readAll(); }();
        QVERIFY(second.project()->take(0)->insertCut(1234).ok());
        QVERIFY(!second.save()); // never over the other window's file
        QVERIFY(second.proposedSavePath() != path); // Save As proposes a sibling, not the locked file
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);

        DocumentController third(nullptr);
        third.setInteractive(false);
        third.setLockChoice(DocumentController::LockChoice::OpenAnyway);
        QVERIFY(third.openProject(path));
        QVERIFY(!third.isReadOnly());
        // Open Anyway saves to the file but leaves first its lock: closing third does not unlock
        // first's project (the command-line tool keeps refusing while first has it open).
        QVERIFY(third.project()->take(0)->insertCut(2345).ok());
        QVERIFY(third.save());
        {
            ProjectLock probe(path);
            QCOMPARE(probe.tryLock(), ProjectLock::Result::HeldByOther);
        }
        QVERIFY(third.newProject());
        QVERIFY(QFile::exists(ProjectLock::lockPathFor(path)));
        {
            ProjectLock probe(path);
            QCOMPARE(probe.tryLock(), ProjectLock::Result::HeldByOther);
            QVERIFY2(probe.holder().contains(QString::number(QCoreApplication::applicationPid())), qPrintable(probe.holder()));
        }
        // first's next save is refused: third saved the file meanwhile.
        QVERIFY(first.project()->take(0)->insertCut(3456).ok());
        QVERIFY(!first.save());
        DocumentController fourth(nullptr);
        fourth.setInteractive(false);
        fourth.setLockChoice(DocumentController::LockChoice::Cancel);
        QVERIFY(!fourth.openProject(path));

        std::unique_ptr<QMessageBox> box(DocumentController::createLockQuestion(nullptr, path, QStringLiteral("process 1")));
        QVERIFY(box->text().contains(QStringLiteral("open in another MocapCut window")));
        QStringList buttons;
        for (QAbstractButton *b : box->buttons())
            buttons << stripMnemonic(b->text());
        QVERIFY2(buttons.contains(QStringLiteral("Open Read-Only")) && buttons.contains(QStringLiteral("Open Anyway")),
                 qPrintable(buttons.join(QLatin1Char('|'))));
    }

private:
    QTemporaryDir mRecovery;
};

QTEST_MAIN(TestEditingWorkflow)
#include "tst_editingworkflow.moc"
