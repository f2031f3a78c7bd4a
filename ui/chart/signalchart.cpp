// SPDX-License-Identifier: GPL-3.0-or-later
#include "signalchart.h"

#include "analysis/detector.h"
#include "document/motiondocument.h"
#include "featurepalette.h"

#include <QAction>
#include <QLineSeries>
#include <QGraphicsScene>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace mocapcut {

namespace {
double niceStep(double raw)
{
    if (raw <= 0)
        return 1.0;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / p;
    const double nice = m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10;
    return std::max(1.0, nice * p);
}
} // namespace

SignalChart::SignalChart(QWidget *parent)
    : QChartView(parent)
{
    setObjectName(QStringLiteral("signalChart"));
    mChart = new QChart;
    mChart->setBackgroundVisible(false);
    mChart->setPlotAreaBackgroundVisible(false);
    mChart->setMargins(QMargins(2, 2, 6, 2));
    mChart->setBackgroundRoundness(0);
    mChart->legend()->setAlignment(Qt::AlignTop);
    mChart->legend()->setLabelColor(QColor(0xb8, 0xbd, 0xc6));
    QFont legendFont = font();
    legendFont.setPointSizeF(legendFont.pointSizeF() * 0.9);
    mChart->legend()->setFont(legendFont);
    mChart->setAnimationOptions(QChart::NoAnimation);
    setChart(mChart);
    setRenderHint(QPainter::Antialiasing, true);
    setRubberBand(QChartView::NoRubberBand);
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setFrameShape(QFrame::NoFrame);
    // A scene change (curves, axes, legend) invalidates the whole cached layer, so it
    // repaints the whole viewport; the chart's own changes update strips (update(QRect)).
    setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
    // The items are drawn from SceneLayer's pixmap: drawItems() is the hook that skips
    // the per-repaint stroking of every curve.
    setOptimizationFlag(QGraphicsView::IndirectPainting, true);
    connect(scene(), &QGraphicsScene::changed, this, [this] { mSceneLayer.invalidate(); });

    const QColor axisLabel(0xa8, 0xad, 0xb5);
    const QColor grid(0x33, 0x37, 0x3d);
    auto styleAxis = [&](QValueAxis *a) {
        a->setLabelsColor(axisLabel);
        a->setGridLineColor(grid);
        a->setMinorGridLineVisible(false);
        a->setLinePenColor(grid);
        a->setTitleBrush(axisLabel);
        QFont f = font();
        f.setPointSizeF(f.pointSizeF() * 0.85);
        a->setLabelsFont(f);
        a->setTitleFont(f);
    };
    mAxisX = new QValueAxis(this);
    mAxisY = new QValueAxis(this);
    styleAxis(mAxisX);
    styleAxis(mAxisY);
    mAxisX->setLabelFormat(QStringLiteral("%.0f"));
    mAxisX->setTickType(QValueAxis::TicksDynamic);
    mAxisX->setTickAnchor(0);
    mAxisY->setLabelFormat(QStringLiteral("%.1f"));
    mAxisY->setTickCount(5);
    mChart->addAxis(mAxisX, Qt::AlignBottom);
    mChart->addAxis(mAxisY, Qt::AlignLeft);

    // The series carry no points: they give the legend its entries and the plot its
    // mapping; ChartCurves draws the curves (see there why).
    mCurves.resize(2 + kLimbBoneCount);
    int curveIndex = 0;
    auto makeSeries = [&](const QColor &c, qreal width) {
        auto *s = new QLineSeries(this);
        QPen pen(c);
        pen.setWidthF(width);
        pen.setCosmetic(true);
        s->setPen(pen);
        mChart->addSeries(s);
        s->attachAxis(mAxisX);
        s->attachAxis(mAxisY);
        mCurves.curve(curveIndex++).pen = pen;
        return s;
    };
    mRawSeries = makeSeries(QColor(0x7d, 0x84, 0x90), 1.0);
    mFilteredSeries = makeSeries(QColor(0x4f, 0xb0, 0xff), 2.2);
    for (size_t b = 0; b < mBoneSeries.size(); ++b) {
        QColor c = featureBoneColor(static_cast<FeatureBone>(b));
        mBoneSeries[b] = makeSeries(c, 1.0);
        mBoneSeries[b]->setVisible(false);
    }

    mFitAction = new QAction(this);
    mFitAction->setObjectName(QStringLiteral("chartFitAll"));
    mFitAction->setShortcut(Qt::Key_F);
    mFitAction->setShortcutContext(Qt::WidgetShortcut);
    connect(mFitAction, &QAction::triggered, this, &SignalChart::fitAll);
    mBonesAction = new QAction(this);
    mBonesAction->setObjectName(QStringLiteral("chartBoneAngles"));
    mBonesAction->setCheckable(true);
    connect(mBonesAction, &QAction::toggled, this, &SignalChart::setShowBoneAngles);
    mRawAction = new QAction(this);
    mRawAction->setObjectName(QStringLiteral("chartRawSignal"));
    mRawAction->setCheckable(true);
    mRawAction->setChecked(true);
    connect(mRawAction, &QAction::toggled, this, &SignalChart::setShowRawSignal);
    mSnapAction = new QAction(this);
    mSnapAction->setObjectName(QStringLiteral("chartSnap"));
    mSnapAction->setCheckable(true);
    mSnapAction->setChecked(true);
    connect(mSnapAction, &QAction::toggled, this, &SignalChart::setSnapping);
    mShowRejectedAction = new QAction(this);
    mShowRejectedAction->setObjectName(QStringLiteral("chartShowRejected"));
    mShowRejectedAction->setCheckable(true);
    connect(mShowRejectedAction, &QAction::toggled, this, &SignalChart::setShowRejected);

    // Queued: updating axes from inside the chart's own layout pass leaves stale item geometry.
    // The curves are mapped with plotRect(): a repaint before the queued update must not blit the old layer.
    connect(mChart, &QChart::plotAreaChanged, this, [this] {
        mPlotCacheValid = false;
        mSceneLayer.invalidate();
    }, Qt::DirectConnection);
    connect(mChart, &QChart::plotAreaChanged, this, [this] { updateSeries(); }, Qt::QueuedConnection);
    retranslateUi();
    updateAxes();
}

SignalChart::~SignalChart() = default;

void SignalChart::retranslateUi()
{
    mRawSeries->setName(tr("Q"));
    mFilteredSeries->setName(tr("Q filtered"));
    for (size_t b = 0; b < mBoneSeries.size(); ++b)
        mBoneSeries[b]->setName(featureBoneName(static_cast<FeatureBone>(b)));
    mAxisY->setTitleText(tr("rad"));
    mFitAction->setText(tr("&Fit All"));
    mFitAction->setToolTip(tr("Show the whole take (F)"));
    mBonesAction->setText(tr("&Bone Angles"));
    mBonesAction->setToolTip(tr("Show the 8 bone-angle curves in their skeleton colours"));
    mRawAction->setText(tr("&Raw Signal"));
    mRawAction->setToolTip(tr("Show the unfiltered feature signal Q"));
    mSnapAction->setText(tr("&Snap to Extrema"));
    mSnapAction->setToolTip(tr("Dragged cuts snap to extrema of the filtered signal (hold Shift to move freely)"));
    mShowRejectedAction->setText(tr("Show Re&jected Cuts"));
    mShowRejectedAction->setToolTip(tr("Mark where you deleted or dragged away a proposed cut; "
                                       "right-click a mark to restore the cut"));
}

void SignalChart::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QChartView::changeEvent(event);
}

QSize SignalChart::sizeHint() const { return QSize(900, 260); }
QSize SignalChart::minimumSizeHint() const { return QSize(300, 140); }

MotionDocument *SignalChart::document() const { return mDocument; }

void SignalChart::setDocument(MotionDocument *document)
{
    if (mDocument == document)
        return;
    cancelGesture();
    for (const auto &c : std::as_const(mConnections))
        disconnect(c);
    mConnections.clear();
    mDocument = document;
    mSelectedClip = -1;
    mSelectedCut = -1;
    mHoverCut = -1;
    mRangeFirst = mRangeLast = -1;
    mPlayhead = 0;
    connectDocument();
    rebuildSignals();
}

void SignalChart::connectDocument()
{
    if (!mDocument)
        return;
    auto *d = mDocument.data();
    mConnections << connect(d, &MotionDocument::cutsChanged, this, &SignalChart::onCutsChanged);
    mConnections << connect(d, &MotionDocument::rejectedChanged, this, [this] {
        if (mShowRejected)
            requestRepaint();
    });
    mConnections << connect(d, &MotionDocument::clipLabelChanged, this, &SignalChart::requestRepaint);
    mConnections << connect(d, &MotionDocument::suggestionsChanged, this, &SignalChart::requestRepaint);
    mConnections << connect(d, &MotionDocument::clipExcludedChanged, this, &SignalChart::requestRepaint);
    mConnections << connect(d, &MotionDocument::cutStateChanged, this, &SignalChart::onCutStateChanged);
    mConnections << connect(d, &MotionDocument::cutMoved, this, &SignalChart::onCutMoved);
    mConnections << connect(d, &MotionDocument::clipInserted, this, &SignalChart::onClipInserted);
    mConnections << connect(d, &MotionDocument::clipRemoved, this, &SignalChart::onClipRemoved);
    mConnections << connect(d, &MotionDocument::cutsReplaced, this, [this] {
        mSelectedClip = -1;
        requestRepaint();
    });
    mConnections << connect(d, &MotionDocument::detectionOutputChanged, this, &SignalChart::rebuildSignals);
    mConnections << connect(d, &MotionDocument::featuresChanged, this, &SignalChart::rebuildSignals);
    mConnections << connect(d, &MotionDocument::reset, this, [this] {
        mSelectedClip = -1;
        mSelectedCut = -1;
        mRangeFirst = mRangeLast = -1;
        rebuildSignals();
    });
    mConnections << connect(d, &QObject::destroyed, this, [this] { setDocument(nullptr); });
}

void SignalChart::onClipInserted(int index)
{
    // Clip index-1 was split into index-1 and index.
    if (mSelectedClip >= index)
        ++mSelectedClip;
}

void SignalChart::onClipRemoved(int index)
{
    // Clip index merged into index-1.
    if (mSelectedClip >= index)
        --mSelectedClip;
}

void SignalChart::rebuildSignals()
{
    const int frames = mDocument ? mDocument->frameCount() : 0;
    const bool keepRange = frames == mRange.frameCount() && frames > 0;
    const double first = mRange.first(), last = mRange.last();
    mRange.setFrameCount(frames);
    if (keepRange)
        mRange.setRange(first, last);

    std::vector<float> q, filtered;
    std::array<std::vector<float>, 8> bones;
    if (mDocument) {
        if (const auto &f = mDocument->features()) {
            q = f->q;
            for (size_t b = 0; b < bones.size(); ++b) {
                auto &v = bones[b];
                v.resize(static_cast<size_t>(f->frameCount));
                for (size_t i = 0; i < v.size(); ++i)
                    v[i] = f->angle(int(i), int(b));
            }
        }
        if (const auto &d = mDocument->detection())
            filtered = d->filtered;
    }
    mSnapper.setSignal(filtered);
    mFilteredReducer.setValues(std::move(filtered));
    mRawReducer.setValues(std::move(q));
    for (size_t b = 0; b < bones.size(); ++b)
        mBoneReducers[b].setValues(std::move(bones[b]));
    updateYRange();
    updateSeries();
}

void SignalChart::updateYRange()
{
    float lo = std::numeric_limits<float>::max();
    float hi = std::numeric_limits<float>::lowest();
    auto include = [&](const SeriesReducer &r) {
        if (r.isEmpty())
            return;
        int a, b;
        r.rangeMinMax(0, r.size(), a, b);
        lo = std::min(lo, r.values()[static_cast<size_t>(a)]);
        hi = std::max(hi, r.values()[static_cast<size_t>(b)]);
    };
    if (mShowRaw)
        include(mRawReducer);
    include(mFilteredReducer);
    if (mShowBones)
        for (const auto &r : mBoneReducers)
            include(r);
    if (!(hi >= lo)) {
        lo = 0.f;
        hi = 1.f;
    }
    const double pad = std::max(0.05, (hi - lo) * 0.06);
    mYMin = std::floor((lo - pad) * 10.0) / 10.0;
    // Extra headroom keeps the label strip at the top clear of the curves.
    const double strip = (hi - lo + 2 * pad) * 0.12;
    mYMax = std::ceil((hi + pad + strip) * 10.0) / 10.0;
}

void SignalChart::updateAxes()
{
    const double first = mRange.first(), last = std::max(mRange.first() + 1.0, mRange.last());
    const double width = std::max(50.0, mChart->plotArea().width());
    // Qt Charts lays out a label per tick on each call: applying a long range with the
    // old small interval (or a small interval on the old long range) made millions of
    // labels, minutes when opening a 432k-frame take. Change whichever keeps ticks few first.
    const double interval = niceStep((last - first) / (width / 90.0));
    if (interval >= mAxisX->tickInterval()) {
        mAxisX->setTickInterval(interval);
        mAxisX->setRange(first, last);
    } else {
        mAxisX->setRange(first, last);
        mAxisX->setTickInterval(interval);
    }
    mAxisY->setRange(mYMin, mYMax);
    // Painting maps every visible cut; cache the mapping instead of asking the chart each time.
    mPlotCacheValid = false;
    mPlotCache = computePlotRect();
    mPlotCacheValid = true;
}

void SignalChart::updateSeries()
{
    updateAxes();
    // Explicit as well as through QGraphicsScene::changed: a repaint() right after this
    // (tests, grab(), benchmarks) runs before the scene's queued change notification.
    mSceneLayer.invalidate();
    const int pixels = std::max(16, int(std::ceil(mChart->plotArea().width() * devicePixelRatioF())));
    const double a = mRange.first(), b = mRange.last();
    auto feed = [&](int curve, const SeriesReducer &r, bool visible) {
        ChartCurves::Curve &c = mCurves.curve(curve);
        c.visible = visible && !r.isEmpty();
        if (c.visible)
            r.reduce(a, b, pixels, c.points); // reuses the curve's storage
        else
            c.points.clear();
    };
    feed(0, mRawReducer, mShowRaw);
    feed(1, mFilteredReducer, true);
    for (size_t i = 0; i < mBoneReducers.size(); ++i)
        feed(2 + int(i), mBoneReducers[i], mShowBones);
    requestRepaint();
    emit visibleRangeChanged(a, b);
}

int SignalChart::filteredPointCount() const { return static_cast<int>(mCurves.curve(1).points.size()); }

void SignalChart::requestRepaint()
{
    viewport()->update();
}

QRectF SignalChart::plotRect() const
{
    if (mPlotCacheValid)
        return mPlotCache;
    return computePlotRect();
}

QRectF SignalChart::computePlotRect() const
{
    // Derived from the series' own mapping rather than QChart::plotArea(), which can lag
    // behind the geometry the series are drawn with after a resize.
    const QPointF a = mChart->mapToPosition(QPointF(mAxisX->min(), mAxisY->max()), mFilteredSeries);
    const QPointF b = mChart->mapToPosition(QPointF(mAxisX->max(), mAxisY->min()), mFilteredSeries);
    const QRectF r = QRectF(a, b).normalized();
    return r.width() > 1 && r.height() > 1 ? r : mChart->plotArea();
}

double SignalChart::xOfFrame(double frame) const
{
    return frameMapping().x(frame);
}

double SignalChart::frameAtX(double x) const
{
    const QRectF p = plotRect();
    const double first = mAxisX->min(), span = mAxisX->max() - mAxisX->min();
    return p.width() > 0 ? first + (x - p.left()) / p.width() * span : first;
}

int SignalChart::frameAtClamped(double x) const
{
    const int frames = mDocument ? mDocument->frameCount() : 0;
    return std::clamp(int(std::lround(frameAtX(x))), 0, std::max(0, frames - 1));
}

void SignalChart::setVisibleRange(double first, double last)
{
    mRange.setRange(first, last);
    updateSeries();
}

void SignalChart::resizeEvent(QResizeEvent *event)
{
    mPlotCacheValid = false;
    mSceneLayer.invalidate();
    mChart->legend()->setVisible(event->size().height() >= kMinHeightForLegend);
    QChartView::resizeEvent(event);
    updateSeries();
}

void SignalChart::fitAll()
{
    mRange.fitAll();
    updateSeries();
}

void SignalChart::setPlayheadFrame(int frame)
{
    if (frame == mPlayhead)
        return;
    // Only the strips around the old and new playhead need repainting.
    updateColumns(mPlayhead, mPlayhead);
    mPlayhead = frame;
    updateColumns(frame, frame);
}

void SignalChart::setSelectedClip(int index)
{
    // A clip is the similarity query as much as a range is: selecting one drops the range.
    if (index >= 0)
        clearSelectedRange();
    if (index == mSelectedClip)
        return;
    mSelectedClip = index;
    requestRepaint();
}

void SignalChart::setShowRejected(bool on)
{
    if (mShowRejected == on)
        return;
    mShowRejected = on;
    if (mShowRejectedAction->isChecked() != on)
        mShowRejectedAction->setChecked(on);
    requestRepaint();
}

void SignalChart::setSnapping(bool on)
{
    mSnapping = on;
    if (mSnapAction->isChecked() != on)
        mSnapAction->setChecked(on);
}

void SignalChart::setShowBoneAngles(bool on)
{
    if (mShowBones == on)
        return;
    mShowBones = on;
    for (auto *s : mBoneSeries)
        s->setVisible(on);
    if (mBonesAction->isChecked() != on)
        mBonesAction->setChecked(on);
    updateYRange();
    updateSeries();
}

void SignalChart::setShowRawSignal(bool on)
{
    if (mShowRaw == on)
        return;
    mShowRaw = on;
    mRawSeries->setVisible(on);
    if (mRawAction->isChecked() != on)
        mRawAction->setChecked(on);
    updateYRange();
    updateSeries();
}

int SignalChart::selectedCutFrame() const
{
    return mDocument && mSelectedCut >= 0 && mDocument->indexOfCut(mSelectedCut) >= 0 ? mSelectedCut : -1;
}

void SignalChart::setSelectedCutFrame(int frame)
{
    selectCut(mDocument && frame >= 0 && mDocument->indexOfCut(frame) >= 0 ? frame : -1);
}

void SignalChart::selectCut(int frame)
{
    if (frame == mSelectedCut)
        return;
    updateColumns(mSelectedCut, mSelectedCut);
    mSelectedCut = frame;
    updateColumns(frame, frame);
    emit selectedCutChanged(frame);
}

void SignalChart::seek(int frame)
{
    setPlayheadFrame(frame);
    emit playheadScrubbed(frame);
}
void SignalChart::onCutMoved(int index, int from, int to)
{
    if (mSelectedCut == from)
        mSelectedCut = to;
    if (mHoverCut == from)
        mHoverCut = to;
    // What a move changes: the line and the bands between the old and the new column,
    // and the labels of the two clips beside the cut.
    updateColumns(from, to);
    const CutList &cuts = mDocument->cutList();
    const int before = index > 0 ? cuts.cut(index - 1).frame : 0;
    const int after = index + 1 < cuts.cutCount() ? cuts.cut(index + 1).frame : mDocument->frameCount();
    updateLabelStrip(before, after);
    mStripHandled = true;
    if (mSelectedCut == to)
        emit selectedCutChanged(to);
}

void SignalChart::onCutStateChanged(int index)
{
    const int frame = mDocument->cut(index).frame;
    updateColumns(frame, frame);
    mStripHandled = true;
}

void SignalChart::onCutsChanged()
{
    // The document emits cutsChanged() after every cut edit; moves and state changes
    // have repainted their strips already.
    if (mStripHandled)
        mStripHandled = false;
    else
        requestRepaint();
}

void SignalChart::setSelectedRange(int first, int last)
{
    const int frames = mDocument ? mDocument->frameCount() : 0;
    if (frames == 0 || first < 0 || last < 0) {
        clearSelectedRange();
        return;
    }
    if (first > last)
        std::swap(first, last);
    setRange(std::clamp(first, 0, frames - 1), std::clamp(last, 0, frames - 1));
}

void SignalChart::clearSelectedRange()
{
    setRange(-1, -1);
}

void SignalChart::setRange(int first, int last)
{
    if (first == mRangeFirst && last == mRangeLast)
        return;
    // Only the columns between the old and the new ends of the band change.
    if (mRangeFirst >= 0 && first >= 0) {
        updateColumns(first, mRangeFirst);
        updateColumns(last, mRangeLast);
    } else if (first >= 0) {
        updateColumns(first, last);
    } else {
        updateColumns(mRangeFirst, mRangeLast);
    }
    mRangeFirst = first;
    mRangeLast = last;
}

// --- edits -----------------------------------------------------------------------

bool SignalChart::report(const EditResult &result)
{
    // A refusal says why; an applied edit may say what else it did (a loop range cleared).
    if (!result.message().isEmpty())
        emit statusMessage(result.message());
    return result.ok();
}

void SignalChart::insertCutAt(int frame)
{
    if (mDocument && report(mDocument->insertCut(frame)))
        selectCut(frame);
}

int SignalChart::cutToEdit()
{
    int frame = selectedCutFrame();
    if (frame < 0 && mDocument->indexOfCut(mPlayhead) >= 0)
        frame = mPlayhead;
    if (frame < 0)
        emit statusMessage(tr("Select a cut first (click its line)"));
    return frame;
}

void SignalChart::insertCutAtPlayhead()
{
    insertCutAt(mPlayhead);
}

void SignalChart::removeSelectedCut()
{
    if (!mDocument)
        return;
    const int frame = cutToEdit();
    if (frame >= 0 && report(mDocument->removeCut(frame)))
        selectCut(-1);
}

void SignalChart::confirmSelectedCut()
{
    if (!mDocument)
        return;
    const int frame = cutToEdit();
    if (frame < 0 || mDocument->cut(mDocument->indexOfCut(frame)).isConfirmed())
        return;
    report(mDocument->confirmCuts({frame}));
}

void SignalChart::jumpToCut(int index)
{
    const CutList &cuts = mDocument->cutList();
    if (index < 0 || index >= cuts.cutCount())
        return;
    const int frame = cuts.cut(index).frame;
    selectCut(frame);
    mRange.ensureVisible(frame);
    updateSeries();
    seek(frame);
}

void SignalChart::jumpToNextCut()
{
    if (mDocument)
        jumpToCut(mDocument->cutList().lowerBound(mPlayhead + 1));
}

void SignalChart::jumpToPreviousCut()
{
    if (mDocument)
        jumpToCut(mDocument->cutList().lowerBound(mPlayhead) - 1);
}

} // namespace mocapcut
