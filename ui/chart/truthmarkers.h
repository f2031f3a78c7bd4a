// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPointer>
#include <QWidget>
#include <vector>

namespace mocapcut {

class SignalChart;
struct GroundTruth;

/**
 * The ground-truth row of the signal chart: a strip along the bottom
 * of the plot with a triangle at every true cut, the annotated transition
 * windows as shaded spans and a faint line through the plot, in a colour no
 * other chart item uses.
 *
 * A transparent child of the chart's viewport that ignores the mouse, so the
 * chart's own painting and gestures stay untouched; it reads the chart's
 * frame-to-x mapping at paint time and so follows zoom, pan and resize.
 */
class TruthMarkers : public QWidget {
    Q_OBJECT
public:
    explicit TruthMarkers(SignalChart *chart);
    ~TruthMarkers() override;

    /** Copies the cuts and windows of truth (null clears the row). */
    void setTruth(const GroundTruth *truth);
    /** The true cuts shown, sorted (tests). */
    const std::vector<int> &cutFrames() const { return mCuts; }
    /** Transition windows shown as [first, last] pairs (tests). */
    const std::vector<std::pair<int, int>> &windowSpans() const { return mWindows; }
    /** Viewport x of the marker of a true cut frame (tests). */
    double markerX(int frame) const;
    /** The strip the markers are painted in, in viewport coordinates. */
    QRectF stripRect() const;
    /** Whether the row is drawn (the data is kept while hidden). */
    bool markersShown() const { return mShown; }

    static constexpr int kStripHeight = 14;

public slots:
    void setMarkersShown(bool on);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;

private:
    QRectF plotInViewport() const;

    QPointer<SignalChart> mChart;
    std::vector<int> mCuts;
    std::vector<std::pair<int, int>> mWindows;
    bool mShown = true;
};

} // namespace mocapcut
