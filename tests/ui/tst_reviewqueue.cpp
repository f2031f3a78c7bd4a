// SPDX-License-Identifier: GPL-3.0-or-later
// The review queue of a take (Take ▸ Review Proposals) on a real proposal: 13_30 proposed by
// the library learned from 13_29 curated from its ground truth (as `project add` does once a
// project has a curated take), so it has candidate cuts with confidences and suggested labels.
// Reviewed with key presses on the window: least confident first, the chart centred and the
// player looping a second either side of a cut; A accepts and goes on, so a review of right
// proposals is one key per proposal; R rejects (a cut deleted and remembered, a suggestion
// dismissed); the arrows nudge; N skips; Esc ends; every decision is one undo entry and undo
// restores the take exactly (and takes the review back to the proposal it touched).
#include "analysis/bonedirections.h"
#include "analysis/detector.h"
#include "analysis/evaluation.h"
#include "chart/signalchart.h"
#include "library/curatedlibrary.h"
#include "document/project.h"
#include "project/projectio.h"
#include "document/reviewsession.h"
#include "playback/playbackcontroller.h"
#include "retrieval/labellibrary.h"
#include "review/reviewbar.h"
#include "review/reviewcontroller.h"
#include "window/documentcontroller.h"
#include "window/mainwindow.h"
#include "window/shortcutsdialog.h"

#include <QAction>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTest>
#include <QUndoStack>

using namespace mocapcut;

namespace {

QString dataFile(const QString &relative) { return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/") + relative; }

MotionDocument *addTake(Project &project, const QString &name)
{
    TakeData data;
    LoadError error;
    DetectionParams params;
    params.method = QStringLiteral("changepoint");
    if (!loadNewTake(dataFile(QStringLiteral("cmu/bvh/%1.bvh").arg(name)), data, error, true, {}, params))
        qFatal("cannot load %s: %s", qPrintable(name), qPrintable(error.toString()));
    return project.take(project.addTake(std::move(data)));
}

bool curate(MotionDocument &doc, const QString &name)
{
    QString why;
    const std::optional<GroundTruth> gt = GroundTruth::readFile(dataFile(QStringLiteral("groundtruth/%1.json").arg(name)), &why);
    CutList cuts;
    return gt && curatedCutsFromTruth(*gt, doc.frameCount(), cuts).isEmpty() && applyCuratedCuts(doc, cuts).isEmpty();
}

/** 13_29 curated, 13_30 proposed by the library of it (the current take); the window shows 13_30. */
MotionDocument *proposedTake(MainWindow &w)
{
    Project &project = *w.documents()->project();
    MotionDocument *curated = addTake(project, QStringLiteral("13_29"));
    if (!curate(*curated, QStringLiteral("13_29")))
        qFatal("cannot curate 13_29");
    MotionDocument *doc = addTake(project, QStringLiteral("13_30"));
    const LabelLibrary library = LabelLibrary::build(curatedTakesOf(project, doc));
    const BoneMap &map = doc->features()->boneMap;
    const LibraryProposal proposal =
        library.propose(*doc->features(), computeBoneDirections(doc->take(), map), restBoneLengths(doc->take(), map));
    if (!applyLibraryProposal(*doc, proposal).ok())
        qFatal("the library proposed nothing");
    w.documents()->setCurrentDocument(doc);
    return doc;
}

int candidateCount(const MotionDocument &doc)
{
    int n = 0;
    for (const Cut &c : doc.cutList().cuts())
        n += c.isConfirmed() ? 0 : 1;
    return n;
}

/** A key on the chart, where the focus is while the user watches. */
void key(MainWindow &w, Qt::Key k, Qt::KeyboardModifiers mods = Qt::NoModifier)
{
    QTest::keyClick(w.chart(), k, mods);
}

} // namespace

class TestReviewQueue : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("MocapCutTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_reviewqueue"));
        QSettings().clear();
    }

    /** The queue: every candidate and every shown suggestion, least confident first. */
    void queueIsLeastConfidentFirst()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        MotionDocument *doc = proposedTake(w);
        const std::vector<ReviewItem> queue = ReviewSession::queueOf(*doc);
        QCOMPARE(int(queue.size()), candidateCount(*doc) + doc->pendingSuggestionCount());
        int cuts = 0, labels = 0;
        for (size_t i = 0; i < queue.size(); ++i) {
            if (i > 0)
                QVERIFY(queue[i - 1].confidence <= queue[i].confidence);
            QVERIFY(queue[i].confidence >= 0.0 && queue[i].confidence <= 1.0);
            if (queue[i].kind == ReviewItem::Kind::Cut) {
                ++cuts;
                const Cut &c = doc->cut(doc->indexOfCut(queue[i].frame));
                QCOMPARE(queue[i].confidence, candidateConfidence(c.evidence));
            } else {
                ++labels;
            }
        }
        QVERIFY(cuts >= 3);
        QVERIFY(labels >= 3);
        // The confidences differ: least confident first is an order, not the frame order.
        QVERIFY(queue.front().confidence < queue.back().confidence);
    }

    /** Right proposals: one A per proposal confirms every cut and accepts every label; undo takes it all back. */
    void oneKeyPerRightProposal()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        w.show();
        MotionDocument *doc = proposedTake(w);
        const TakeData before = doc->data();
        const SuggestedLabels suggestions = doc->suggestions();
        const int proposals = int(ReviewSession::queueOf(*doc).size());
        const int entries = doc->undoStack()->count();
        ReviewController *review = w.reviewController();

        // In the Take menu, with its shortcut.
        auto *takeMenu = w.menuBar()->findChild<QMenu *>(QStringLiteral("takeMenu"));
        QVERIFY(takeMenu->actions().contains(review->action()));
        QCOMPARE(review->action()->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_R));
        review->action()->trigger();
        QVERIFY(review->isActive());
        QVERIFY(review->bar()->isVisible());
        QCOMPARE(review->bar()->progressText(), QStringLiteral("Reviewing 1 of %1").arg(proposals));

        for (int i = 0; i < proposals; ++i) {
            QVERIFY2(review->isActive(), qPrintable(QStringLiteral("ended after %1 of %2").arg(i).arg(proposals)));
            key(w, Qt::Key_A);
        }
        QVERIFY(!review->isActive());
        QVERIFY(!review->bar()->isVisible());
        QVERIFY(w.statusBar()->currentMessage().contains(QStringLiteral("%1 accepted").arg(proposals)));
        QCOMPARE(doc->undoStack()->count(), entries + proposals);
        QCOMPARE(candidateCount(*doc), 0);
        QCOMPARE(doc->pendingSuggestionCount(), 0);
        QCOMPARE(doc->cutList().cutFrames(), before.cuts.cutFrames()); // confirmed where proposed
        for (int c = 0; c < doc->clipCount(); ++c) {
            const Clip clip = doc->clip(c);
            if (const SuggestedLabel *s = dominantSuggestion(suggestions, clip.first, clip.last))
                QCOMPARE(clip.label, s->label);
        }
        QCOMPARE(doc->suggestions(), suggestions);

        for (int i = 0; i < proposals; ++i)
            doc->undoStack()->undo();
        QCOMPARE(doc->cutList(), before.cuts);
        QCOMPARE(doc->suggestions(), before.suggestions);
    }

    /** The current proposal is centred and looped; reject, nudge, skip and undo are exact. */
    void rejectNudgeSkipAndUndo()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        w.show();
        MotionDocument *doc = proposedTake(w);
        const CutList cutsBefore = doc->cutList();
        const SuggestedLabels suggestionsBefore = doc->suggestions();
        const int entries = doc->undoStack()->count();
        ReviewController *review = w.reviewController();
        review->start();
        const ReviewSession *s = review->session();
        QVERIFY(s);
        const int second = 120; // 13_30 is 120 fps

        // Go to the first cut of the queue (N skips what comes before it, without an edit).
        int skipped = 0;
        while (s->item(s->current()).kind != ReviewItem::Kind::Cut) {
            key(w, Qt::Key_N);
            ++skipped;
        }
        QCOMPARE(s->current(), skipped);
        QCOMPARE(doc->undoStack()->count(), entries);
        int cut = s->item(s->current()).frame;
        QCOMPARE(review->bar()->itemText(), QStringLiteral("Proposed cut at frame %1 (%2 s)").arg(cut).arg(cut / 120.0, 0, 'f', 2));
        QVERIFY(review->bar()->confidenceText().startsWith(QStringLiteral("confidence ")));
        // The player loops one second either side of it; the chart is centred on it.
        PlaybackController *player = w.playback();
        QVERIFY(player->isLooping());
        QVERIFY(player->isPlaying());
        QCOMPARE(player->rangeFirst(), std::max(0, cut - second));
        QCOMPARE(player->rangeLast(), std::min(doc->frameCount() - 1, cut + second));
        const double centre = 0.5 * (w.chart()->visibleRange().first() + w.chart()->visibleRange().last());
        QVERIFY2(std::abs(centre - cut) < 1.0 || cut < 3 * second || cut > doc->frameCount() - 3 * second, qPrintable(QString::number(centre)));
        QCOMPARE(w.chart()->selectedCutFrame(), cut);

        // Right, Right, Shift+Right, Left: the cut moves 11 frames in one undo entry (nudges of
        // one cut in a row are one gesture, like a drag).
        key(w, Qt::Key_Right);
        key(w, Qt::Key_Right);
        key(w, Qt::Key_Right, Qt::ShiftModifier);
        QCOMPARE(doc->indexOfCut(cut), -1);
        QVERIFY(doc->indexOfCut(cut + 12) >= 0);
        QVERIFY(doc->cut(doc->indexOfCut(cut + 12)).isConfirmed());
        QCOMPARE(doc->undoStack()->count(), entries + 1);
        QCOMPARE(review->bar()->itemText(), QStringLiteral("Cut nudged to frame %1 (%2 s)").arg(cut + 12).arg((cut + 12) / 120.0, 0, 'f', 2));
        key(w, Qt::Key_Left);
        QVERIFY(doc->indexOfCut(cut + 11) >= 0);
        QCOMPARE(doc->undoStack()->count(), entries + 1);
        QCOMPARE(player->rangeFirst(), std::max(0, cut + 11 - second));

        // Undo takes the whole run back: the cut is the candidate it was, still to review.
        const int nudged = s->current();
        doc->undoStack()->undo();
        QVERIFY(doc->indexOfCut(cut) >= 0);
        QVERIFY(!doc->cut(doc->indexOfCut(cut)).isConfirmed());
        QCOMPARE(s->current(), nudged);
        QCOMPARE(s->item(nudged).frame, cut);
        QCOMPARE(s->outcome(nudged), ReviewOutcome::Open);
        QVERIFY(s->isPending(nudged));

        // Nudged there and back leaves no entry and the candidate as it was.
        key(w, Qt::Key_Right);
        key(w, Qt::Key_Left);
        QCOMPARE(doc->undoStack()->index(), entries);
        QVERIFY(!doc->cut(doc->indexOfCut(cut)).isConfirmed());
        QCOMPARE(s->outcome(nudged), ReviewOutcome::Open);

        // A run that ends with N is closed: nudging after coming back is a new entry.
        key(w, Qt::Key_Right, Qt::ShiftModifier);
        QCOMPARE(doc->undoStack()->index(), entries + 1);
        key(w, Qt::Key_N);
        key(w, Qt::Key_N, Qt::ShiftModifier);
        QCOMPARE(s->current(), nudged);
        key(w, Qt::Key_Right, Qt::ShiftModifier);
        QCOMPARE(doc->undoStack()->index(), entries + 2);
        QVERIFY(doc->indexOfCut(cut + 20) >= 0);
        doc->undoStack()->undo();
        QVERIFY(doc->indexOfCut(cut + 10) >= 0);
        QCOMPARE(s->item(s->current()).frame, cut + 10);
        cut += 10;
        // The review stands on the nudged cut again (its outcome says so).
        QCOMPARE(s->current(), nudged);
        QCOMPARE(s->outcome(nudged), ReviewOutcome::Moved);

        // R on the nudged cut deletes it, and the review goes on.
        const int current = s->current();
        key(w, Qt::Key_R);
        QCOMPARE(doc->indexOfCut(cut), -1);
        QVERIFY(s->current() > current);
        QCOMPARE(s->outcome(current), ReviewOutcome::Rejected);

        // Reject the next label suggestion: dismissed (the clip shows none), one entry.
        while (!s->isFinished() && s->item(s->current()).kind != ReviewItem::Kind::Label)
            key(w, Qt::Key_N);
        QVERIFY(!s->isFinished());
        const int labelItem = s->current();
        const SuggestedLabel dismissed = s->item(labelItem).suggestion;
        const int clip = s->clipOfLabel(labelItem);
        QVERIFY(review->bar()->itemText().contains(dismissed.label));
        QCOMPARE(player->rangeFirst(), doc->clip(clip).first); // a label loops its clip
        QCOMPARE(player->rangeLast(), doc->clip(clip).last);
        const int beforeDismiss = doc->undoStack()->count();
        key(w, Qt::Key_R);
        QCOMPARE(doc->undoStack()->count(), beforeDismiss + 1);
        QVERIFY(std::find(doc->suggestions().begin(), doc->suggestions().end(), dismissed) == doc->suggestions().end());
        QCOMPARE(doc->clip(clip).label, QString());
        QVERIFY(doc->suggestionFor(clip) == nullptr || *doc->suggestionFor(clip) != dismissed);

        // Undo brings the suggestion back and the review to it.
        doc->undoStack()->undo();
        QVERIFY(std::find(doc->suggestions().begin(), doc->suggestions().end(), dismissed) != doc->suggestions().end());
        QCOMPARE(s->current(), labelItem);
        QVERIFY(s->isPending(labelItem));

        // A text field keeps its letters: typing "a" in a line edit of the window accepts nothing.
        auto *field = new QLineEdit(&w);
        field->show();
        const int typed = doc->undoStack()->count();
        QTest::keyClick(field, Qt::Key_A);
        QCOMPARE(field->text(), QStringLiteral("a"));
        QCOMPARE(doc->undoStack()->count(), typed);
        delete field;

        // Esc ends the review; what was decided stays; undo of everything restores the take exactly.
        key(w, Qt::Key_Escape);
        QVERIFY(!review->isActive());
        QVERIFY(!review->bar()->isVisible());
        QVERIFY(!player->isPlaying());
        while (doc->undoStack()->count() > entries && doc->undoStack()->index() > entries)
            doc->undoStack()->undo();
        QCOMPARE(doc->cutList(), cutsBefore);
        QCOMPARE(doc->suggestions(), suggestionsBefore);
    }

    /** Without a review the review's letters do nothing; a take without proposals says so. */
    void keysAreTheWindowsOutsideAReview()
    {
        MainWindow w;
        w.documents()->setInteractive(false);
        w.show();
        MotionDocument *doc = proposedTake(w);
        const int entries = doc->undoStack()->count();
        w.playback()->setFrame(500);
        key(w, Qt::Key_A);
        key(w, Qt::Key_R);
        QCOMPARE(doc->undoStack()->count(), entries);

        // Everything settled: nothing to review.
        doc->acceptAllSuggestions();
        const std::vector<int> frames = doc->cutList().cutFrames();
        doc->confirmCuts(QList<int>(frames.begin(), frames.end()));
        w.reviewController()->start();
        QVERIFY(!w.reviewController()->isActive());
        QVERIFY(w.statusBar()->currentMessage().startsWith(QStringLiteral("Nothing to review")));

        // Help ▸ Keyboard Shortcuts lists the review's keys.
        bool listed = false;
        for (const ShortcutRow &row : ShortcutsDialog::gestureRows())
            listed = listed || (row.keys == QLatin1String("A") && row.what.contains(QStringLiteral("Accept the proposal")));
        QVERIFY(listed);
    }
};

QTEST_MAIN(TestReviewQueue)
#include "tst_reviewqueue.moc"
