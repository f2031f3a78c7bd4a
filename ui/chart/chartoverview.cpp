// SPDX-License-Identifier: GPL-3.0-or-later
#include "chartoverview.h"

#include "chartcolors.h"
#include "clippalette.h"
#include "document/motiondocument.h"
#include "signalchart.h"

#include <QEvent>
#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace mocapcut {

namespace {
constexpr int kHeight = 26;
}

ChartOverview::ChartOverview(SignalChart *chart, QWidget *parent)
    : QWidget(parent)
    , mChart(chart)
{
    setObjectName(QStringLiteral("chartOverview"));
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setCursor(Qt::PointingHandCursor);
    setVisible(false);  // shown once the chart is zoomed in
    connect(mChart, &SignalChart::visibleRangeChanged, this, &ChartOverview::onRangeChanged);
    retranslateUi();
}

QSize ChartOverview::sizeHint() const { return QSize(400, kHeight); }
QSize ChartOverview::minimumSizeHint() const { return QSize(50, kHeight); }

void ChartOverview::followDocument()
{
    MotionDocument *doc = mChart->document();
    if (doc == mDocument)
        return;
    disconnect(mCutsConnection);
    mDocument = doc;
    if (doc)
        mCutsConnection = connect(doc, &MotionDocument::cutsChanged, this, qOverload<>(&QWidget::update));
}

void ChartOverview::onRangeChanged()
{
    followDocument();
    const bool zoomed = mDocument && mDocument->frameCount() > 1 && !mChart->visibleRange().isFitAll();
    if (zoomed != isVisible())
        setVisible(zoomed);
    update();
}

std::pair<double, double> ChartOverview::span() const
{
    // Aligned with the chart's plot, so a cut's tick sits under its line when zoomed out.
    const QRectF plot = mChart->plotRect();
    const QPoint left = mChart->viewport()->mapTo(window(), mChart->mapFromScene(plot.topLeft()));
    const QPoint right = mChart->viewport()->mapTo(window(), mChart->mapFromScene(plot.topRight()));
    const double l = mapFrom(window(), left).x();
    const double r = mapFrom(window(), right).x();
    if (r - l < 10)
        return {2.0, std::max(12.0, width() - 2.0)};
    return {std::max(0.0, l), std::min(double(width()), r)};
}

double ChartOverview::xOfFrame(double frame) const
{
    const auto [l, r] = span();
    const int frames = mDocument ? mDocument->frameCount() : 0;
    return frames > 1 ? l + frame / double(frames - 1) * (r - l) : l;
}

double ChartOverview::frameAtX(double x) const
{
    const auto [l, r] = span();
    const int frames = mDocument ? mDocument->frameCount() : 0;
    return frames > 1 && r > l ? (x - l) / (r - l) * (frames - 1) : 0.0;
}

QRectF ChartOverview::windowRect() const
{
    const ChartViewport &range = mChart->visibleRange();
    const double x0 = xOfFrame(range.first());
    const double x1 = std::max(x0 + 4.0, xOfFrame(range.last()));  // a box that can still be grabbed
    return QRectF(x0, 1.5, x1 - x0, height() - 3.0);
}

void ChartOverview::paintEvent(QPaintEvent *)
{
    using namespace chartcolors;
    QPainter p(this);
    p.fillRect(rect(), kPanel);
    if (!mDocument || mDocument->frameCount() < 2)
        return;
    const auto [l, r] = span();
    const QRectF strip(l, 3, r - l, height() - 6);
    p.fillRect(strip, kPlot);
    // Clips as bands, cuts as ticks, over the whole take.
    const CutList &cuts = mDocument->cutList();
    for (int i = 0; i < mDocument->clipCount(); ++i) {
        const double x0 = xOfFrame(cuts.clipFirst(i));
        const double x1 = xOfFrame(cuts.clipLast(i) + 1);
        const ClipAttributes &a = cuts.clipAttributes(i);
        p.fillRect(QRectF(x0, strip.top(), x1 - x0, strip.height()), bandColor(a.label, i, a.excluded, false));
    }
    for (int i = 0; i < cuts.cutCount(); ++i) {
        const Cut &c = cuts.cut(i);
        const double x = std::floor(xOfFrame(c.frame)) + 0.5;
        p.setPen(QPen(c.isConfirmed() ? kConfirmed : kCandidate, 1.0));
        const double tick = c.isConfirmed() ? strip.height() : strip.height() * 0.55;
        p.drawLine(QPointF(x, strip.bottom() - tick), QPointF(x, strip.bottom()));
    }
    // The visible window: a light box, filled a little, over everything.
    const QRectF box = windowRect();
    QColor fill = kConfirmed;
    fill.setAlpha(mDragging ? 70 : 45);
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setBrush(fill);
    p.setPen(QPen(kConfirmed, 1.5));
    p.drawRoundedRect(box, 2, 2);
}

void ChartOverview::moveWindowTo(double first)
{
    const double span = mChart->visibleRange().span();
    mChart->setVisibleRange(first, first + span);
}

void ChartOverview::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || !mDocument) {
        QWidget::mousePressEvent(event);
        return;
    }
    const ChartViewport &range = mChart->visibleRange();
    const double frame = frameAtX(event->position().x());
    if (!windowRect().contains(QPointF(event->position().x(), height() / 2.0))) {
        // Jump: centre the window on the click, then drag on from there.
        moveWindowTo(frame - range.span() / 2);
    }
    mGrabOffset = frame - mChart->visibleRange().first();
    mDragging = true;
    update();
    event->accept();
}

void ChartOverview::mouseMoveEvent(QMouseEvent *event)
{
    if (!mDragging) {
        QWidget::mouseMoveEvent(event);
        return;
    }
    moveWindowTo(frameAtX(event->position().x()) - mGrabOffset);
    event->accept();
}

void ChartOverview::mouseReleaseEvent(QMouseEvent *event)
{
    if (mDragging && event->button() == Qt::LeftButton) {
        mDragging = false;
        update();
        event->accept();
        return;
    }
    QWidget::mouseReleaseEvent(event);
}

void ChartOverview::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void ChartOverview::retranslateUi()
{
    setToolTip(tr("The whole take: the box is the part the chart shows. Drag the box to pan, click to jump there."));
}

} // namespace mocapcut
