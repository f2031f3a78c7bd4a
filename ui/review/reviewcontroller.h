// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QPointer>
#include <memory>

QT_BEGIN_NAMESPACE
class QAction;
class QKeyEvent;
class QWidget;
QT_END_NAMESPACE

namespace mocapcut {

class MotionDocument;
class PlaybackController;
class ReviewBar;
class ReviewSession;
class SignalChart;

/**
 * Take ▸ Review Proposals: steps through the current take's proposed cuts and suggested
 * labels, least confident first (ReviewSession). For each proposal the chart centres it and
 * the player loops around it (a cut: one second either side; a label: its clip), and the
 * keys decide while the window has the focus:
 *
 *   A accept (confirm the cut / accept the label) and go on, R reject (delete the cut /
 *   dismiss the label) and go on, Left/Right nudge the cut a frame (Shift: kNudgeFrames),
 *   N go on without deciding, Shift+N go back, Esc end the review.
 *
 * Every decision is one undo entry of the take; Undo during the review goes back to the
 * proposal it touched. The keys do not reach the window's shortcuts while the review runs
 * (the arrows step the playhead otherwise) unless a text field has the focus. The review
 * ends after the last proposal, on Esc, or when the take changes or reloads; then the player
 * gets its looping setting back.
 */
class ReviewController : public QObject {
    Q_OBJECT
public:
    static constexpr int kNudgeFrames = 10;     ///< Shift+Left/Right
    static constexpr double kLoopSeconds = 1.0; ///< the player loops this long before and after a cut
    static constexpr double kChartSeconds = 3.0;///< the chart shows this long either side of it

    /** window: the editor window (whose keys the review takes); the bar is shown in barParent's layout by the caller. */
    ReviewController(SignalChart *chart, PlaybackController *playback, QWidget *window);
    ~ReviewController() override;

    QAction *action() const { return mAction; }
    ReviewBar *bar() const { return mBar; }
    const ReviewSession *session() const { return mSession.get(); }
    bool isActive() const { return mSession != nullptr; }

    void setDocument(MotionDocument *document);
    void retranslate();

public slots:
    /** Starts reviewing the current take (says so in the status bar when it has nothing to review). */
    void start();
    void end();
    void accept();
    void reject();
    void next();
    void previous();
    void nudge(int delta);

signals:
    void statusMessage(const QString &text);
    void activeChanged(bool active);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    /** Whether the key is one of the review's while it runs (it then never reaches the window's shortcuts). */
    bool handlesKey(const QKeyEvent *key, QObject *target) const;
    void handleKey(const QKeyEvent *key);
    /** Shows the current item (chart, player, bar), or ends the review after the last one. */
    void showCurrent();
    void report(const QString &reason);
    void updateAction();
    QString describeCurrent() const;

    SignalChart *mChart;
    PlaybackController *mPlayback;
    QWidget *mWindow;
    QAction *mAction;
    ReviewBar *mBar;
    QPointer<MotionDocument> mDocument;
    std::unique_ptr<ReviewSession> mSession;
    QList<QMetaObject::Connection> mSessionConnections;
    bool mWasLooping = false;
};

} // namespace mocapcut
