#pragma once

#include "chartviewport.h"
#include "extremasnapper.h"
#include "seriesreducer.h"

#include <QChartView>
#include "document/motiondocument.h"

#include <QPointer>
#include <array>
#include <memory>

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
 * Bands are painted in drawBackground() and cuts/playhead in drawForeground(),
 * so dragging a cut repaints without touching the series data.
 *
 * The chart never changes the document itself: every edit goes through the
 * document's request methods (which push undo commands); a refused edit is
 * reported through statusMessage().
 *
 * Mouse: drag a cut to move it (snaps to extrema of the filtered signal unless
 * Shift is held; Escape restores), drag the playhead or the label strip to
 * scrub, drag the background to pan, wheel to zoom around the cursor, click a
 * band to select its clip, double click to insert a cut, right click for a menu.
 * Keys: Insert/I insert at the playhead, Delete remove the selected cut, Enter
 * confirm it, Ctrl+Left/Right previous/next cut, F fit all, +/- zoom.
 */
class SignalChart : public QChartView {
    Q_OBJECT
public:
    explicit SignalChart(QWidget *parent = nullptr);
    ~SignalChart() override;

    void setDocument(MotionDocument *document);
    MotionDocument *document() const;

    int playheadFrame() const { return mPlayhead; }
    int selectedClip() const { return mSelectedClip; }
    /** Frame of the selected cut, or -1. */
    int selectedCutFrame() const;
    /** Frame of the cut under the mouse, or -1. */
    int hoveredCutFrame() const { return mHoverCut; }

    bool snapping() const { return mSnapping; }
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

    /** Actions for menus and toolbars (owned by the chart). */
    QAction *fitAllAction() const { return mFitAction; }
    QAction *boneAnglesAction() const { return mBonesAction; }
    QAction *rawSignalAction() const { return mRawAction; }
    QAction *snapAction() const { return mSnapAction; }

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

public slots:
    void setPlayheadFrame(int frame);
    void setSelectedClip(int index);
    void setSnapping(bool on);
    void setShowBoneAngles(bool on);
    void setShowRawSignal(bool on);
    void fitAll();
    void insertCutAtPlayhead();
    void removeSelectedCut();
    void confirmSelectedCut();
    void jumpToNextCut();
    void jumpToPreviousCut();

signals:
    /** The user moved the playhead (scrub, click, jump to a cut, drag a cut). */
    void playheadScrubbed(int frame);
    /** The user clicked a clip band. */
    void clipSelected(int index);
    /** An edit was refused or something worth a status-bar note happened. */
    void statusMessage(const QString &message);
    void visibleRangeChanged(double first, double last);

protected:
    void drawBackground(QPainter *painter, const QRectF &rect) override;
    void drawForeground(QPainter *painter, const QRectF &rect) override;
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
    void changeEvent(QEvent *event) override;

private:
    enum class Gesture { None, DragCut, Scrub, PressBackground, Pan };

    void retranslateUi();
    void rebuildSignals();
    void updateSeries();
    void updateAxes();
    void updateYRange();
    QRectF computePlotRect() const;
    void connectDocument();
    void requestRepaint();
    int frameAtClamped(double x) const;
    /** Index of the cut whose line is within a few pixels of x, or -1. */
    int cutNear(double x) const;
    bool nearPlayhead(double x) const;
    int dragTarget(double x, bool noSnap) const;
    void selectCut(int frame);
    void seek(int frame);
    void cancelGesture();
    void finishGesture();
    QString cutToolTip(int cutIndex) const;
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
    QList<QPointF> mBuffer;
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
    bool mShowBones = false;
    bool mShowRaw = true;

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
};

} // namespace mocapcut
