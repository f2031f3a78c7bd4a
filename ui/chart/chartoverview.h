// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPointer>
#include <QWidget>

namespace mocapcut {

class MotionDocument;
class SignalChart;

/**
 * The overview strip under the signal chart, shown while the chart is zoomed in (as DAWs and
 * Blender's timeline have): the whole take with its clips, every cut as a tick and the
 * chart's visible window as a box. Dragging the box pans the chart; a click elsewhere
 * centres the window there (and the drag goes on from there). It reads the chart and its
 * document and only changes the chart's visible range, never the document.
 */
class ChartOverview : public QWidget {
    Q_OBJECT
public:
    explicit ChartOverview(SignalChart *chart, QWidget *parent = nullptr);

    /** Strip x (widget coordinates) of a frame; the strip spans the chart's plot horizontally. */
    double xOfFrame(double frame) const;
    double frameAtX(double x) const;
    /** The box of the chart's visible window, in widget coordinates. */
    QRectF windowRect() const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    void onRangeChanged();
    void followDocument();
    /** Left and right of the chart's plot area in this widget's coordinates. */
    std::pair<double, double> span() const;
    /** Moves the chart's window so that its first frame is first (same span, clamped by the chart). */
    void moveWindowTo(double first);
    void retranslateUi();

    SignalChart *mChart;
    QPointer<MotionDocument> mDocument;
    QMetaObject::Connection mCutsConnection;
    bool mDragging = false;
    double mGrabOffset = 0.0;  ///< frames from the window's first frame to where the box was grabbed
};

} // namespace mocapcut
