// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenelayer.h"

#include <QGraphicsScene>

namespace mocapcut {

void SceneLayer::draw(QPainter *painter, QGraphicsScene *scene, const QRectF &sceneArea, qreal devicePixelRatio,
                      QPainter::RenderHints hints, const std::function<void(QPainter *)> &more)
{
    if (!scene || sceneArea.isEmpty())
        return;
    const QSize pixels = (sceneArea.size() * devicePixelRatio).toSize();
    if (!mValid || sceneArea != mArea || mPixmap.size() != pixels || mPixmap.devicePixelRatio() != devicePixelRatio) {
        if (mPixmap.size() != pixels)
            mPixmap = QPixmap(pixels);
        mPixmap.setDevicePixelRatio(devicePixelRatio);
        mPixmap.fill(Qt::transparent);
        QPainter p(&mPixmap);
        p.setRenderHints(hints);
        scene->render(&p, QRectF(QPointF(0, 0), sceneArea.size()), sceneArea, Qt::IgnoreAspectRatio);
        if (more) {
            p.translate(-sceneArea.topLeft()); // same size: render() maps sceneArea by this translation
            more(&p);
        }
        mArea = sceneArea;
        mValid = true;
        ++mRenders;
    }
    painter->drawPixmap(sceneArea.topLeft(), mPixmap);
}

} // namespace mocapcut
