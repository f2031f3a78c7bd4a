// SPDX-License-Identifier: GPL-3.0-or-later
// The library detector in the editor, on the annotated CMU takes of tests/data: a take added
// to a project that holds curated takes (curated as `project import-truth` does) gets the
// library's candidates and suggested labels, shown as suggestions in the clip list; accepting
// one or all is exact under undo/redo and never replaces a typed label; curating another take
// changes the proposals without a restart; no curated take gives a message and the change
// points; cancel keeps what the take had; a saved project shows its suggestions again.
#include "analysis/evaluation.h"
#include "chart/signalchart.h"
#include "clirunner.h"
#include "clips/cliplistview.h"
#include "clips/clipspanel.h"
#include "clips/cliptablemodel.h"
#include "library/cachedchoice.h"
#include "library/curatedlibrary.h"
#include "library/libraryproposer.h"
#include "document/project.h"
#include "project/projectio.h"
#include "project/takecache.h"
#include "panels/detectionpanel.h"
#include "uitestutil.h"
#include "window/documentcontroller.h"
#include "window/mainwindow.h"
#include "window/preferences.h"

#include <QAction>
#include <QComboBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace mocapcut;

namespace {

constexpr int kTimeoutMs = 120000; // FK, library and proposals of 20-40 s takes on a busy 2-core machine

QString take(const char *name) { return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/") + QLatin1String(name) + QStringLiteral(".bvh"); }
QString truth(const char *name) { return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/groundtruth/") + QLatin1String(name) + QStringLiteral(".json"); }

/** A take as the editor adds it: read, features, the change-point candidates. */
MotionDocument *addTake(Project &project, const char *name)
{
    TakeData data;
    LoadError error;
    DetectionParams params;
    params.method = QStringLiteral("changepoint");
    if (!loadNewTake(take(name), data, error, true, {}, params))
        qFatal("cannot load %s: %s", name, qPrintable(error.toString()));
    return project.take(project.addTake(std::move(data)));
}

/** What `project import-truth` does to a take: confirmed cuts and labels from its ground truth. */
bool curate(MotionDocument *doc, const char *name)
{
    QString error;
    const std::optional<GroundTruth> gt = GroundTruth::readFile(truth(name), &error);
    CutList cuts;
    if (!gt || !curatedCutsFromTruth(*gt, doc->frameCount(), cuts).isEmpty())
        return false;
    return applyCuratedCuts(*doc, cuts).isEmpty();
}

/** 13_29 and 14_14 curated from their ground truth: two curated takes of two performers, enough for the Automatic choice. */
bool curateTwoTakes(Project &project)
{
    return curate(addTake(project, "13_29"), "13_29") && curate(addTake(project, "14_14"), "14_14");
}

/** The label the clip containing frame shows as a suggestion in the clip list (empty: none). */
QString suggestedAt(const ClipTableModel &model, const MotionDocument &doc, int frame)
{
    return model.data(model.index(doc.clipAt(frame), ClipTableModel::LabelColumn), ClipTableModel::SuggestedLabelRole).toString();
}

QStringList labels(const MotionDocument &doc)
{
    QStringList out;
    for (int i = 0; i < doc.clipCount(); ++i)
        out << doc.clip(i).label;
    return out;
}

/** Frames in the middle of 13_30's segments and their true labels. */
const std::vector<std::pair<int, QString>> &middlesOf1330()
{
    static const std::vector<std::pair<int, QString>> m{{108, QStringLiteral("JumpJack")}, {510, QStringLiteral("Twist")},
                                                         {1110, QStringLiteral("KneeRaise")}, {1674, QStringLiteral("Squat")},
                                                         {2200, QStringLiteral("Jog")}};
    return m;
}

} // namespace

class TestLibraryProposals : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { qRegisterMetaType<MotionDocument *>(); }

    void newTakeLearnsFromCuratedTakes()
    {
        Project project;
        LibraryProposer proposer(&project);
        proposer.setDebounceInterval(50);
        MotionDocument *t1329 = addTake(project, "13_29");
        QVERIFY(curate(t1329, "13_29"));
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle(), kTimeoutMs);
        QCOMPARE(proposer.curatedTakeCount(), 1);

        // The user adds 13_30: the change-point candidates it came with become the library's.
        MotionDocument *doc = addTake(project, "13_30");
        QCOMPARE(doc->detectionParams().method, QStringLiteral("changepoint"));
        QSignalSpy applied(&proposer, &LibraryProposer::proposalApplied);
        QSignalSpy busy(&proposer, &LibraryProposer::busyChanged);
        proposer.takeOpened(doc);
        QVERIFY(proposer.isBusy());
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle(), kTimeoutMs);
        QCOMPARE(applied.count(), 1);
        QVERIFY(busy.count() >= 2); // on, then off
        QCOMPARE(doc->detectionParams().method, QStringLiteral("library"));
        QCOMPARE(doc->undoStack()->count(), 1);
        QVERIFY(doc->cutCount() >= 3);
        for (const Cut &c : doc->cutList().cuts()) {
            QVERIFY(!c.isConfirmed());
            QCOMPARE(c.evidence.detector, QStringLiteral("library"));
        }
        QVERIFY(doc->detection() && !doc->detection()->filtered.empty());

        // The clip list shows them as suggestions: greyed, italic, with confidence, not as labels.
        ClipsPanel panel;
        panel.setDocument(doc);
        const ClipTableModel &model = *panel.view()->clipModel();
        // 13_29 knows 4 of 13_30's 5 exercises (not Jog): each suggested where the truth has it.
        for (const auto &[frame, label] : middlesOf1330()) {
            if (label == QLatin1String("Jog"))
                QVERIFY(suggestedAt(model, *doc, frame) != label);
            else
                QCOMPARE(suggestedAt(model, *doc, frame), label);
        }
        const int twist = doc->clipAt(510);
        const QModelIndex cell = model.index(twist, ClipTableModel::LabelColumn);
        QVERIFY(model.data(cell, Qt::DisplayRole).toString().startsWith(QStringLiteral("Twist? ")));
        QVERIFY(model.data(cell, Qt::FontRole).value<QFont>().italic());
        QVERIFY(model.data(cell, Qt::ForegroundRole).isValid());
        QCOMPARE(model.data(cell, Qt::EditRole).toString(), QString()); // editing starts from no label
        const double confidence = model.data(cell, ClipTableModel::SuggestionConfidenceRole).toDouble();
        QVERIFY(confidence > 0.5 && confidence <= 1.0);
        QVERIFY(labels(*doc).join(QString()).isEmpty());
        QVERIFY(!panel.findChild<QWidget *>(QStringLiteral("suggestionBar"))->isHidden());

        // Accept one (the selected clip): one undo entry, exact undo and redo.
        const int entries = doc->undoStack()->count();
        panel.view()->setCurrentClip(twist);
        QVERIFY(panel.acceptSuggestionAction()->isEnabled());
        panel.acceptSuggestionAction()->trigger();
        QCOMPARE(doc->undoStack()->count(), entries + 1);
        QCOMPARE(doc->clip(twist).label, QStringLiteral("Twist"));
        QCOMPARE(model.data(cell, Qt::DisplayRole).toString(), QStringLiteral("Twist"));
        QVERIFY(!model.data(cell, Qt::FontRole).isValid());
        doc->undoStack()->undo();
        QCOMPARE(doc->clip(twist).label, QString());
        QCOMPARE(suggestedAt(model, *doc, 510), QStringLiteral("Twist"));
        doc->undoStack()->redo();
        QCOMPARE(doc->clip(twist).label, QStringLiteral("Twist"));

        // A label the user types (through the list) is never overwritten by Accept All.
        const int squat = doc->clipAt(1674);
        QVERIFY(panel.view()->clipModel()->setData(model.index(squat, ClipTableModel::LabelColumn), QStringLiteral("deep squat")));
        QCOMPARE(suggestedAt(model, *doc, 1674), QString()); // hidden behind the typed label
        const QStringList beforeAll = labels(*doc);
        const int beforeAllEntries = doc->undoStack()->count();
        QVERIFY(panel.acceptAllSuggestionsAction()->isEnabled());
        panel.acceptAllSuggestionsAction()->trigger();
        QCOMPARE(doc->undoStack()->count(), beforeAllEntries + 1); // one entry for all
        QCOMPARE(doc->clip(squat).label, QStringLiteral("deep squat"));
        QCOMPARE(doc->clip(twist).label, QStringLiteral("Twist"));
        QCOMPARE(doc->clip(doc->clipAt(108)).label, QStringLiteral("JumpJack"));
        QCOMPARE(doc->pendingSuggestionCount(), 0);
        QVERIFY(panel.findChild<QWidget *>(QStringLiteral("suggestionBar"))->isHidden());
        const QStringList afterAll = labels(*doc);
        doc->undoStack()->undo();
        QCOMPARE(labels(*doc), beforeAll);
        doc->undoStack()->redo();
        QCOMPARE(labels(*doc), afterAll);
        doc->undoStack()->undo(); // back to: Twist accepted, "deep squat" typed

        // Curating another take (14_14) renews 13_30's proposals: no restart. 14_14 jogs, but it
        // is another performer: on 13_30's own scale (the performer gap) that is not enough.
        const int beforeRefresh = doc->undoStack()->index();
        MotionDocument *t1414 = addTake(project, "14_14");
        QVERIFY(curate(t1414, "14_14"));
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle() && applied.count() == 2, kTimeoutMs);
        QCOMPARE(proposer.curatedTakeCount(), 2);
        QCOMPARE(doc->undoStack()->index(), beforeRefresh + 1); // the refresh is an undo entry of 13_30
        QCOMPARE(doc->detectionParams().method, QStringLiteral("library")); // a take on the library stays on it
        QVERIFY(suggestedAt(model, *doc, 2200) != QStringLiteral("Jog"));
        for (const auto &[frame, label] : middlesOf1330()) {
            if (label == QLatin1String("Jog"))
                continue;
            const QString shown = doc->clip(doc->clipAt(frame)).label.isEmpty() ? suggestedAt(model, *doc, frame)
                                                                                 : doc->clip(doc->clipAt(frame)).label;
            QCOMPARE(shown, frame == 1674 ? QStringLiteral("deep squat") : label);
        }
        QCOMPARE(doc->clip(doc->clipAt(1674)).label, QStringLiteral("deep squat")); // still the user's
        const SuggestedLabels refreshed = doc->suggestions();
        doc->undoStack()->undo(); // the refresh undone, then redone: exactly
        doc->undoStack()->redo();
        QCOMPARE(doc->suggestions(), refreshed);

        // A take with a detector the user chose is left alone by the refresh.
        QCOMPARE(t1329->detectionParams().method, QStringLiteral("changepoint"));
    }

    /**
     * Labels learned only from other people's takes are said to need checking (across performers
     * the library recognises poorly, whatever the confidence; 14_14 against subject 13's 13_29,
     * not 13_30): in the status bar when proposed, and in the Clips panel's bar for as long as they wait, also after the
     * project is saved and opened again (the proposal record keeps it); undo takes it back.
     */
    void labelsFromAnotherPerformerAreSaidToNeedChecking()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("performers.mocapcut"));
        {
            Project project;
            LibraryProposer proposer(&project);
            proposer.setDebounceInterval(50);
            QVERIFY(curate(addTake(project, "13_29"), "13_29"));
            QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle(), kTimeoutMs);
            for (const char *name : {"13_30", "14_14"}) {
                QSignalSpy messages(&proposer, &LibraryProposer::message);
                MotionDocument *doc = addTake(project, name);
                proposer.takeOpened(doc);
                QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle(), kTimeoutMs);
                QCOMPARE(doc->detectionParams().method, QStringLiteral("library"));
                QVERIFY(!messages.isEmpty());
                const bool others = QByteArray(name) == "14_14";
                const QString text = messages.last().at(0).toString();
                QCOMPARE(text.contains(QStringLiteral("No curated take is of the performer of %1").arg(doc->name())), others);
                QCOMPARE(doc->proposal().labelsFromOtherPerformers, others);
                ClipsPanel panel;
                panel.setDocument(doc);
                QVERIFY(!doc->suggestions().empty());
                QCOMPARE(panel.findChild<QLabel *>(QStringLiteral("suggestionSummary"))->text().contains(QStringLiteral("other performers")),
                         others);
            }
            QString why;
            QVERIFY2(saveProject(project, path, &why), qPrintable(why));
            MotionDocument *doc = project.take(2);
            doc->undoStack()->undo(); // the proposal: back to the change points, no suggestions, no flag
            QVERIFY(!doc->proposal().labelsFromOtherPerformers);
        }
        LoadedProject loaded;
        LoadError error;
        QVERIFY2(loadProject(path, loaded, error), qPrintable(error.toString()));
        Project reopened;
        applyLoadedProject(reopened, std::move(loaded));
        QVERIFY(!reopened.take(1)->proposal().labelsFromOtherPerformers);
        QVERIFY(reopened.take(2)->proposal().labelsFromOtherPerformers);
        ClipsPanel panel;
        panel.setDocument(reopened.take(2));
        QVERIFY(panel.findChild<QLabel *>(QStringLiteral("suggestionSummary"))->text().contains(QStringLiteral("other performers")));
    }

    /**
     * The takes curating renews (the editor's refresh and import-truth's alike): change-point
     * candidates without a decision, the library's proposals even with a confirmed cut; not a
     * labelled or confirmed change-point take, another detector's, nor a curated one.
     */
    void whichTakesCuratingRenews()
    {
        Project project;
        MotionDocument *doc = addTake(project, "13_30");
        QVERIFY(renewsWithCuration(*doc));
        QVERIFY(doc->setClipLabel(0, QStringLiteral("JumpJack")).ok());
        QVERIFY(!renewsWithCuration(*doc)); // the user labelled a clip
        QVERIFY(doc->undoStack()->canUndo());
        doc->undoStack()->undo();
        QVERIFY(renewsWithCuration(*doc));
        QVERIFY(doc->confirmCuts({doc->cutList().cuts().front().frame}).ok());
        QVERIFY(!renewsWithCuration(*doc)); // the user confirmed a cut
        DetectionParams params = doc->detectionParams();
        params.method = QStringLiteral("library");
        QVERIFY(doc->setDetectionParams(params, false).ok());
        QVERIFY(renewsWithCuration(*doc)); // the library's proposals are renewed around what was confirmed
        params.method = QStringLiteral("swing");
        QVERIFY(doc->setDetectionParams(params, false).ok());
        QVERIFY(!renewsWithCuration(*doc)); // a detector the user chose
        MotionDocument *curated = addTake(project, "13_29");
        QVERIFY(curate(curated, "13_29"));
        QVERIFY(!renewsWithCuration(*curated));
    }

    void noCuratedTakeFallsBackToChangePoints()
    {
        Project project;
        LibraryProposer proposer(&project);
        proposer.setDebounceInterval(50);
        MotionDocument *doc = addTake(project, "13_30");
        // Two labels but no confirmed cut: not curated.
        QVERIFY(doc->setClipLabel(0, QStringLiteral("JumpJack")).ok());
        QVERIFY(doc->setClipLabel(1, QStringLiteral("Twist")).ok());
        MotionDocument *other = addTake(project, "13_29");
        QVERIFY(!proposer.hasLibrary());
        proposer.takeOpened(other);
        QTRY_VERIFY(proposer.isIdle());
        QCOMPARE(other->detectionParams().method, QStringLiteral("changepoint"));

        DetectionParams swing = other->detectionParams();
        swing.method = QStringLiteral("swing");
        QVERIFY(other->setDetectionParams(swing, true).ok());
        QSignalSpy message(&proposer, &LibraryProposer::message);
        QVERIFY(!proposer.propose(other));
        QCOMPARE(message.count(), 1);
        const QString text = message.first().first().toString();
        QVERIFY2(text.contains(QStringLiteral("no curated take")) && text.contains(QStringLiteral("change-point detector")), qPrintable(text));
        QCOMPARE(other->detectionParams().method, QStringLiteral("changepoint"));
        for (const Cut &c : other->cutList().cuts())
            QCOMPARE(c.evidence.detector, QStringLiteral("changepoint"));
        QVERIFY(other->suggestions().empty());
    }

    void cancelKeepsWhatTheTakeHad()
    {
        Project project;
        LibraryProposer proposer(&project);
        QVERIFY(curate(addTake(project, "14_14"), "14_14"));
        proposer.resetBaseline();
        MotionDocument *doc = addTake(project, "13_30");
        const CutList before = doc->cutList();
        QSignalSpy message(&proposer, &LibraryProposer::message);
        proposer.takeOpened(doc);
        QVERIFY(proposer.isBusy());
        proposer.cancel();
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle() && !proposer.isBusy(), kTimeoutMs);
        QCOMPARE(message.count(), 1);
        QVERIFY(message.first().first().toString().contains(QStringLiteral("cancelled")));
        QCOMPARE(doc->cutList(), before);
        QCOMPARE(doc->detectionParams().method, QStringLiteral("changepoint"));
        QVERIFY(doc->suggestions().empty());
        QCOMPARE(doc->undoStack()->count(), 0);
    }

    /** Saved, reopened: the suggestions are back and nothing is proposed again. */
    void reopenedProjectShowsItsSuggestions()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("library.mocapcut"));
        SuggestedLabels saved;
        CutList savedCuts;
        {
            Project project;
            LibraryProposer proposer(&project);
            QVERIFY(curate(addTake(project, "13_29"), "13_29"));
            MotionDocument *doc = addTake(project, "13_30");
            proposer.takeOpened(doc);
            QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle(), kTimeoutMs);
            QVERIFY(!doc->suggestions().empty());
            saved = doc->suggestions();
            savedCuts = doc->cutList();
            QString why;
            QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        }
        Project reopened;
        LibraryProposer proposer(&reopened);
        proposer.setDebounceInterval(50);
        LoadedProject loaded;
        LoadError error;
        QVERIFY2(loadProject(path, loaded, error), qPrintable(error.toString()));
        applyLoadedProject(reopened, std::move(loaded));
        proposer.resetBaseline();
        MotionDocument *doc = reopened.take(1);
        QCOMPARE(doc->suggestions(), saved);
        QCOMPARE(doc->cutList(), savedCuts);
        QCOMPARE(doc->detectionParams().method, QStringLiteral("library"));
        QVERIFY(doc->detection() && doc->detection()->candidates.size() == size_t(savedCuts.cutCount()));
        ClipTableModel model;
        model.setDocument(doc);
        QCOMPARE(suggestedAt(model, *doc, 510), QStringLiteral("Twist"));
        QTest::qWait(200); // longer than the debounce: nothing is re-proposed
        QVERIFY(proposer.isIdle());
        QCOMPARE(doc->undoStack()->count(), 0);
        QVERIFY(!reopened.isModified());
    }

    /**
     * Opened in the editor without its feature cache (moved to another machine, the cache in the
     * user's folder, the cache deleted): the curated take becomes readable only once it is read
     * again, which changes what the library can read, not what was curated: the other take's
     * saved proposals stay, with no undo entry and no change to save.
     */
    void reopenedWithoutItsCacheReproposesNothing()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("nocache.mocapcut"));
        CutList savedCuts;
        {
            // 13_30 first: the take the editor shows on opening; the curated 13_29 is read in the background.
            Project project;
            LibraryProposer proposer(&project);
            MotionDocument *doc = addTake(project, "13_30");
            QVERIFY(curate(addTake(project, "13_29"), "13_29"));
            QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle(), kTimeoutMs);
            QCOMPARE(doc->detectionParams().method, QStringLiteral("library"));
            savedCuts = doc->cutList();
            QString why;
            QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        }
        QDir(featureCacheDir(path, cacheLocationSetting())).removeRecursively();
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({path}));
        MotionDocument *doc = w.documents()->project()->take(0);
        QCOMPARE(doc->name(), QStringLiteral("13_30"));
        QTRY_VERIFY_WITH_TIMEOUT(w.libraryProposer()->isIdle() && isCurated(*w.documents()->project()->take(1)), kTimeoutMs);
        QTest::qWait(4 * LibraryProposer::kDebounceMs);
        QTRY_VERIFY_WITH_TIMEOUT(w.libraryProposer()->isIdle(), kTimeoutMs);
        QCOMPARE(doc->undoStack()->count(), 0);
        QCOMPARE(doc->cutList(), savedCuts);
        QVERIFY(!w.documents()->project()->isModified());
    }

    /** The editor: opening a curated project and a new take shows the new take's suggestions. */
    void editorProposesForAnAddedTake()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("curated.mocapcut"));
        {
            Project project;
            QVERIFY(curate(addTake(project, "13_29"), "13_29"));
            QString why;
            QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        }
        QSettings().remove(QStringLiteral("detection/newTakeMethod")); // the default: change points
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(w.openPaths({path}));
        QTRY_VERIFY_WITH_TIMEOUT(w.libraryProposer()->isIdle(), kTimeoutMs);
        QCOMPARE(w.documents()->project()->take(0)->undoStack()->count(), 0); // opening re-proposes nothing
        QVERIFY(w.openPaths({take("13_30")}));
        MotionDocument *doc = w.documents()->currentDocument();
        QCOMPARE(doc->name(), QStringLiteral("13_30"));
        // One curated take: nothing to compare the detectors on, the library learns from it.
        QTRY_VERIFY_WITH_TIMEOUT(w.libraryProposer()->isIdle() && doc->detectionParams().method == QLatin1String("library"), kTimeoutMs);
        const ClipTableModel &model = *w.clipList()->clipModel();
        for (const auto &[frame, label] : middlesOf1330())
            if (label != QLatin1String("Jog")) // 13_29 does not jog
                QCOMPARE(suggestedAt(model, *doc, frame), label);
        QVERIFY2(w.statusBar()->currentMessage().contains(QStringLiteral("learned from 1 curated take")), qPrintable(w.statusBar()->currentMessage()));
        auto *combo = w.detectionPanel()->findChild<QComboBox *>(QStringLiteral("detectionMethod"));
        QCOMPARE(combo->currentData().toString(), QStringLiteral("library"));
        // The chart's label strip shows them too, with a question mark, until one is accepted.
        const int twist = doc->clipAt(510);
        QCOMPARE(w.chart()->clipStripText(twist), QStringLiteral("%1 Twist?").arg(twist + 1));
        QVERIFY(doc->acceptSuggestion(twist).ok());
        QCOMPARE(w.chart()->clipStripText(twist), QStringLiteral("%1 Twist").arg(twist + 1));
        doc->undoStack()->undo();
        QCOMPARE(w.chart()->clipStripText(twist), QStringLiteral("%1 Twist?").arg(twist + 1));
        // The curated takes keep the detector they had.
        QCOMPARE(w.documents()->project()->take(0)->detectionParams().method, QStringLiteral("changepoint"));
    }

    /**
     * Automatic with two curated takes: each held out from the other decides between the
     * library and the change points, the added take gets the winner and the status bar says why.
     */
    void automaticChoosesFromCuratedTakes()
    {
        Project project;
        LibraryProposer proposer(&project);
        proposer.setDebounceInterval(50);
        QVERIFY(curateTwoTakes(project));
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle(), kTimeoutMs);
        QSignalSpy messages(&proposer, &LibraryProposer::message);
        MotionDocument *doc = addTake(project, "13_30");
        proposer.takeOpened(doc);
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle() && proposer.choice(), kTimeoutMs);
        const DetectorChoice choice = *proposer.choice();
        QCOMPARE(choice.heldOutTakes, 2);
        QCOMPARE(doc->detectionParams().method, choice.method);
        if (choice.method == QLatin1String("changepoint"))
            QCOMPARE(doc->detectionParams().param, choice.param);
        QVERIFY(!messages.isEmpty());
        QVERIFY(messages.last().at(0).toString().endsWith(LibraryProposer::tr("Automatic detector: %1").arg(choice.explanation())));
        // The user's explicit choice of the library is always honoured.
        QVERIFY(proposer.propose(doc));
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle(), kTimeoutMs);
        QCOMPARE(doc->detectionParams().method, QStringLiteral("library"));
    }

    /**
     * The editor keeps the Automatic choice where `mocapcut-cli` does (automatic-choice.json in
     * the project's cache folder) under the same key: the command line reuses the editor's
     * choice, and an editor opened later reuses the kept one instead of holding every curated
     * take out again (seconds with hundreds of them).
     */
    void automaticChoiceIsKeptWithTheProject()
    {
        REQUIRE_CLI();
        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("curated.mocapcut"));
        {
            Project project;
            QVERIFY(curateTwoTakes(project));
            QString why;
            QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        }
        QSettings().remove(QStringLiteral("detection/newTakeMethod"));
        const QString kept = detectorChoicePath(featureCacheDir(path, cacheLocationSetting()));
        // An editor session: the project opened, 13_30 added and proposed (Automatic).
        const auto openAndAdd = [&path](MainWindow &w) {
            w.documents()->setInteractive(false);
            QVERIFY(w.openPaths({path}));
            QTRY_VERIFY_WITH_TIMEOUT(w.libraryProposer()->isIdle(), kTimeoutMs);
            QVERIFY(w.openPaths({take("13_30")}));
            QTRY_VERIFY_WITH_TIMEOUT(w.libraryProposer()->isIdle() && w.libraryProposer()->choice(), kTimeoutMs);
        };
        QString explanation;
        {
            MainWindow w;
            openAndAdd(w);
            if (QTest::currentTestFailed())
                return;
            // Up to the count of takes ("on 2 curated take(s)": this test loads no English plurals).
            explanation = w.libraryProposer()->choice()->explanation().section(QStringLiteral(", on "), 0, 0);
            QVERIFY2(QFile::exists(kept), qPrintable(kept));
        }
        // The command line: the same curated takes, the editor's choice, nothing held out again.
        const testing::CliRun cli = testing::runCli({QStringLiteral("detect"), take("13_31"), QStringLiteral("--library"), path});
        QVERIFY2(cli.exitCode == 0, cli.err.constData());
        QVERIFY2(!cli.err.contains("choosing the detector"), cli.err.constData());
        QVERIFY2(QString::fromUtf8(cli.err).contains(explanation), cli.err.constData());

        // The kept file is what decides: say the change points won, and a new editor proposes with them.
        QFile file(kept);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QJsonObject o = QJsonDocument::fromJson(file.readAll()).object();
        file.close();
        o.insert(QStringLiteral("method"), QStringLiteral("changepoint"));
        o.insert(QStringLiteral("changepointEdits"), 1.5);
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(QJsonDocument(o).toJson());
        file.close();
        MainWindow w;
        openAndAdd(w);
        if (QTest::currentTestFailed())
            return;
        const MotionDocument *doc = w.documents()->currentDocument();
        QCOMPARE(doc->name(), QStringLiteral("13_30"));
        QCOMPARE(w.libraryProposer()->choice()->method, QStringLiteral("changepoint"));
        QCOMPARE(w.libraryProposer()->choice()->changepointEdits, 1.5);
        QCOMPARE(doc->detectionParams().method, QStringLiteral("changepoint"));
    }

    /**
     * Takes opened together (several files in File ▸ Open Take(s), or dropped at once): the
     * second cancels the work started for the first, which stops before it has proposed
     * anything; the work starts again and proposes for both, once each.
     */
    void takesOpenedTogetherAreAllProposed()
    {
        Project project;
        LibraryProposer proposer(&project);
        proposer.setDebounceInterval(50);
        QVERIFY(curateTwoTakes(project));
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle(), kTimeoutMs);
        MotionDocument *first = addTake(project, "13_30");
        MotionDocument *second = addTake(project, "13_31");
        QSignalSpy applied(&proposer, &LibraryProposer::proposalApplied);
        proposer.takeOpened(first);
        proposer.takeOpened(second); // cancels the job just started for the first
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle() && !proposer.isBusy(), kTimeoutMs);
        QVERIFY(proposer.choice());
        const QString method = proposer.choice()->method;
        for (MotionDocument *doc : {first, second}) {
            QCOMPARE(doc->detectionParams().method, method);
            if (method == QLatin1String("library")) {
                QCOMPARE(doc->undoStack()->count(), 1);
                QVERIFY(doc->cutCount() >= 3);
            }
        }
        QCOMPARE(applied.count(), method == QLatin1String("library") ? 2 : 0);
    }

    /** With "Learn from curated takes" off, an added take keeps the new-take detector's cuts. */
    void learningCanBeTurnedOff()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("curated.mocapcut"));
        {
            Project project;
            QVERIFY(curate(addTake(project, "13_29"), "13_29"));
            QString why;
            QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        }
        QSettings().remove(QStringLiteral("detection/newTakeMethod"));
        Preferences::instance().setLearnFromProject(false);
        MainWindow w;
        w.documents()->setInteractive(false);
        QVERIFY(!w.libraryProposer()->isAutomatic());
        QVERIFY(w.openPaths({path}));
        QTRY_VERIFY_WITH_TIMEOUT(w.libraryProposer()->isIdle(), kTimeoutMs);
        QVERIFY(w.openPaths({take("13_30")}));
        MotionDocument *doc = w.documents()->currentDocument();
        QCOMPARE(doc->name(), QStringLiteral("13_30"));
        QTRY_VERIFY_WITH_TIMEOUT(w.libraryProposer()->isIdle(), kTimeoutMs);
        QTest::qWait(200);
        QCOMPARE(doc->detectionParams().method, QStringLiteral("changepoint"));
        QVERIFY(doc->suggestions().empty());
        // Turned on again (the Preferences dialog's checkbox): the next added take learns.
        Preferences::instance().setLearnFromProject(true);
        QVERIFY(w.libraryProposer()->isAutomatic());
        QVERIFY(w.openPaths({take("14_14")}));
        MotionDocument *next = w.documents()->currentDocument();
        QCOMPARE(next->name(), QStringLiteral("14_14"));
        QTRY_VERIFY_WITH_TIMEOUT(w.libraryProposer()->isIdle() && next->detectionParams().method == QLatin1String("library"), kTimeoutMs);
        QVERIFY(!next->suggestions().empty());
    }

    /** The method combo offers the library; choosing it proposes in the background. */
    void detectionPanelOffersTheLibrary()
    {
        Project project;
        LibraryProposer proposer(&project);
        QVERIFY(curate(addTake(project, "13_29"), "13_29"));
        proposer.resetBaseline();
        MotionDocument *doc = addTake(project, "13_30");
        DetectionPanel panel;
        panel.setLibraryProposer(&proposer);
        panel.setDocument(doc);
        auto *combo = panel.findChild<QComboBox *>(QStringLiteral("detectionMethod"));
        const int library = combo->findData(QStringLiteral("library"));
        QVERIFY(library >= 0);
        QCOMPARE(combo->itemText(library), QStringLiteral("Learned from this project"));
        combo->setCurrentIndex(library);
        QTRY_VERIFY_WITH_TIMEOUT(proposer.isIdle(), kTimeoutMs);
        QCOMPARE(doc->detectionParams().method, QStringLiteral("library"));
        QCOMPARE(combo->currentData().toString(), QStringLiteral("library"));
        QVERIFY(!panel.paramSlider()->isEnabled()); // the library learns where to cut
        QVERIFY(panel.findChild<QLabel *>(QStringLiteral("detectionSummary"))->text().contains(QStringLiteral("suggested label")));
    }
};

QTEST_MAIN(TestLibraryProposals)
#include "tst_libraryproposals.moc"
