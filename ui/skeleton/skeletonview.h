// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/bonemap.h"
#include "model/skeleton.h"
#include "model/take.h"

#include <QMatrix4x4>
#include <QOpenGLExtraFunctions>
#include <QOpenGLWidget>
#include <memory>

namespace mocapcut {

class Motion;

/**
 * The 3D player: draws the pose of one frame of a take with shaded capsules
 * (feature bones in their chart colours), a floor grid and a soft shadow, and
 * lets the user orbit (left drag), pan (middle drag or Shift+left drag) and
 * zoom (wheel). Double click or F frames the whole motion.
 *
 * All CPU buffers are sized when the take is set; moving the playhead only
 * runs forward kinematics into preallocated storage and refills the small
 * instance buffers (orphaned first, so the driver never waits for the frame
 * still being drawn from them).
 */
class SkeletonView : public QOpenGLWidget, protected QOpenGLExtraFunctions {
    Q_OBJECT
public:
    explicit SkeletonView(QWidget *parent = nullptr);
    ~SkeletonView() override;

    /**
     * Shows a take. The motion is owned by the document and must outlive the
     * view's use of it (call clear() or setTake() again before it goes away);
     * nullptr clears the view. Bounds, floor height and grid are computed here
     * once from sampled frames, and the camera frames the whole motion.
     */
    void setTake(const Skeleton &skeleton, const Motion *motion, UpAxis up, const BoneMap &map);
    /** Removes the take; only the background is drawn. */
    void clear();
    /**
     * Recolours the bones of the take shown (same skeleton) by map, with highlight's bones
     * standing out; the camera stays. For a changed bone map and the bone-mapping dialog.
     */
    void setBoneColours(const Skeleton &skeleton, const BoneMap &map, BoneRef highlight = {});
    /** Current frame (0-based MOTION row), or -1 without a take. */
    int frame() const;

    bool followRoot() const;
    bool showGrid() const;
    bool showGhosts() const;
    /** Milliseconds the last paintGL() took on the CPU side (for profiling). */
    double lastPaintMs() const;
    /** Why nothing can be drawn (no OpenGL 3.3, shader build failed); empty when rendering works. */
    QString renderError() const;

    QSize minimumSizeHint() const override;
    QSize sizeHint() const override;

public slots:
    /** Computes FK for that row (allocation-free) and repaints. Out-of-range frames are clamped. */
    void setFrame(int frame);
    /** Faint poses at these frames (e.g. just before/after the cut under the playhead); -1 = none. */
    void setGhostFrames(int before, int after);
    /** Keeps the camera target on the root joint while playing. */
    void setFollowRoot(bool on);
    /** Fits the whole motion's bounding box into the view. */
    void frameAll();
    void setShowGrid(bool on);
    /** Global switch for the ghost poses (the frames set by setGhostFrames are kept). */
    void setShowGhosts(bool on);

signals:
    /** The user asked to frame all (double click, F, context menu); the view has already done it. */
    void frameAllRequested();
    void followRootChanged(bool on);
    void showGridChanged(bool on);
    void showGhostsChanged(bool on);

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;

    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void contextMenuEvent(QContextMenuEvent *event) override;

private:
    /** Drops every GL object of ours; the context must still exist. */
    void releaseGlObjects();

    // The passes of paintGL(), in drawing order.
    void drawBackground();
    void uploadInstances();
    void drawFloor(const QMatrix4x4 &view, const QMatrix4x4 &proj);
    void drawCharacter(const QMatrix4x4 &view, const QMatrix4x4 &proj);
    void drawAxisGizmo(const QMatrix4x4 &view, int w, int h, qreal dpr);
    void drawPose(int slot, int count);

    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace mocapcut
