// SPDX-License-Identifier: GPL-3.0-or-later
#include "skeletonview.h"

#include "orbitcamera.h"
#include "skeletonmesh.h"
#include "skeletonmeshscene.h"

#include "model/motion.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLBuffer>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QSettings>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <QtMath>
#include <algorithm>
#include <array>
#include <cmath>

// Q_INIT_RESOURCE must be used outside any namespace; the shaders live in a
// static library whose resource initialiser the linker would otherwise drop.
static void initSkeletonViewResources()
{
    Q_INIT_RESOURCE(skeletonview);
}

namespace mocapcut {

namespace {

constexpr int kPoseSlots = 3;        // current pose, ghost before, ghost after
constexpr int kGizmoInstances = 4;   // three axes and a centre ball
constexpr float kGhostAlpha = 0.32f;

QVector3D toQt(const Eigen::Vector3f &v) { return QVector3D(v.x(), v.y(), v.z()); }

/**
 * Multisampling for the view: 4x on a GPU, none on software OpenGL, where 4x MSAA
 * tripled the CPU time per frame and scrubbing fell far below 60 fps
 * (docs/PERFORMANCE.md, "Measurements behind the code"). The setting
 * "skeletonView/samples" (0-16) overrides the choice.
 * Probed once per process with a throw-away context (GUI thread, like glsupport).
 */
int preferredSamples()
{
    static const int samples = [] {
        bool forced = false;
        const int setting = QSettings().value(QStringLiteral("skeletonView/samples")).toInt(&forced);
        if (forced)
            return std::clamp(setting, 0, 16);
        if (QGuiApplication::platformName() == QLatin1String("offscreen") || qEnvironmentVariableIntValue("LIBGL_ALWAYS_SOFTWARE") != 0)
            return 0;
        QOpenGLContext context;
        if (!context.create())
            return 0;
        QOffscreenSurface surface;
        surface.setFormat(context.format());
        surface.create();
        if (!surface.isValid() || !context.makeCurrent(&surface))
            return 0;
        const GLubyte *name = context.functions()->glGetString(GL_RENDERER);
        const QByteArray renderer = QByteArray(name ? reinterpret_cast<const char *>(name) : "").toLower();
        context.doneCurrent();
        for (const char *software : {"llvmpipe", "softpipe", "swrast", "software", "lavapipe", "gdi generic"})
            if (renderer.isEmpty() || renderer.contains(software))
                return 0;
        return 4;
    }();
    return samples;
}

/** 1, 2 or 5 times a power of ten, closest to x from below. */
float niceStep(float x)
{
    const float p = std::pow(10.0f, std::floor(std::log10(std::max(x, 1.0e-6f))));
    const float m = x / p;
    return (m >= 5.0f ? 5.0f : m >= 2.0f ? 2.0f : 1.0f) * p;
}

} // namespace

struct SkeletonView::Private {
    SkeletonMeshScene scene;
    OrbitCamera camera;
    const Motion *motion = nullptr;
    UpAxis up = UpAxis::Y;
    int frame = -1;
    int ghostBefore = -1;
    int ghostAfter = -1;
    bool followRoot = false;
    bool showGrid = true;
    bool showGhosts = true;
    double lastPaintMs = 0.0;

    // CPU copies of the instance data; sized by setTake, written per frame.
    std::vector<CapsuleInstance> instances; // kPoseSlots * perPose + gizmo
    int perPose = 0;
    bool instancesDirty = false;
    Eigen::Vector3f prevRoot = Eigen::Vector3f::Zero();

    // Floor layout (per take).
    float gridStep = 1.0f;
    float floorExtent = 10.0f;
    float fadeRadius = 10.0f;
    QVector2D floorCenter;

    // GL state.
    bool glReady = false;
    QMetaObject::Connection contextConnection;
    QString glError;
    std::unique_ptr<QOpenGLShaderProgram> capsuleProgram;
    std::unique_ptr<QOpenGLShaderProgram> floorProgram;
    std::unique_ptr<QOpenGLShaderProgram> backgroundProgram;
    QOpenGLVertexArrayObject capsuleVao;
    QOpenGLVertexArrayObject floorVao;
    QOpenGLVertexArrayObject backgroundVao;
    QOpenGLBuffer meshVbo{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer meshIbo{QOpenGLBuffer::IndexBuffer};
    // One buffer per pose slot (current, ghost before, ghost after, gizmo), all
    // read from offset 0: llvmpipe specialises vertex fetch on attribute
    // offsets, so re-pointing into one shared buffer cost a re-JIT per slot.
    std::array<QOpenGLBuffer, kPoseSlots + 1> instanceVbos;
    QOpenGLBuffer floorVbo{QOpenGLBuffer::VertexBuffer};
    int indexCount = 0;
    int instanceCapacity = 0;

    // Mouse.
    enum class Drag { None, Orbit, Pan };
    Drag drag = Drag::None;
    QPointF lastMouse;
    bool cameraFittedForSize = false;
};

SkeletonView::SkeletonView(QWidget *parent)
    : QOpenGLWidget(parent), d(std::make_unique<Private>())
{
    initSkeletonViewResources();
    QSurfaceFormat fmt = format();
    fmt.setRenderableType(QSurfaceFormat::OpenGL);
    fmt.setVersion(3, 3);
    fmt.setProfile(QSurfaceFormat::CoreProfile);
    fmt.setDepthBufferSize(24);
    fmt.setStencilBufferSize(8);
    fmt.setSamples(preferredSamples());
    setFormat(fmt);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setToolTip(tr("Drag to orbit, middle-drag or Shift+drag to pan, wheel to zoom, "
                  "double-click or F to frame the whole motion"));
    d->instances.resize(kGizmoInstances);
}

SkeletonView::~SkeletonView()
{
    // QOpenGLWidget's destructor destroys the context after our members are gone;
    // the aboutToBeDestroyed handler must not run then (it would touch a dead d).
    disconnect(d->contextConnection);
    // The GL objects belong to our context; release them while it is current.
    if (d->glReady && context())
        releaseGlObjects();
}

void SkeletonView::releaseGlObjects()
{
    makeCurrent();
    d->capsuleProgram.reset();
    d->floorProgram.reset();
    d->backgroundProgram.reset();
    d->capsuleVao.destroy();
    d->floorVao.destroy();
    d->backgroundVao.destroy();
    d->meshVbo.destroy();
    d->meshIbo.destroy();
    for (QOpenGLBuffer &b : d->instanceVbos)
        b.destroy();
    d->floorVbo.destroy();
    d->instanceCapacity = 0;
    d->glReady = false;
    doneCurrent();
}

QSize SkeletonView::minimumSizeHint() const { return QSize(160, 120); }
QSize SkeletonView::sizeHint() const { return QSize(640, 480); }

void SkeletonView::setTake(const Skeleton &skeleton, const Motion *motion, UpAxis up, const BoneMap &map)
{
    d->scene.setTake(skeleton, motion, up, map);
    d->motion = d->scene.isEmpty() ? nullptr : motion;
    d->up = up;
    d->ghostBefore = d->ghostAfter = -1;
    d->perPose = d->scene.instancesPerPose();
    // All per-take allocation happens here; frames then only overwrite.
    d->instances.assign(static_cast<size_t>(kPoseSlots * d->perPose + kGizmoInstances), CapsuleInstance{});
    d->frame = d->motion ? 0 : -1;

    if (d->motion) {
        const float size = d->scene.characterSize();
        const Eigen::Vector3f lo = d->scene.boundsMin();
        const Eigen::Vector3f hi = d->scene.boundsMax();
        d->gridStep = niceStep(size * 0.15f);
        const float halfDiag = 0.5f * std::hypot(hi.x() - lo.x(), hi.z() - lo.z());
        d->fadeRadius = std::max(6.0f * size, halfDiag + 3.0f * size);
        d->floorExtent = d->fadeRadius * 1.05f;
        d->floorCenter = QVector2D(0.5f * (lo.x() + hi.x()), 0.5f * (lo.z() + hi.z()));
        // Default view: three-quarter front, slightly from above, like a
        // viewport's "front-left" preset, relative to where the actor faces.
        const Eigen::Vector3f f = d->scene.facing();
        d->camera.setYaw(qRadiansToDegrees(std::atan2(f.x(), f.z())) - 35.0f);
        d->camera.setPitch(12.0f);
        d->camera.setFieldOfView(35.0f);
    }
    d->cameraFittedForSize = false;
    setFrame(d->frame);
    frameAll();
}

void SkeletonView::clear()
{
    setTake(Skeleton(), nullptr, UpAxis::Y, BoneMap());
}

void SkeletonView::setBoneColours(const Skeleton &skeleton, const BoneMap &map, BoneRef highlight)
{
    if (!d->motion)
        return;
    d->scene.colourBones(skeleton, map, highlight);
    setFrame(d->frame);
}

int SkeletonView::frame() const { return d->frame; }
bool SkeletonView::followRoot() const { return d->followRoot; }
bool SkeletonView::showGrid() const { return d->showGrid; }
bool SkeletonView::showGhosts() const { return d->showGhosts; }
double SkeletonView::lastPaintMs() const { return d->lastPaintMs; }
QString SkeletonView::renderError() const { return d->glError; }

void SkeletonView::setFrame(int frame)
{
    if (!d->motion) {
        d->frame = -1;
        update();
        return;
    }
    d->frame = std::clamp(frame, 0, d->scene.frameCount() - 1);
    d->scene.writePose(d->frame, d->instances.data());
    const Eigen::Vector3f root = d->scene.lastRoot();
    if (d->followRoot) {
        // Carry the target along horizontally; the user's own pan offset stays.
        Eigen::Vector3f delta = root - d->prevRoot;
        delta.y() = 0.0f;
        d->camera.setTarget(d->camera.target() + toQt(delta));
    }
    d->prevRoot = root;
    d->instancesDirty = true;
    update();
}

void SkeletonView::setGhostFrames(int before, int after)
{
    if (before == d->ghostBefore && after == d->ghostAfter)
        return;
    d->ghostBefore = before;
    d->ghostAfter = after;
    if (d->motion) {
        // Before the cut in a cool tint, after it in a warm one, like onion skins.
        static const QColor beforeTint(0x6E, 0xA8, 0xFF);
        static const QColor afterTint(0xFF, 0xB0, 0x60);
        CapsuleInstance *base = d->instances.data();
        if (before >= 0)
            d->scene.writePose(before, base + d->perPose, &beforeTint, kGhostAlpha);
        if (after >= 0)
            d->scene.writePose(after, base + 2 * d->perPose, &afterTint, kGhostAlpha);
        // writePose moved lastRoot; keep follow-root tied to the current frame.
        if (d->frame >= 0)
            d->scene.writePose(d->frame, base);
        d->instancesDirty = true;
    }
    update();
}

void SkeletonView::setFollowRoot(bool on)
{
    if (on == d->followRoot)
        return;
    d->followRoot = on;
    if (on && d->motion) {
        const Eigen::Vector3f root = d->scene.lastRoot();
        QVector3D t = d->camera.target();
        d->camera.setTarget(QVector3D(root.x(), t.y(), root.z()));
        d->prevRoot = root;
    }
    emit followRootChanged(on);
    update();
}

void SkeletonView::frameAll()
{
    if (d->motion) {
        const float aspect = height() > 0 ? float(width()) / float(height()) : 4.0f / 3.0f;
        Eigen::Vector3f lo = d->scene.boundsMin();
        Eigen::Vector3f hi = d->scene.boundsMax();
        if (d->followRoot) {
            // Following: frame the character where it is now, not the whole path.
            const Eigen::Vector3f root = d->scene.lastRoot();
            const float s = d->scene.characterSize() * 0.6f;
            lo = Eigen::Vector3f(root.x() - s, lo.y(), root.z() - s);
            hi = Eigen::Vector3f(root.x() + s, hi.y(), root.z() + s);
        }
        d->camera.fitBox(toQt(lo), toQt(hi), aspect);
        // Keep the far plane beyond the faded edge of the floor.
        d->camera.setSceneRadius(std::max(d->camera.sceneRadius(), d->fadeRadius));
        d->cameraFittedForSize = width() > 0 && height() > 0;
    }
    update();
}

void SkeletonView::setShowGrid(bool on)
{
    if (on == d->showGrid)
        return;
    d->showGrid = on;
    emit showGridChanged(on);
    update();
}

void SkeletonView::setShowGhosts(bool on)
{
    if (on == d->showGhosts)
        return;
    d->showGhosts = on;
    emit showGhostsChanged(on);
    update();
}

// --- GL ---------------------------------------------------------------------

static std::unique_ptr<QOpenGLShaderProgram> buildProgram(const QString &name, QString *error)
{
    auto p = std::make_unique<QOpenGLShaderProgram>();
    const QString base = QStringLiteral(":/mocapcut/skeletonview/shaders/") + name;
    if (!p->addCacheableShaderFromSourceFile(QOpenGLShader::Vertex, base + QStringLiteral(".vert"))
        || !p->addCacheableShaderFromSourceFile(QOpenGLShader::Fragment, base + QStringLiteral(".frag"))
        || !p->link()) {
        *error = p->log();
        return nullptr;
    }
    return p;
}

void SkeletonView::initializeGL()
{
    initializeOpenGLFunctions();
    d->glReady = false;
    const QSurfaceFormat fmt = context()->format();
    if (fmt.version() < qMakePair(3, 3)) {
        d->glError = tr("OpenGL 3.3 is required, but only %1.%2 is available")
                         .arg(fmt.majorVersion()).arg(fmt.minorVersion());
        qWarning("SkeletonView: %s", qPrintable(d->glError));
        return;
    }
    // The context goes away when the widget moves to another window (a dock
    // being floated); drop our objects with it, initializeGL runs again later.
    disconnect(d->contextConnection);
    d->contextConnection = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this,
                                   [this] { releaseGlObjects(); });

    QString error;
    d->capsuleProgram = buildProgram(QStringLiteral("capsule"), &error);
    if (d->capsuleProgram)
        d->floorProgram = buildProgram(QStringLiteral("floor"), &error);
    if (d->floorProgram)
        d->backgroundProgram = buildProgram(QStringLiteral("background"), &error);
    if (!d->backgroundProgram) {
        d->glError = tr("Could not build the skeleton shaders: %1").arg(error);
        qWarning("SkeletonView: %s", qPrintable(d->glError));
        return;
    }

    // 12 segments x 4 rings per hemisphere: 216 triangles per capsule instead of 540
    // (18 x 7). Bones cover a few dozen pixels, where the per-pixel lighting hides the
    // facets; software GL (llvmpipe) shades vertices and bins triangles on this thread,
    // and each pose is drawn twice (shadow + body) plus its ghosts, so this is most of
    // the GUI thread's cost per frame there.
    const CapsuleMesh mesh = makeCapsuleMesh(12, 4);
    d->indexCount = static_cast<int>(mesh.indices.size());
    d->capsuleVao.create();
    d->capsuleVao.bind();
    d->meshVbo.create();
    d->meshVbo.bind();
    d->meshVbo.allocate(mesh.vertices.data(), static_cast<int>(mesh.vertices.size() * sizeof(CapsuleVertex)));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(CapsuleVertex), nullptr);
    d->meshIbo.create();
    d->meshIbo.bind();
    d->meshIbo.allocate(mesh.indices.data(), static_cast<int>(mesh.indices.size() * sizeof(std::uint16_t)));
    for (QOpenGLBuffer &b : d->instanceVbos) {
        b = QOpenGLBuffer(QOpenGLBuffer::VertexBuffer);
        b.create();
        b.setUsagePattern(QOpenGLBuffer::DynamicDraw);
    }
    for (GLuint loc = 1; loc <= 3; ++loc) {
        glEnableVertexAttribArray(loc);
        glVertexAttribDivisor(loc, 1);
    }
    d->capsuleVao.release();

    d->floorVao.create();
    d->floorVao.bind();
    const float corners[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    d->floorVbo.create();
    d->floorVbo.bind();
    d->floorVbo.allocate(corners, sizeof(corners));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    d->floorVao.release();

    d->backgroundVao.create();
    d->instanceCapacity = 0;
    d->instancesDirty = true;
    d->glReady = true;
    d->glError.clear();
}

void SkeletonView::resizeGL(int, int)
{
    // A take set before the widget had a size was framed for a guessed aspect.
    if (d->motion && !d->cameraFittedForSize)
        frameAll();
}

void SkeletonView::paintGL()
{
    QElapsedTimer timer;
    timer.start();
    const qreal dpr = devicePixelRatioF();
    const int w = static_cast<int>(width() * dpr);
    const int h = static_cast<int>(height() * dpr);
    glViewport(0, 0, w, h);
    glClearColor(0.17f, 0.18f, 0.20f, 1.0f);
    glClearStencil(0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    if (!d->glReady)
        return;
    drawBackground();
    if (d->motion && d->perPose > 0) {
        const float aspect = h > 0 ? float(w) / float(h) : 1.0f;
        const QMatrix4x4 view = d->camera.viewMatrix();
        const QMatrix4x4 proj = d->camera.projectionMatrix(aspect);
        uploadInstances();
        drawFloor(view, proj);
        drawCharacter(view, proj);
        drawAxisGizmo(view, w, h, dpr);
    }
    d->lastPaintMs = timer.nsecsElapsed() / 1.0e6;
}

void SkeletonView::drawBackground()
{
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    d->backgroundProgram->bind();
    d->backgroundProgram->setUniformValue("uTop", QVector3D(0.36f, 0.38f, 0.42f));
    d->backgroundProgram->setUniformValue("uBottom", QVector3D(0.15f, 0.16f, 0.18f));
    d->backgroundVao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    d->backgroundVao.release();
}

/** Instance buffers: sized once per take; frames only overwrite them. */
void SkeletonView::uploadInstances()
{
    const int needed = d->perPose;
    if (d->instanceCapacity < needed) {
        for (int slot = 0; slot < kPoseSlots; ++slot) {
            QOpenGLBuffer &vbo = d->instanceVbos[static_cast<size_t>(slot)];
            vbo.bind();
            vbo.allocate(needed * static_cast<int>(sizeof(CapsuleInstance)));
        }
        d->instanceVbos[kPoseSlots].bind();
        d->instanceVbos[kPoseSlots].allocate(kGizmoInstances * static_cast<int>(sizeof(CapsuleInstance)));
        d->instanceCapacity = needed;
        d->instancesDirty = true;
    }
    if (d->instancesDirty) {
        // Gizmo: the file's own axes, drawn in the corner.
        CapsuleInstance *g = d->instances.data() + kPoseSlots * d->perPose;
        const Eigen::Vector3f axes[3] = {
            SkeletonMeshScene::toView(Eigen::Vector3f(1, 0, 0), d->up),
            SkeletonMeshScene::toView(Eigen::Vector3f(0, 1, 0), d->up),
            SkeletonMeshScene::toView(Eigen::Vector3f(0, 0, 1), d->up),
        };
        const float axisColors[4][3] = {{0.80f, 0.13f, 0.11f}, {0.25f, 0.62f, 0.10f}, {0.12f, 0.30f, 0.85f}, {0.6f, 0.6f, 0.6f}};
        for (int i = 0; i < 4; ++i) {
            CapsuleInstance &inst = g[i];
            const Eigen::Vector3f e = i < 3 ? Eigen::Vector3f(axes[i] * 0.8f) : Eigen::Vector3f::Zero();
            const float ra = i < 3 ? 0.06f : 0.13f;
            inst.a[0] = inst.a[1] = inst.a[2] = 0.0f;
            inst.a[3] = ra;
            inst.b[0] = e.x(); inst.b[1] = e.y(); inst.b[2] = e.z();
            inst.b[3] = i < 3 ? 0.09f : ra;
            std::copy(axisColors[i], axisColors[i] + 3, inst.color);
            inst.color[3] = 1.0f;
        }
        for (int slot = 0; slot <= kPoseSlots; ++slot) {
            const int count = slot < kPoseSlots ? d->perPose : kGizmoInstances;
            const GLsizeiptr bytes = count * static_cast<GLsizeiptr>(sizeof(CapsuleInstance));
            d->instanceVbos[static_cast<size_t>(slot)].bind();
            // Orphan first: the previous frame may still be rendering from this buffer
            // (llvmpipe rasterises on its own threads after the swap); writing into it
            // would wait for that frame, a fresh store of the same size does not.
            glBufferData(GL_ARRAY_BUFFER, bytes, nullptr, GL_DYNAMIC_DRAW);
            glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, d->instances.data() + slot * d->perPose);
        }
        d->instancesDirty = false;
    }
}

/** Floor: grid, axes and the contact shadow blob, blended over the background. */
void SkeletonView::drawFloor(const QMatrix4x4 &view, const QMatrix4x4 &proj)
{
    const float floorY = d->scene.floorHeight();
    const Eigen::Vector3f root = d->scene.lastRoot();
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    const float size = d->scene.characterSize();
    d->floorProgram->bind();
    d->floorProgram->setUniformValue("uView", view);
    d->floorProgram->setUniformValue("uProj", proj);
    d->floorProgram->setUniformValue("uFloorY", floorY);
    d->floorProgram->setUniformValue("uCenter", d->floorCenter);
    d->floorProgram->setUniformValue("uExtent", d->floorExtent);
    d->floorProgram->setUniformValue("uStep", d->gridStep);
    d->floorProgram->setUniformValue("uMajorEvery", 5.0f);
    d->floorProgram->setUniformValue("uGridAlpha", d->showGrid ? 1.0f : 0.0f);
    d->floorProgram->setUniformValue("uFadeCenter", d->floorCenter);
    d->floorProgram->setUniformValue("uFadeRadius", d->fadeRadius);
    d->floorProgram->setUniformValue("uBlobCenter", QVector2D(root.x(), root.z()));
    d->floorProgram->setUniformValue("uBlobRadius", size * 0.28f);
    d->floorProgram->setUniformValue("uAxisColorA", QVector3D(0.78f, 0.32f, 0.30f));
    d->floorProgram->setUniformValue("uAxisColorB", d->up == UpAxis::Z ? QVector3D(0.45f, 0.70f, 0.28f)
                                                                      : QVector3D(0.33f, 0.50f, 0.85f));
    d->floorVao.bind();
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    d->floorVao.release();
}

void SkeletonView::drawPose(int slot, int count)
{
    d->instanceVbos[static_cast<size_t>(slot)].bind();
    const GLintptr base = 0;
    const GLsizei stride = sizeof(CapsuleInstance);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void *>(base + offsetof(CapsuleInstance, a)));
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void *>(base + offsetof(CapsuleInstance, b)));
    glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void *>(base + offsetof(CapsuleInstance, color)));
    glDrawElementsInstanced(GL_TRIANGLES, d->indexCount, GL_UNSIGNED_SHORT, nullptr, count);
}

/** The current pose with its planar shadow, and the ghost poses; leaves the capsule program and VAO bound. */
void SkeletonView::drawCharacter(const QMatrix4x4 &view, const QMatrix4x4 &proj)
{
    const float floorY = d->scene.floorHeight();
    const float size = d->scene.characterSize();
    d->capsuleProgram->bind();
    d->capsuleProgram->setUniformValue("uView", view);
    d->capsuleProgram->setUniformValue("uProj", proj);
    d->capsuleProgram->setUniformValue("uFloorY", floorY + size * 1.0e-3f);
    d->capsuleProgram->setUniformValue("uLightDir", QVector3D(0.22f, -1.0f, 0.14f).normalized());
    d->capsuleProgram->setUniformValue("uShadowColor", QVector4D(0.0f, 0.0f, 0.0f, 0.34f));
    d->capsuleVao.bind();

    // Planar shadow of the current pose; the stencil lets every floor pixel be
    // darkened once, so overlapping bones do not stack up.
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    d->capsuleProgram->setUniformValue("uShadow", 1);
    drawPose(0, d->perPose);
    glDisable(GL_STENCIL_TEST);

    // Current pose, opaque.
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    d->capsuleProgram->setUniformValue("uShadow", 0);
    drawPose(0, d->perPose);

    // Ghosts: a depth-only pass then colour at equal depth, so each ghost is
    // one clean translucent layer without its inner overlaps showing.
    if (d->showGhosts) {
        glEnable(GL_BLEND);
        const int ghostFrames[2] = {d->ghostBefore, d->ghostAfter};
        for (int i = 0; i < 2; ++i) {
            if (ghostFrames[i] < 0 || ghostFrames[i] >= d->scene.frameCount())
                continue;
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            drawPose(1 + i, d->perPose);
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            glDepthFunc(GL_LEQUAL);
            drawPose(1 + i, d->perPose);
            glDepthFunc(GL_LESS);
        }
        glDisable(GL_BLEND);
    }
}

/** Axis gizmo in the lower-left corner: the file's X/Y/Z, orbiting with the view. */
void SkeletonView::drawAxisGizmo(const QMatrix4x4 &view, int w, int h, qreal dpr)
{
    const int gizmo = std::max(56, static_cast<int>(std::min(w, h) * 0.14f));
    const int margin = static_cast<int>(6 * dpr);
    glEnable(GL_SCISSOR_TEST);
    glScissor(margin, margin, gizmo, gizmo);
    glViewport(margin, margin, gizmo, gizmo);
    glClear(GL_DEPTH_BUFFER_BIT);
    QMatrix4x4 gizmoView;
    gizmoView.translate(0, 0, -3.9f);
    QMatrix4x4 rot = view;
    rot.setColumn(3, QVector4D(0, 0, 0, 1));
    gizmoView *= rot;
    QMatrix4x4 gizmoProj;
    gizmoProj.perspective(30.0f, 1.0f, 0.5f, 10.0f);
    d->capsuleProgram->setUniformValue("uView", gizmoView);
    d->capsuleProgram->setUniformValue("uProj", gizmoProj);
    drawPose(kPoseSlots, kGizmoInstances);
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, w, h);

    d->capsuleVao.release();
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
}

// --- Interaction --------------------------------------------------------------

void SkeletonView::mousePressEvent(QMouseEvent *event)
{
    d->lastMouse = event->position();
    if (event->button() == Qt::MiddleButton
        || (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier)))
        d->drag = Private::Drag::Pan;
    else if (event->button() == Qt::LeftButton)
        d->drag = Private::Drag::Orbit;
    else
        d->drag = Private::Drag::None;
    if (d->drag != Private::Drag::None) {
        setCursor(d->drag == Private::Drag::Pan ? Qt::ClosedHandCursor : Qt::SizeAllCursor);
        event->accept();
        return;
    }
    QOpenGLWidget::mousePressEvent(event);
}

void SkeletonView::mouseMoveEvent(QMouseEvent *event)
{
    if (d->drag == Private::Drag::None) {
        QOpenGLWidget::mouseMoveEvent(event);
        return;
    }
    const QPointF delta = event->position() - d->lastMouse;
    d->lastMouse = event->position();
    if (d->drag == Private::Drag::Orbit)
        d->camera.orbit(static_cast<float>(delta.x()), static_cast<float>(delta.y()));
    else
        d->camera.pan(static_cast<float>(delta.x()), static_cast<float>(delta.y()), height());
    update();
    event->accept();
}

void SkeletonView::mouseReleaseEvent(QMouseEvent *event)
{
    if (d->drag != Private::Drag::None) {
        d->drag = Private::Drag::None;
        unsetCursor();
        event->accept();
        return;
    }
    QOpenGLWidget::mouseReleaseEvent(event);
}

void SkeletonView::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton) {
        QOpenGLWidget::mouseDoubleClickEvent(event);
        return;
    }
    frameAll();
    emit frameAllRequested();
    event->accept();
}

void SkeletonView::wheelEvent(QWheelEvent *event)
{
    const QPoint steps = event->angleDelta();
    if (steps.y() == 0) {
        QOpenGLWidget::wheelEvent(event);
        return;
    }
    d->camera.zoom(static_cast<float>(steps.y()) / 120.0f);
    update();
    event->accept();
}

void SkeletonView::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_F && !(event->modifiers() & (Qt::ControlModifier | Qt::AltModifier))) {
        frameAll();
        emit frameAllRequested();
        event->accept();
        return;
    }
    QOpenGLWidget::keyPressEvent(event);
}

void SkeletonView::contextMenuEvent(QContextMenuEvent *event)
{
    QMenu menu(this);
    QAction *frameAllAction = menu.addAction(tr("Frame all"));
    frameAllAction->setShortcut(QKeySequence(Qt::Key_F));
    frameAllAction->setToolTip(tr("Fit the whole motion into the view"));
    menu.addSeparator();
    QAction *follow = menu.addAction(tr("Follow root"));
    follow->setCheckable(true);
    follow->setChecked(d->followRoot);
    follow->setToolTip(tr("Keep the camera on the character as it moves"));
    QAction *ghosts = menu.addAction(tr("Show ghosts"));
    ghosts->setCheckable(true);
    ghosts->setChecked(d->showGhosts);
    ghosts->setToolTip(tr("Show faint poses just before and after the cut under the playhead"));
    QAction *grid = menu.addAction(tr("Show grid"));
    grid->setCheckable(true);
    grid->setChecked(d->showGrid);
    grid->setToolTip(tr("Show the floor grid"));
    menu.setToolTipsVisible(true);
    frameAllAction->setEnabled(d->motion != nullptr);
    QAction *chosen = menu.exec(event->globalPos());
    if (chosen == frameAllAction) {
        frameAll();
        emit frameAllRequested();
    } else if (chosen == follow) {
        setFollowRoot(follow->isChecked());
    } else if (chosen == ghosts) {
        setShowGhosts(ghosts->isChecked());
    } else if (chosen == grid) {
        setShowGrid(grid->isChecked());
    }
    event->accept();
}

} // namespace mocapcut
