// SPDX-License-Identifier: GPL-3.0-or-later
#include "clips/cliplistview.h"
#include "clips/cliptablemodel.h"
#include "clips/labeldelegate.h"
#include "playback/playbackcontroller.h"
#include "uitestutil.h"

#include <QAbstractItemModelTester>
#include <QCompleter>
#include <QIcon>
#include <QAbstractItemView>
#include <QLineEdit>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <algorithm>

using namespace mocapcut;
using namespace mocapcut::uitest;

class TestClipListView : public QObject {
    Q_OBJECT
private:
    std::unique_ptr<MotionDocument> mDoc;
    std::unique_ptr<ClipListView> mView;

private slots:
    void init()
    {
        mDoc = loadDocument();
        mView = std::make_unique<ClipListView>();
        mView->resize(600, 500);
        mView->setDocument(mDoc.get());
        mView->labelDelegate()->setVocabularyProvider([] { return QStringList{"walk", "jump", "wave"}; });
        mView->show();
        QVERIFY(QTest::qWaitForWindowExposed(mView.get()));
    }
    void cleanup()
    {
        mView.reset();
        mDoc.reset();
    }

    /** The loop column shows a clip's loop range, follows the document's loop signals and explains itself. */
    void loopColumnShowsTheLoopRange()
    {
        ClipTableModel *m = mView->clipModel();
        int row = 0;
        // A clip with room for a loop and for its first cut to move 20 frames into it (a move keeps
        // the minimum clip), not the first (its neighbour shows none).
        const int room = std::max(100, 20 + mDoc->minClipFrames());
        while (row + 1 < mDoc->clipCount() && (row == 0 || mDoc->clip(row).frameCount() < room))
            ++row;
        const Clip c = mDoc->clip(row);
        QVERIFY(c.frameCount() >= room);
        const LoopRange loop{c.first + 10, c.first + 60, 2};
        const QModelIndex cell = m->index(row, ClipTableModel::LoopColumn);
        QVERIFY(m->data(cell).toString().isEmpty());
        QVERIFY(!m->data(cell, ClipTableModel::LoopRangeRole).isValid());
        QVERIFY(m->data(cell, Qt::ToolTipRole).toString().contains(QStringLiteral("No loop range")));
        QSignalSpy changed(m, &QAbstractItemModel::dataChanged);
        QVERIFY(mDoc->setClipLoop(row, loop).ok());
        bool loopCellChanged = false;
        for (const QList<QVariant> &args : std::as_const(changed)) {
            const QModelIndex a = args.at(0).toModelIndex(), b = args.at(1).toModelIndex();
            loopCellChanged = loopCellChanged || (a.row() <= row && b.row() >= row && a.column() <= ClipTableModel::LoopColumn
                                                  && b.column() >= ClipTableModel::LoopColumn);
        }
        QVERIFY(loopCellChanged);
        const QString text = m->data(cell).toString();
        QCOMPARE(text, QStringLiteral("%1\u2013%2 \u00d72").arg(loop.first).arg(loop.last));
        QCOMPARE(m->data(cell, ClipTableModel::LoopRangeRole).toPoint(), QPoint(loop.first, loop.last));
        QVERIFY(!m->data(cell, Qt::DecorationRole).value<QIcon>().isNull());
        const QString tip = m->data(cell, Qt::ToolTipRole).toString();
        QVERIFY2(tip.contains(QStringLiteral("Loop range of clip %1: frames %2\u2013%3, 2 whole cycle").arg(row + 1).arg(loop.first).arg(loop.last)), qPrintable(tip));
        QVERIFY(tip.contains(QStringLiteral("Export writes these frames")));
        QVERIFY(m->data(m->index(row - 1, ClipTableModel::LoopColumn)).toString().isEmpty());
        QCOMPARE(m->headerData(ClipTableModel::LoopColumn, Qt::Horizontal).toString(), QStringLiteral("Loop"));
        // A cut moved into the loop clears it, and the row says so at once.
        QVERIFY(mDoc->moveCut(c.first, loop.first + 10).ok());
        QVERIFY(m->data(cell).toString().isEmpty());
        mDoc->undoStack()->undo();
        QVERIFY(m->data(cell).toString().startsWith(QString::number(loop.first)));
        // A loop without a known cycle count shows its frames alone.
        QVERIFY(mDoc->setClipLoop(row, {loop.first, loop.last, 0}).ok());
        QCOMPARE(m->data(cell).toString(), QStringLiteral("%1\u2013%2").arg(loop.first).arg(loop.last));
    }

    void rowsFollowTheDocument()
    {
        ClipTableModel *m = mView->clipModel();
        QCOMPARE(m->rowCount(), mDoc->clipCount());
        QCOMPARE(m->columnCount(), int(ClipTableModel::ColumnCount));
        // A clip with room for a cut in its middle to move 3 frames (a move keeps the minimum clip).
        int row = 1;
        while (row + 1 < mDoc->clipCount() && mDoc->clip(row).frameCount() < 2 * mDoc->minClipFrames() + 6)
            ++row;
        const Clip c = mDoc->clip(row);
        QVERIFY(c.frameCount() >= 2 * mDoc->minClipFrames() + 6);
        QCOMPARE(m->data(m->index(row, ClipTableModel::StartColumn)).toInt(), c.first);
        QCOMPARE(m->data(m->index(row, ClipTableModel::EndColumn)).toInt(), c.last);
        QCOMPARE(m->data(m->index(row, ClipTableModel::DurationColumn)).toString(),
                 QString::number(c.frameCount() * mDoc->frameTime(), 'f', 2));

        QSignalSpy inserted(m, &QAbstractItemModel::rowsInserted);
        QSignalSpy removed(m, &QAbstractItemModel::rowsRemoved);
        QSignalSpy changed(m, &QAbstractItemModel::dataChanged);
        const int frame = (c.first + c.last) / 2;
        QVERIFY(mDoc->insertCut(frame).ok());
        QCOMPARE(inserted.count(), 1);
        QCOMPARE(inserted.first().at(1).toInt(), row + 1);
        QCOMPARE(m->rowCount(), mDoc->clipCount());
        QCOMPARE(m->data(m->index(row + 1, ClipTableModel::StartColumn)).toInt(), frame);
        QVERIFY(mDoc->moveCut(frame, frame + 3).ok());
        QVERIFY(changed.count() > 0);
        QCOMPARE(m->data(m->index(row + 1, ClipTableModel::StartColumn)).toInt(), frame + 3);
        mDoc->undoStack()->undo();
        mDoc->undoStack()->undo();
        QCOMPARE(removed.count(), 1);
        QCOMPARE(m->rowCount(), mDoc->clipCount());
        // Wholesale replacement (re-detect) resets the model.
        QSignalSpy reset(m, &QAbstractItemModel::modelReset);
        DetectionParams p = mDoc->detectionParams();
        p.param = 0.2;
        QVERIFY(mDoc->setDetectionParams(p).ok());
        QCOMPARE(m->rowCount(), mDoc->clipCount());
        QVERIFY(reset.count() >= 1);
        // (The tester is created after the row changes: the # column is derived from the
        // row and is refreshed with dataChanged right after rowsInserted/rowsRemoved.)
        QAbstractItemModelTester tester(m, QAbstractItemModelTester::FailureReportingMode::QtTest);
        QVERIFY(m->setData(m->index(1, ClipTableModel::LabelColumn), QStringLiteral("jump")));
    }

    void labelEditPushesOneCommand()
    {
        ClipTableModel *m = mView->clipModel();
        const int before = mDoc->undoStack()->count();
        QVERIFY(m->setData(m->index(3, ClipTableModel::LabelColumn), QStringLiteral("walk")));
        QCOMPARE(mDoc->clip(3).label, QStringLiteral("walk"));
        QCOMPARE(mDoc->undoStack()->count(), before + 1);
        QVERIFY(!mDoc->undoStack()->text(before).isEmpty());
        // Same label again: no entry.
        QVERIFY(m->setData(m->index(3, ClipTableModel::LabelColumn), QStringLiteral("walk")));
        QCOMPARE(mDoc->undoStack()->count(), before + 1);
        mDoc->undoStack()->undo();
        QCOMPARE(mDoc->clip(3).label, QString());
    }

    void labelEditThroughTheEditorWithCompletion()
    {
        const QModelIndex idx = mView->clipModel()->index(2, ClipTableModel::LabelColumn);
        mView->setCurrentIndex(idx);
        mView->edit(idx);
        auto *editor = mView->findChild<QLineEdit *>(QStringLiteral("clipLabelEditor"));
        QVERIFY(editor);
        QVERIFY(editor->completer());
        QCOMPARE(editor->completer()->model()->rowCount(), 3);
        const int before = mDoc->undoStack()->count();
        QTest::keyClicks(editor, QStringLiteral("kick"));
        QCOMPARE(editor->text(), QStringLiteral("kick"));
        QTest::keyClick(editor, Qt::Key_Return);
        QTRY_COMPARE(mDoc->clip(2).label, QStringLiteral("kick")); // the delegate commits queued
        QCOMPARE(mDoc->undoStack()->count(), before + 1);
    }

    /** A label the project already uses: the completion list is open when Return is pressed, and one Return labels the clip. */
    void oneReturnLabelsWhileTheCompletionListIsOpen()
    {
        mView->show();
        QVERIFY(QTest::qWaitForWindowExposed(mView.get()));
        const QModelIndex idx = mView->clipModel()->index(2, ClipTableModel::LabelColumn);
        mView->setCurrentIndex(idx);
        mView->edit(idx);
        auto *editor = mView->findChild<QLineEdit *>(QStringLiteral("clipLabelEditor"));
        QVERIFY(editor);
        const int before = mDoc->undoStack()->count();
        QTest::keyClicks(editor, QStringLiteral("wal"));
        QTRY_VERIFY(editor->completer()->popup()->isVisible());
        QTest::keyClick(editor->completer()->popup(), Qt::Key_Down); // the user picks "walk" in the list
        QTest::keyClick(editor->completer()->popup(), Qt::Key_Return);
        QTRY_COMPARE(mDoc->clip(2).label, QStringLiteral("walk"));
        QCOMPARE(mDoc->undoStack()->count(), before + 1);
        QTRY_VERIFY(!mView->findChild<QLineEdit *>(QStringLiteral("clipLabelEditor")));

        // The whole label typed, the list showing it, nothing picked: Return labels the clip, once.
        QTest::failOnWarning(QRegularExpression(QStringLiteral("closeEditor|commitData")));
        const QModelIndex next = mView->clipModel()->index(3, ClipTableModel::LabelColumn);
        mView->setCurrentIndex(next);
        mView->edit(next);
        editor = mView->findChild<QLineEdit *>(QStringLiteral("clipLabelEditor"));
        QVERIFY(editor);
        QTest::keyClicks(editor, QStringLiteral("jump"));
        QTRY_VERIFY(editor->completer()->popup()->isVisible());
        QTest::keyClick(editor->completer()->popup(), Qt::Key_Return);
        QTRY_COMPARE(mDoc->clip(3).label, QStringLiteral("jump"));
        QCOMPARE(mDoc->undoStack()->count(), before + 2);
        QTRY_VERIFY(!mView->findChild<QLineEdit *>(QStringLiteral("clipLabelEditor")));
    }

    void excludeCheckboxPushesCommand()
    {
        ClipTableModel *m = mView->clipModel();
        const QModelIndex idx = m->index(4, ClipTableModel::ExcludeColumn);
        QVERIFY(m->flags(idx) & Qt::ItemIsUserCheckable);
        const int before = mDoc->undoStack()->count();
        QVERIFY(m->setData(idx, Qt::Checked, Qt::CheckStateRole));
        QVERIFY(mDoc->clip(4).excluded);
        QCOMPARE(m->data(idx, Qt::CheckStateRole).toInt(), int(Qt::Checked));
        QCOMPARE(mDoc->undoStack()->count(), before + 1);
        mDoc->undoStack()->undo();
        QVERIFY(!mDoc->clip(4).excluded);
    }

    void selectionAndDoubleClick()
    {
        QSignalSpy selected(mView.get(), &ClipListView::clipSelected);
        QSignalSpy play(mView.get(), &ClipListView::playRequested);
        const QRect r = mView->visualRect(mView->clipModel()->index(3, ClipTableModel::StartColumn));
        QTest::mouseClick(mView->viewport(), Qt::LeftButton, Qt::NoModifier, r.center());
        QCOMPARE(selected.count(), 1);
        QCOMPARE(selected.first().at(0).toInt(), 3);
        QCOMPARE(mView->currentClip(), 3);
        QTest::mouseDClick(mView->viewport(), Qt::LeftButton, Qt::NoModifier, r.center());
        QCOMPARE(play.count(), 1);
        QCOMPARE(play.first().at(0).toInt(), 3);
        // Programmatic selection (from the chart) does not echo back.
        mView->setCurrentClip(5);
        QCOMPARE(mView->currentClip(), 5);
        QCOMPARE(selected.count(), 1);
    }

    void playbackClockAndLoop()
    {
        PlaybackController pc;
        pc.setTake(mDoc->frameCount(), mDoc->frameTime());
        QSignalSpy frames(&pc, &PlaybackController::frameChanged);
        pc.stepFrames(5);
        QCOMPARE(pc.currentFrame(), 5);
        pc.stepSeconds(1.0);
        QCOMPARE(pc.currentFrame(), 5 + 120);
        pc.setSpeed(10.0);
        QCOMPARE(pc.speed(), PlaybackController::kMaxSpeed);
        pc.setSpeed(0.01);
        QCOMPARE(pc.speed(), PlaybackController::kMinSpeed);
        pc.setSpeed(1.0);
        // Loop a short clip; after more than its length it must have wrapped and stayed inside.
        pc.setLooping(true);
        pc.setRange(100, 130);
        pc.setFrame(100);
        pc.play();
        QVERIFY(pc.isPlaying());
        QTest::qWait(400);
        QVERIFY(pc.isPlaying());
        QVERIFY(pc.currentFrame() >= 100 && pc.currentFrame() <= 130);
        pc.pause();
        // playRange stops at the clip's end.
        pc.setLooping(false);
        pc.playRange(200, 215);
        QTRY_VERIFY_WITH_TIMEOUT(!pc.isPlaying(), 2000);
        QCOMPARE(pc.currentFrame(), 215);
        QVERIFY(frames.count() > 10);
    }
};

QTEST_MAIN(TestClipListView)
#include "tst_cliplistview.moc"
