#include "skeletonview.h"

#include "model/motion.h"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

namespace mocapcut {

// Temporary minimal implementation so the API links; rendering lands next.
struct SkeletonView::Private {
    const Motion *motion = nullptr;
    int frame = -1;
    bool followRoot = false;
    bool showGrid = true;
    bool showGhosts = true;
    double lastPaintMs = 0.0;
};

SkeletonView::SkeletonView(QWidget *parent) : QOpenGLWidget(parent), d(std::make_unique<Private>()) {}
SkeletonView::~SkeletonView() = default;

void SkeletonView::setTake(const Skeleton &, const Motion *motion, UpAxis, const BoneMap &)
{
    d->motion = motion;
    d->frame = motion && motion->frameCount() > 0 ? 0 : -1;
    update();
}
void SkeletonView::clear() { setTake(Skeleton(), nullptr, UpAxis::Y, BoneMap()); }
int SkeletonView::frame() const { return d->frame; }
bool SkeletonView::followRoot() const { return d->followRoot; }
bool SkeletonView::showGrid() const { return d->showGrid; }
bool SkeletonView::showGhosts() const { return d->showGhosts; }
double SkeletonView::lastPaintMs() const { return d->lastPaintMs; }
QSize SkeletonView::minimumSizeHint() const { return QSize(160, 120); }
QSize SkeletonView::sizeHint() const { return QSize(640, 480); }
void SkeletonView::setFrame(int frame)
{
    if (d->motion && d->motion->frameCount() > 0)
        d->frame = std::clamp(frame, 0, d->motion->frameCount() - 1);
    update();
}
void SkeletonView::setGhostFrames(int, int) { update(); }
void SkeletonView::setFollowRoot(bool on) { d->followRoot = on; emit followRootChanged(on); }
void SkeletonView::frameAll() { update(); }
void SkeletonView::setShowGrid(bool on) { d->showGrid = on; emit showGridChanged(on); }
void SkeletonView::setShowGhosts(bool on) { d->showGhosts = on; emit showGhostsChanged(on); }
void SkeletonView::initializeGL() { initializeOpenGLFunctions(); }
void SkeletonView::resizeGL(int, int) {}
void SkeletonView::paintGL()
{
    glClearColor(0.2f, 0.21f, 0.23f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}
void SkeletonView::mousePressEvent(QMouseEvent *event) { QOpenGLWidget::mousePressEvent(event); }
void SkeletonView::mouseMoveEvent(QMouseEvent *event) { QOpenGLWidget::mouseMoveEvent(event); }
void SkeletonView::mouseReleaseEvent(QMouseEvent *event) { QOpenGLWidget::mouseReleaseEvent(event); }
void SkeletonView::mouseDoubleClickEvent(QMouseEvent *) { frameAll(); emit frameAllRequested(); }
void SkeletonView::wheelEvent(QWheelEvent *event) { QOpenGLWidget::wheelEvent(event); }
void SkeletonView::keyPressEvent(QKeyEvent *event) { QOpenGLWidget::keyPressEvent(event); }
void SkeletonView::contextMenuEvent(QContextMenuEvent *event) { QOpenGLWidget::contextMenuEvent(event); }

} // namespace mocapcut
