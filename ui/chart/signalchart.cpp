#include "signalchart.h"

#include "analysis/detector.h"
#include "document/motiondocument.h"
#include "featurepalette.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QGuiApplication>
#include <QLineSeries>
#include <QMenu>
#include <QToolTip>
#include <QValueAxis>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace mocapcut {

namespace {
constexpr double kCutHitPixels = 6.0;
constexpr double kSnapPixels = 10.0;
constexpr double kPanThreshold = 4.0;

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
    // Bands and cut lines are painted by the view; every change needs the whole viewport.
    setViewportUpdateMode(QGraphicsView::FullViewportUpdate);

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

    auto makeSeries = [&](const QColor &c, qreal width) {
        auto *s = new QLineSeries(this);
        QPen pen(c);
        pen.setWidthF(width);
        pen.setCosmetic(true);
        s->setPen(pen);
        mChart->addSeries(s);
        s->attachAxis(mAxisX);
        s->attachAxis(mAxisY);
        return s;
    };
    mRawSeries = makeSeries(QColor(0x7d, 0x84, 0x90), 1.0);
    mFilteredSeries = makeSeries(QColor(0x4f, 0xb0, 0xff), 2.2);
    for (int b = 0; b < kLimbBoneCount; ++b) {
        QColor c = featureBoneColor(static_cast<FeatureBone>(b));
        mBoneSeries[static_cast<size_t>(b)] = makeSeries(c, 1.0);
        mBoneSeries[static_cast<size_t>(b)]->setVisible(false);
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

    // Queued: updating axes from inside the chart's own layout pass leaves stale item geometry.
    connect(mChart, &QChart::plotAreaChanged, this, [this] { mPlotCacheValid = false; }, Qt::DirectConnection);
    connect(mChart, &QChart::plotAreaChanged, this, [this] { updateSeries(); }, Qt::QueuedConnection);
    retranslateUi();
    updateAxes();
}

SignalChart::~SignalChart() = default;

void SignalChart::retranslateUi()
{
    mRawSeries->setName(tr("Q"));
    mFilteredSeries->setName(tr("Q filtered"));
    for (int b = 0; b < kLimbBoneCount; ++b)
        mBoneSeries[static_cast<size_t>(b)]->setName(featureBoneName(static_cast<FeatureBone>(b)));
    mAxisY->setTitleText(tr("rad"));
    mFitAction->setText(tr("&Fit All"));
    mFitAction->setToolTip(tr("Show the whole take (F)"));
    mBonesAction->setText(tr("&Bone Angles"));
    mBonesAction->setToolTip(tr("Show the 8 bone-angle curves in their skeleton colours"));
    mRawAction->setText(tr("&Raw Signal"));
    mRawAction->setToolTip(tr("Show the unfiltered feature signal Q"));
    mSnapAction->setText(tr("&Snap to Extrema"));
    mSnapAction->setToolTip(tr("Dragged cuts snap to extrema of the filtered signal (hold Shift to move freely)"));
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
    mPlayhead = 0;
    connectDocument();
    rebuildSignals();
}

void SignalChart::connectDocument()
{
    if (!mDocument)
        return;
    auto *d = mDocument.data();
    mConnections << connect(d, &MotionDocument::cutsChanged, this, &SignalChart::requestRepaint);
    mConnections << connect(d, &MotionDocument::clipLabelChanged, this, &SignalChart::requestRepaint);
    mConnections << connect(d, &MotionDocument::clipExcludedChanged, this, &SignalChart::requestRepaint);
    mConnections << connect(d, &MotionDocument::cutStateChanged, this, &SignalChart::requestRepaint);
    mConnections << connect(d, &MotionDocument::cutMoved, this, [this](int, int from, int to) {
        if (mSelectedCut == from)
            mSelectedCut = to;
        if (mHoverCut == from)
            mHoverCut = to;
    });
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
            for (int b = 0; b < kLimbBoneCount; ++b) {
                auto &v = bones[static_cast<size_t>(b)];
                v.resize(static_cast<size_t>(f->frameCount));
                for (int i = 0; i < f->frameCount; ++i)
                    v[static_cast<size_t>(i)] = f->angle(i, b);
            }
        }
        if (const auto &d = mDocument->detection())
            filtered = d->filtered;
    }
    mSnapper.setSignal(filtered);
    mFilteredReducer.setValues(std::move(filtered));
    mRawReducer.setValues(std::move(q));
    for (int b = 0; b < kLimbBoneCount; ++b)
        mBoneReducers[static_cast<size_t>(b)].setValues(std::move(bones[static_cast<size_t>(b)]));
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
    const int pixels = std::max(16, int(std::ceil(mChart->plotArea().width() * devicePixelRatioF())));
    const double a = mRange.first(), b = mRange.last();
    auto feed = [&](QLineSeries *s, const SeriesReducer &r, bool visible) {
        if (visible && !r.isEmpty()) {
            r.reduce(a, b, pixels, mBuffer);
            s->replace(mBuffer);
        } else if (s->count() > 0) {
            s->clear();
        }
    };
    feed(mRawSeries, mRawReducer, mShowRaw);
    feed(mFilteredSeries, mFilteredReducer, true);
    for (int i = 0; i < kLimbBoneCount; ++i)
        feed(mBoneSeries[static_cast<size_t>(i)], mBoneReducers[static_cast<size_t>(i)], mShowBones);
    requestRepaint();
    emit visibleRangeChanged(a, b);
}

int SignalChart::filteredPointCount() const { return mFilteredSeries->count(); }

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
    const QRectF p = plotRect();
    const double first = mAxisX->min(), span = mAxisX->max() - mAxisX->min();
    return span > 0 ? p.left() + (frame - first) / span * p.width() : p.left();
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
    const double oldX = xOfFrame(mPlayhead);
    mPlayhead = frame;
    // Only the strips around the old and new playhead need repainting.
    const QRectF p = plotRect();
    const double newX = xOfFrame(frame);
    viewport()->update(QRect(int(oldX) - 8, int(p.top()) - 2, 16, int(p.height()) + 4));
    viewport()->update(QRect(int(newX) - 8, int(p.top()) - 2, 16, int(p.height()) + 4));
}

void SignalChart::setSelectedClip(int index)
{
    if (index == mSelectedClip)
        return;
    mSelectedClip = index;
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

void SignalChart::selectCut(int frame)
{
    mSelectedCut = frame;
    requestRepaint();
}

void SignalChart::seek(int frame)
{
    setPlayheadFrame(frame);
    emit playheadScrubbed(frame);
}

// --- hit testing --------------------------------------------------------------

int SignalChart::cutNear(double x) const
{
    if (!mDocument || mDocument->cutCount() == 0)
        return -1;
    const double f = frameAtX(x);
    const double tol = kCutHitPixels * mRange.span() / std::max(1.0, plotRect().width());
    const CutList &cuts = mDocument->cutList();
    const int i = cuts.lowerBound(int(std::floor(f - tol)));
    int best = -1;
    double bestDist = kCutHitPixels + 1;
    for (int k = i; k < cuts.cutCount() && cuts.cut(k).frame <= f + tol + 1; ++k) {
        const double d = std::abs(xOfFrame(cuts.cut(k).frame) - x);
        if (d <= kCutHitPixels && d < bestDist) {
            best = k;
            bestDist = d;
        }
    }
    return best;
}

bool SignalChart::nearPlayhead(double x) const
{
    return std::abs(xOfFrame(mPlayhead) - x) <= 5.0;
}

int SignalChart::dragTarget(double x, bool noSnap) const
{
    // Relative to where the cut was grabbed: no jump on press, and returning to the
    // press position returns the cut exactly to where it started.
    int frame = int(std::lround(mDragStartFrame + frameAtX(x) - frameAtX(mPressPos.x())));
    if (mSnapping && !noSnap) {
        const double tol = kSnapPixels * mRange.span() / std::max(1.0, plotRect().width());
        frame = mSnapper.snap(frame, tol);
    }
    const int index = mDocument->indexOfCut(mDragFrame);
    return index >= 0 ? mDocument->cutList().clampMoveTarget(index, frame) : frame;
}

QString SignalChart::cutToolTip(int cutIndex) const
{
    const Cut &c = mDocument->cut(cutIndex);
    const double t = c.frame * mDocument->frameTime();
    if (c.isConfirmed())
        return tr("Confirmed cut at frame %1 (%2 s)").arg(c.frame).arg(t, 0, 'f', 2);
    return tr("Candidate at frame %1 (%2 s)\n%3")
        .arg(c.frame)
        .arg(t, 0, 'f', 2)
        .arg(describeCandidate(c.evidence, mDocument->frameTime()));
}

// --- mouse ----------------------------------------------------------------------

void SignalChart::mousePressEvent(QMouseEvent *event)
{
    setFocus(Qt::MouseFocusReason);
    if (!mDocument || mDocument->frameCount() == 0 || event->button() != Qt::LeftButton) {
        event->accept();
        return;
    }
    const QPointF pos = event->position();
    const QRectF plot = plotRect();
    mPressPos = pos;
    const int cut = cutNear(pos.x());
    if (cut >= 0 && pos.y() >= plot.top() - 4 && pos.y() <= plot.bottom()) {
        mGesture = Gesture::DragCut;
        mDragFrame = mDragStartFrame = mDocument->cut(cut).frame;
        mDragId = mDocument->newDragId();
        selectCut(mDragFrame);
        QToolTip::hideText();
    } else if (nearPlayhead(pos.x()) || (pos.y() < plot.top() + kLabelStripHeight && pos.y() >= plot.top() - 6)) {
        mGesture = Gesture::Scrub;
        seek(frameAtClamped(pos.x()));
    } else {
        mGesture = Gesture::PressBackground;
        mPanStartFirst = mRange.first();
    }
    event->accept();
}

void SignalChart::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF pos = event->position();
    switch (mGesture) {
    case Gesture::DragCut: {
        if (!mDocument)
            return;
        const int target = dragTarget(pos.x(), event->modifiers() & Qt::ShiftModifier);
        if (target != mDragFrame) {
            const EditResult r = mDocument->moveCut(mDragFrame, target, mDragId);
            if (r.ok()) {
                mDragFrame = target;
                seek(target);
            } else {
                emit statusMessage(r.reason);
            }
        }
        return;
    }
    case Gesture::Scrub:
        seek(frameAtClamped(pos.x()));
        return;
    case Gesture::PressBackground:
        if ((pos - mPressPos).manhattanLength() < kPanThreshold)
            return;
        mGesture = Gesture::Pan;
        viewport()->setCursor(Qt::ClosedHandCursor);
        [[fallthrough]];
    case Gesture::Pan: {
        const double framesPerPixel = mRange.span() / std::max(1.0, plotRect().width());
        mRange.setRange(mPanStartFirst - (pos.x() - mPressPos.x()) * framesPerPixel,
                        mPanStartFirst - (pos.x() - mPressPos.x()) * framesPerPixel + mRange.span());
        updateSeries();
        return;
    }
    case Gesture::None:
        break;
    }
    // Hover feedback.
    int hover = -1;
    if (mDocument && plotRect().adjusted(0, -4, 0, 0).contains(pos)) {
        const int cut = cutNear(pos.x());
        if (cut >= 0) {
            hover = mDocument->cut(cut).frame;
            if (hover != mHoverCut)
                QToolTip::showText(event->globalPosition().toPoint(), cutToolTip(cut), this);
        }
    }
    if (hover < 0 && mHoverCut >= 0)
        QToolTip::hideText();
    if (hover != mHoverCut) {
        mHoverCut = hover;
        requestRepaint();
    }
    if (hover >= 0)
        viewport()->setCursor(Qt::SizeHorCursor);
    else if (nearPlayhead(pos.x()) || (pos.y() < plotRect().top() + kLabelStripHeight && pos.y() >= plotRect().top()))
        viewport()->setCursor(Qt::PointingHandCursor);
    else
        viewport()->setCursor(Qt::ArrowCursor);
}

void SignalChart::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton) {
        event->accept();
        return;
    }
    if (mGesture == Gesture::PressBackground && mDocument) {
        // A click: select the clip under the cursor and put the playhead there.
        const int frame = frameAtClamped(event->position().x());
        mSelectedCut = -1;
        const int clip = mDocument->clipAt(frame);
        setSelectedClip(clip);
        emit clipSelected(clip);
        seek(frame);
    }
    finishGesture();
    event->accept();
}

void SignalChart::finishGesture()
{
    if (mGesture == Gesture::DragCut && mDocument)
        mDocument->finishDrag(mDragId);
    mGesture = Gesture::None;
    mDragId = -1;
    viewport()->setCursor(Qt::ArrowCursor);
    requestRepaint();
}

void SignalChart::cancelGesture()
{
    if (mGesture == Gesture::DragCut && mDocument) {
        mDocument->cancelDrag(mDragId);
        mSelectedCut = mDragStartFrame;
        seek(mDragStartFrame);
    } else if (mGesture == Gesture::Pan) {
        mRange.setRange(mPanStartFirst, mPanStartFirst + mRange.span());
        updateSeries();
    }
    mGesture = Gesture::None;
    mDragId = -1;
    viewport()->setCursor(Qt::ArrowCursor);
    requestRepaint();
}

void SignalChart::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (!mDocument || event->button() != Qt::LeftButton || !plotRect().contains(event->position())) {
        event->accept();
        return;
    }
    mGesture = Gesture::None;
    if (cutNear(event->position().x()) >= 0) {
        event->accept();
        return;
    }
    const int frame = frameAtClamped(event->position().x());
    const EditResult r = mDocument->insertCut(frame);
    if (r.ok())
        selectCut(frame);
    else
        emit statusMessage(r.reason);
    event->accept();
}

void SignalChart::wheelEvent(QWheelEvent *event)
{
    if (!mDocument || mDocument->frameCount() == 0)
        return;
    const QPoint delta = event->angleDelta();
    if (delta.y() != 0 && !(event->modifiers() & Qt::ShiftModifier)) {
        const double factor = std::pow(1.2, delta.y() / 120.0);
        mRange.zoom(factor, frameAtX(event->position().x()));
    } else {
        const int d = delta.y() != 0 ? delta.y() : delta.x();
        mRange.pan(-d / 120.0 * mRange.span() * 0.1);
    }
    updateSeries();
    event->accept();
}

void SignalChart::leaveEvent(QEvent *event)
{
    if (mHoverCut >= 0) {
        mHoverCut = -1;
        requestRepaint();
    }
    QChartView::leaveEvent(event);
}

// --- keyboard -------------------------------------------------------------------

bool SignalChart::event(QEvent *event)
{
    if (event->type() == QEvent::ShortcutOverride) {
        // Keys the chart handles itself win over window shortcuts while it has focus.
        auto *ke = static_cast<QKeyEvent *>(event);
        const int key = ke->key();
        const bool ctrl = ke->modifiers() & Qt::ControlModifier;
        if (key == Qt::Key_Delete || key == Qt::Key_Backspace || key == Qt::Key_Insert
            || key == Qt::Key_Return || key == Qt::Key_Enter || key == Qt::Key_Escape
            || (ctrl && (key == Qt::Key_Left || key == Qt::Key_Right))
            || (!ctrl && (key == Qt::Key_I || key == Qt::Key_F || key == Qt::Key_Plus
                          || key == Qt::Key_Minus || key == Qt::Key_Equal))) {
            event->accept();
            return true;
        }
    }
    return QChartView::event(event);
}

void SignalChart::keyPressEvent(QKeyEvent *event)
{
    const bool ctrl = event->modifiers() & Qt::ControlModifier;
    switch (event->key()) {
    case Qt::Key_Escape:
        if (mGesture != Gesture::None)
            cancelGesture();
        else if (mSelectedCut >= 0)
            selectCut(-1);
        return;
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
        removeSelectedCut();
        return;
    case Qt::Key_Insert:
    case Qt::Key_I:
        insertCutAtPlayhead();
        return;
    case Qt::Key_Return:
    case Qt::Key_Enter:
        confirmSelectedCut();
        return;
    case Qt::Key_F:
        fitAll();
        return;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        mRange.zoom(1.5, mPlayhead);
        updateSeries();
        return;
    case Qt::Key_Minus:
        mRange.zoom(1 / 1.5, mPlayhead);
        updateSeries();
        return;
    case Qt::Key_Left:
        if (ctrl) {
            jumpToPreviousCut();
            return;
        }
        break;
    case Qt::Key_Right:
        if (ctrl) {
            jumpToNextCut();
            return;
        }
        break;
    default:
        break;
    }
    QChartView::keyPressEvent(event);
}

void SignalChart::insertCutAtPlayhead()
{
    if (!mDocument)
        return;
    const EditResult r = mDocument->insertCut(mPlayhead);
    if (r.ok())
        selectCut(mPlayhead);
    else
        emit statusMessage(r.reason);
}

void SignalChart::removeSelectedCut()
{
    if (!mDocument)
        return;
    int frame = selectedCutFrame();
    if (frame < 0 && mDocument->indexOfCut(mPlayhead) >= 0)
        frame = mPlayhead;
    if (frame < 0) {
        emit statusMessage(tr("Select a cut first (click its line)"));
        return;
    }
    const EditResult r = mDocument->removeCut(frame);
    if (r.ok())
        selectCut(-1);
    else
        emit statusMessage(r.reason);
}

void SignalChart::confirmSelectedCut()
{
    if (!mDocument)
        return;
    int frame = selectedCutFrame();
    if (frame < 0 && mDocument->indexOfCut(mPlayhead) >= 0)
        frame = mPlayhead;
    if (frame < 0) {
        emit statusMessage(tr("Select a cut first (click its line)"));
        return;
    }
    if (mDocument->cut(mDocument->indexOfCut(frame)).isConfirmed())
        return;
    const EditResult r = mDocument->confirmCuts({frame});
    if (!r.ok())
        emit statusMessage(r.reason);
}

void SignalChart::jumpToNextCut()
{
    if (!mDocument)
        return;
    const CutList &cuts = mDocument->cutList();
    const int i = cuts.lowerBound(mPlayhead + 1);
    if (i >= cuts.cutCount())
        return;
    const int frame = cuts.cut(i).frame;
    selectCut(frame);
    mRange.ensureVisible(frame);
    updateSeries();
    seek(frame);
}

void SignalChart::jumpToPreviousCut()
{
    if (!mDocument)
        return;
    const CutList &cuts = mDocument->cutList();
    const int i = cuts.lowerBound(mPlayhead) - 1;
    if (i < 0)
        return;
    const int frame = cuts.cut(i).frame;
    selectCut(frame);
    mRange.ensureVisible(frame);
    updateSeries();
    seek(frame);
}

void SignalChart::contextMenuEvent(QContextMenuEvent *event)
{
    QMenu menu(this);
    if (mDocument && mDocument->frameCount() > 0) {
        const double x = event->pos().x();
        const int cut = cutNear(x);
        if (cut >= 0) {
            const int frame = mDocument->cut(cut).frame;
            selectCut(frame);
            menu.addAction(tr("&Delete Cut"), this, [this, frame] {
                const EditResult r = mDocument->removeCut(frame);
                if (!r.ok())
                    emit statusMessage(r.reason);
            })->setShortcut(QKeySequence::Delete);
            if (!mDocument->cut(cut).isConfirmed())
                menu.addAction(tr("&Confirm Cut"), this, [this, frame] { mDocument->confirmCuts({frame}); })
                    ->setShortcut(Qt::Key_Return);
            else
                menu.addAction(tr("Make &Candidate"), this,
                               [this, frame] { mDocument->confirmCuts({frame}, CutState::Candidate); });
        } else {
            const int frame = frameAtClamped(x);
            menu.addAction(tr("&Insert Cut Here"), this, [this, frame] {
                const EditResult r = mDocument->insertCut(frame);
                if (r.ok())
                    selectCut(frame);
                else
                    emit statusMessage(r.reason);
            });
        }
        menu.addSeparator();
    }
    menu.addAction(mFitAction);
    menu.addAction(mRawAction);
    menu.addAction(mBonesAction);
    menu.addAction(mSnapAction);
    menu.exec(event->globalPos());
}

} // namespace mocapcut
