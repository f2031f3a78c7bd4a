// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "chartviewport.h"
#include "cutcolumns.h"
#include "extremasnapper.h"
#include "chartcurves.h"
#include "scenelayer.h"
#include "seriesreducer.h"

#include <QChartView>
#include "document/motiondocument.h"

#include <QPointer>
#include <array>
#include <memory>
#include <utility>

QT_BEGIN_NAMESPACE
class QLineSeries;
class QValueAxis;
class QAction;
QT_END_NAMESPACE

namespace mocapcut {

class MotionDocument;

/**
 * The lower band of the editor (paper Fig. 6): the feature signal Q and its
 * filtered version over the whole take, optional bone-angle curves, candidate
 * cuts as dashed lines, confirmed cuts as solid lines, clips as coloured bands
 * with their labels and a playhead.
 *
 * Curves are fed min/max-per-pixel reductions of the visible range (replace()
 * on zoom, pan and resize), so a one-hour take draws as fast as a short one.
 * Painting is layered: bands in drawBackground(), then the Qt Charts items from
 * a cached pixmap (SceneLayer; re-rendered only when the scene changes), then
 * labels, cut lines (merged per pixel column, CutColumns), the selected range
 * and the playhead in drawForeground(). Moving a cut, the playhead, the hover
 * or the range only repaints the pixel strips that changed, so a drag step on
 * a one-hour take with ~1,400 cuts costs about as much as on a short one.
 *
 * The chart never changes the document itself: every edit goes through the
 * document's request methods (which push undo commands); a refused edit is
 * reported through statusMessage().
 *
 * Mouse: drag a cut to move it (snaps to extrema of the filtered signal unless
 * Shift is held; Escape restores), drag the playhead or the label strip to
 * scrub, drag the background to pan, Shift+drag the background to select a
 * frame range (the query of a similarity search), wheel to zoom around the
 * cursor, click a band to select its clip (and clear the range), double click
 * to insert a cut, right click for a menu.
 * Keys: Insert/I insert at the playhead, Delete remove the selected cut, Enter
 * confirm it, Ctrl+Left/Right previous/next cut, F fit all, +/- zoom, Escape
 * cancel a gesture, else clear the range, else deselect the cut.
 */
class SignalChart : public QChartView {
    Q_OBJECT
public:
    explicit SignalChart(QWidget *parent = nullptr);
    ~SignalChart() override;

    /**
     * Below this height (pixels) the series legend is hidden: on a short chart (a 720-pixel
     * screen while reviewing) its row would take a third of the plot, and the curves matter
     * more than naming them (the toolbar's toggles name them too).
     */
    static constexpr int kMinHeightForLegend = 160;

    void setDocument(MotionDocument *document);
    MotionDocument *document() const;

    int playheadFrame() const { return mPlayhead; }
    int selectedClip() const { return mSelectedClip; }
    /**
     * What the label strip shows over a clip: its number and label; an unlabelled clip with a
     * suggestion of the library detector shows it with a question mark (drawn in grey italics).
     */
    QString clipStripText(int clipIndex) const;
    /** Frame of the selected cut, or -1. */
    int selectedCutFrame() const;
    /** Frame of the cut under the mouse, or -1. */
    int hoveredCutFrame() const { return mHoverCut; }

    bool snapping() const { return mSnapping; }
    /** Whether the frames of rejected candidates are drawn (and can be restored from the context menu). */
    bool showRejected() const { return mShowRejected; }
    bool showBoneAngles() const { return mShowBones; }
    bool showRawSignal() const { return mShowRaw; }

    const ChartViewport &visibleRange() const { return mRange; }
    /** Sets the visible frame range (clamped). */
    void setVisibleRange(double first, double last);
    /** Scene x of a frame and frame at a scene x, for the current plot area. */
    double xOfFrame(double frame) const;
    double frameAtX(double x) const;
    QRectF plotRect() const;
    /** Height of the strip at the top of the plot that holds clip labels and scrubs. */
    static constexpr int kLabelStripHeight = 20;
    /** Points currently handed to the filtered-signal series (tests, benchmarks). */
    int filteredPointCount() const;
    /** How often the curves have been rendered into the cached layer (tests, benchmarks). */
    int curveRenderCount() const { return mSceneLayer.renderCount(); }

    /** The selected frame range [first, last], or (-1, -1) when there is none. */
    std::pair<int, int> selectedRange() const { return {mRangeFirst, mRangeLast}; }
    bool hasSelectedRange() const { return mRangeFirst >= 0; }

    /** Actions for menus and toolbars (owned by the chart). */
    QAction *fitAllAction() const { return mFitAction; }
    QAction *boneAnglesAction() const { return mBonesAction; }
    QAction *rawSignalAction() const { return mRawAction; }
    QAction *snapAction() const { return mSnapAction; }
    QAction *showRejectedAction() const { return mShowRejectedAction; }
    /** The tooltip of a cut: what happened there in plain words, the detector's numbers on a second line. */
    QString cutToolTip(int cutIndex) const;
    /** A cut's tooltip stays this long while the mouse rests on the cut (it hides when the mouse leaves). */
    static constexpr int kCutToolTipMs = 10 * 60 * 1000;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

public slots:
    void setPlayheadFrame(int frame);
    void setSelectedClip(int index);
    /** Selects the cut at frame (as a click on it does; -1 or a frame without a cut: none). */
    void setSelectedCutFrame(int frame);
    void setSnapping(bool on);
    void setShowRejected(bool on);
    void setShowBoneAngles(bool on);
    void setShowRawSignal(bool on);
    void fitAll();
    void insertCutAtPlayhead();
    void removeSelectedCut();
    void confirmSelectedCut();
    void jumpToNextCut();
    void jumpToPreviousCut();
    /** Selects the frames [first, last] (clamped to the take; emits nothing). */
    void setSelectedRange(int first, int last);
    void clearSelectedRange();

signals:
    /** The user moved the playhead (scrub, click, jump to a cut, drag a cut). */
    void playheadScrubbed(int frame);
    /** The user clicked a clip band. */
    void clipSelected(int index);
    /** The selected cut changed or moved: its frame, or -1 when none is selected. */
    void selectedCutChanged(int frame);
    /** An edit was refused or something worth a status-bar note happened. */
    void statusMessage(const QString &message);
    void visibleRangeChanged(double first, double last);
    /** The user selected the frames [first, last] with Shift+drag. */
    void rangeSelected(int first, int last);
    /** "Find similar motions" was chosen for the frames [first, last] (a range or a clip). */
    void findSimilarRequested(int first, int last);

protected:
    void drawBackground(QPainter *painter, const QRectF &rect) override;
    void drawForeground(QPainter *painter, const QRectF &rect) override;
    /** The items are drawn from the cached layer in drawBackground(); see SceneLayer. */
    void drawItems(QPainter *painter, int numItems, QGraphicsItem *items[],
                   const QStyleOptionGraphicsItem options[]) override;
    void resizeEvent(QResizeEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void contextMenuEvent(QContextMenuEvent *event) override;
    void leaveEvent(QEvent *event) override;
    bool event(QEvent *event) override;
    /** Tooltip requests over a cut show the cut's tooltip (the scene would hide it: its items have none). */
    bool viewportEvent(QEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    enum class Gesture { None, DragCut, Scrub, PressBackground, Pan, PressRange, SelectRange };

    void retranslateUi();
    void rebuildSignals();
    void updateSeries();
    void updateAxes();
    void updateYRange();
    QRectF computePlotRect() const;
    void connectDocument();
    void requestRepaint();
    /** Repaints the full-height strip of the plot between the columns of two frames. */
    void updateColumns(double frameA, double frameB);
    /** Repaints the label strip between two frames. */
    void updateLabelStrip(double frameA, double frameB);
    void onCutMoved(int index, int from, int to);
    void onCutStateChanged(int index);
    void onCutsChanged();
    void setRange(int first, int last);
    void paintBands(QPainter *painter, const QRectF &plot, int firstFrame, int lastFrame);
    void paintLabels(QPainter *painter, const QRectF &plot, int firstFrame, int lastFrame);
    void paintCuts(QPainter *painter, const QRectF &plot, int firstFrame, int lastFrame);
    void paintSelectedRange(QPainter *painter, const QRectF &plot);
    void paintPlayhead(QPainter *painter, const QRectF &plot);
    void paintRejected(QPainter *painter, const QRectF &plot, int firstFrame, int lastFrame);
    /** Rejected frame whose marker is within a few pixels of x (when shown), or -1. */
    int rejectedNear(double x) const;
    /** Shows the tooltip of cut at pos, kept while the mouse stays on the cut. */
    void showCutToolTip(int cutIndex, const QPoint &globalPos);
    /** The frame to scene x mapping of the current plot (xOfFrame() and the cut batches). */
    CutColumns::Mapping frameMapping() const;
    /** Visible frames whose pixels intersect the scene rect (with a margin for handles). */
    std::pair<int, int> framesIn(const QRectF &rect) const;
    int frameAtClamped(double x) const;
    /** Index of the cut whose line is within a few pixels of x, or -1. */
    int cutNear(double x) const;
    bool nearPlayhead(double x) const;
    int dragTarget(double x, bool noSnap) const;
    void selectCut(int frame);
    /** Emits statusMessage() for a refused edit; returns whether it succeeded. */
    bool report(const EditResult &result);
    void insertCutAt(int frame);
    /** The selected cut, else the cut under the playhead; -1 (with a status note) if neither. */
    int cutToEdit();
    void jumpToCut(int index);
    /** Frames [first, last] the context menu's "Find similar motions" would search for at x. */
    std::pair<int, int> queryRangeAt(double x) const;
    void seek(int frame);
    void cancelGesture();
    void finishGesture();
    void onClipInserted(int index);
    void onClipRemoved(int index);

    QPointer<MotionDocument> mDocument;
    QList<QMetaObject::Connection> mConnections;
    QChart *mChart = nullptr;
    QValueAxis *mAxisX = nullptr;
    QValueAxis *mAxisY = nullptr;
    QLineSeries *mRawSeries = nullptr;
    QLineSeries *mFilteredSeries = nullptr;
    std::array<QLineSeries *, 8> mBoneSeries{};
    SeriesReducer mRawReducer;
    SeriesReducer mFilteredReducer;
    std::array<SeriesReducer, 8> mBoneReducers;
    ExtremaSnapper mSnapper;
    CutColumns mColumns;
    SceneLayer mSceneLayer;
    ChartCurves mCurves; ///< 0 raw Q, 1 filtered Q, 2.. the bone angles (the series' order)
    ChartViewport mRange;
    double mYMin = 0.0;
    double mYMax = 1.0;
    QRectF mPlotCache;
    bool mPlotCacheValid = false;

    int mPlayhead = 0;
    int mSelectedClip = -1;
    int mSelectedCut = -1;   ///< frame of the selected cut
    int mHoverCut = -1;      ///< frame of the hovered cut
    bool mSnapping = true;
    bool mShowRejected = false;
    bool mShowBones = false;
    bool mShowRaw = true;
    int mRangeFirst = -1;    ///< selected frame range, -1 when none
    int mRangeLast = -1;
    int mRangeAnchor = -1;   ///< frame where the range gesture started
    /** The document's last cut change was repainted as strips; skip the full repaint of cutsChanged. */
    bool mStripHandled = false;

    Gesture mGesture = Gesture::None;
    QPointF mPressPos;
    double mPanStartFirst = 0.0;
    int mDragId = -1;
    int mDragFrame = -1;     ///< where the dragged cut is now
    int mDragStartFrame = -1;

    QAction *mFitAction = nullptr;
    QAction *mBonesAction = nullptr;
    QAction *mRawAction = nullptr;
    QAction *mSnapAction = nullptr;
    QAction *mShowRejectedAction = nullptr;
};

} // namespace mocapcut
