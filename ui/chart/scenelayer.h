// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPainter>
#include <QPixmap>
#include <functional>

QT_BEGIN_NAMESPACE
class QGraphicsScene;
QT_END_NAMESPACE

namespace mocapcut {

/**
 * The signal chart's Qt Charts items (grid, axes, legend) and its curves rendered
 * once into a transparent pixmap and blitted on later repaints.
 *
 * The curves only change on zoom, pan, resize or new signals; without the
 * cache every cut drag step re-stroked 9 antialiased curves of ~3,000 points
 * (docs/PERFORMANCE.md, "Measurements behind the code"). The owner invalidates
 * it when the series change and whenever the scene reports a change.
 */
class SceneLayer {
public:
    void invalidate() { mValid = false; }
    bool isValid() const { return mValid; }

    /**
     * Draws the scene's sceneArea (what the view shows) with a painter in scene
     * coordinates, rendering it into the cache first if the cache is stale or
     * the area changed; `more` then paints into the cache too, in scene coordinates
     * (the curves, see ChartCurves). The painter's clip (the exposed region) limits the blit.
     */
    void draw(QPainter *painter, QGraphicsScene *scene, const QRectF &sceneArea, qreal devicePixelRatio,
              QPainter::RenderHints hints, const std::function<void(QPainter *)> &more = {});

    /** How often the scene has been rendered into the cache (tests, benchmarks). */
    int renderCount() const { return mRenders; }

private:
    QPixmap mPixmap;
    QRectF mArea;
    bool mValid = false;
    int mRenders = 0;
};

} // namespace mocapcut
