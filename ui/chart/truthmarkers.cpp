// SPDX-License-Identifier: GPL-3.0-or-later
#include "truthmarkers.h"

#include "analysis/evaluation.h"
#include "signalchart.h"

#include <QEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace mocapcut {

namespace {
// Green: the chart already uses amber (candidates), white (confirmed), red (playhead), blue (selection).
const QColor kTruth(0x3d, 0xdc, 0x84);
} // namespace

TruthMarkers::TruthMarkers(SignalChart *chart)
    : QWidget(chart->viewport())
    , mChart(chart)
{
    setObjectName(QStringLiteral("truthMarkers"));
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    setFocusPolicy(Qt::NoFocus);
    setGeometry(chart->viewport()->rect());
    chart->viewport()->installEventFilter(this);
    connect(chart, &SignalChart::visibleRangeChanged, this, qOverload<>(&QWidget::update));
    hide(); // until there is a truth
}

TruthMarkers::~TruthMarkers() = default;

void TruthMarkers::setTruth(const GroundTruth *truth)
{
    mCuts.clear();
    mWindows.clear();
    if (truth) {
        mCuts = truth->cuts;
        std::sort(mCuts.begin(), mCuts.end());
        for (const GroundTruth::Window &w : truth->windows)
            mWindows.emplace_back(w.first, w.last);
    }
    setVisible(mShown && !mCuts.empty());
    update();
}

void TruthMarkers::setMarkersShown(bool on)
{
    mShown = on;
    setVisible(mShown && !mCuts.empty());
}

QRectF TruthMarkers::plotInViewport() const
{
    if (!mChart)
        return {};
    const QRectF plot = mChart->plotRect();
    return QRectF(mChart->mapFromScene(plot.topLeft()), mChart->mapFromScene(plot.bottomRight()));
}

double TruthMarkers::markerX(int frame) const
{
    if (!mChart)
        return 0.0;
    return mChart->mapFromScene(QPointF(mChart->xOfFrame(frame), 0.0)).x();
}

QRectF TruthMarkers::stripRect() const
{
    const QRectF plot = plotInViewport();
    return QRectF(plot.left(), plot.bottom() - kStripHeight, plot.width(), kStripHeight);
}

bool TruthMarkers::eventFilter(QObject *watched, QEvent *event)
{
    if (mChart && watched == mChart->viewport() && event->type() == QEvent::Resize)
        setGeometry(mChart->viewport()->rect());
    return QWidget::eventFilter(watched, event);
}

void TruthMarkers::paintEvent(QPaintEvent *)
{
    if (!mChart || !mChart->document() || mCuts.empty())
        return;
    const QRectF plot = plotInViewport();
    const QRectF strip = stripRect();
    if (plot.width() <= 0 || plot.height() <= kStripHeight)
        return;
    const ChartViewport &range = mChart->visibleRange();
    QPainter p(this);
    p.setClipRect(plot);
    p.fillRect(strip, QColor(0x12, 0x13, 0x16, 170));

    QColor span = kTruth;
    span.setAlpha(70);
    for (const auto &[first, last] : mWindows) {
        if (last < range.first() || first > range.last())
            continue;
        const double x0 = markerX(first), x1 = markerX(last + 1);
        p.fillRect(QRectF(x0, strip.top(), std::max(1.0, x1 - x0), strip.height()), span);
    }

    QPen line(QColor(kTruth.red(), kTruth.green(), kTruth.blue(), 110));
    line.setCosmetic(true);
    line.setWidthF(1.0);
    line.setDashPattern({1.0, 3.0});
    p.setRenderHint(QPainter::Antialiasing, true);
    const auto begin = std::lower_bound(mCuts.begin(), mCuts.end(), int(std::floor(range.first())));
    double lastX = -1e9;
    for (auto it = begin; it != mCuts.end() && *it <= range.last() + 1; ++it) {
        const double x = std::round(markerX(*it)) + 0.5;
        if (x - lastX < 2.0)
            continue; // one marker per couple of pixels is all that can be seen
        lastX = x;
        p.setPen(line);
        p.drawLine(QPointF(x, plot.top() + SignalChart::kLabelStripHeight), QPointF(x, strip.top()));
        QPainterPath tri;
        tri.moveTo(x, strip.top() + 2);
        tri.lineTo(x + 5, strip.bottom() - 1);
        tri.lineTo(x - 5, strip.bottom() - 1);
        tri.closeSubpath();
        p.fillPath(tri, kTruth);
    }
}

} // namespace mocapcut
