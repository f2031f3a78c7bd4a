// SPDX-License-Identifier: GPL-3.0-or-later
// Smoke and looks test of the 3D skeleton view; needs an X server with OpenGL
// 3.3 (CTest runs it under xvfb-run, where Mesa's llvmpipe provides it).
#include "featurepalette.h"
#include "skeleton/skeletonview.h"

#include "analysis/bonemap.h"
#include "io/takereader.h"

#include <QDir>
#include <QElapsedTimer>
#include <QImage>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <ctime>

using namespace mocapcut;

namespace {

struct ImageStats {
    int changed = 0;                 // pixels that differ from the empty view
    QRect changedBox;                // bounding box of those pixels
    int family[4] = {0, 0, 0, 0};    // arm left (blue), arm right (orange), leg left (green), leg right (pink)
    double familyY[4] = {0, 0, 0, 0};
    QRect saturatedBox;              // bounding box of feature-coloured pixels
    QRect figureBox;                 // feature-coloured or bright neutral (bones, joints, head)
};

// Hue families of the palette; lit shading keeps the hue, so classify by hue.
int familyOf(const QColor &c)
{
    const float h = c.hsvHueF() * 360.0f;
    if (c.hsvSaturationF() < 0.35f || c.valueF() < 0.22f || h < 0.0f)
        return -1;
    if (h >= 185 && h <= 215)
        return 0;
    if (h >= 18 && h <= 50)
        return 1;
    if (h >= 95 && h <= 175)
        return 2;
    if (h >= 300 && h <= 345)
        return 3;
    return -1;
}

ImageStats analyse(const QImage &img, const QImage &background)
{
    ImageStats s;
    int minX = img.width(), minY = img.height(), maxX = -1, maxY = -1;
    int sMinX = img.width(), sMinY = img.height(), sMaxX = -1, sMaxY = -1;
    int fMinX = img.width(), fMinY = img.height(), fMaxX = -1, fMaxY = -1;
    for (int y = 0; y < img.height(); ++y) {
        for (int x = 0; x < img.width(); ++x) {
            const QRgb a = img.pixel(x, y);
            const QRgb b = background.pixel(x, y);
            const int diff = std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b));
            if (diff > 30) {
                ++s.changed;
                minX = std::min(minX, x); maxX = std::max(maxX, x);
                minY = std::min(minY, y); maxY = std::max(maxY, y);
            }
            const QColor color(a);
            const int f = familyOf(color);
            if (f >= 0 || (color.hsvSaturationF() < 0.25f && color.valueF() > 0.6f)) {
                fMinX = std::min(fMinX, x); fMaxX = std::max(fMaxX, x);
                fMinY = std::min(fMinY, y); fMaxY = std::max(fMaxY, y);
            }
            if (f >= 0) {
                ++s.family[f];
                s.familyY[f] += y;
                sMinX = std::min(sMinX, x); sMaxX = std::max(sMaxX, x);
                sMinY = std::min(sMinY, y); sMaxY = std::max(sMaxY, y);
            }
        }
    }
    for (int f = 0; f < 4; ++f)
        if (s.family[f] > 0)
            s.familyY[f] /= s.family[f];
    if (maxX >= 0)
        s.changedBox = QRect(QPoint(minX, minY), QPoint(maxX, maxY));
    if (fMaxX >= 0)
        s.figureBox = QRect(QPoint(fMinX, fMinY), QPoint(fMaxX, fMaxY));
    if (sMaxX >= 0)
        s.saturatedBox = QRect(QPoint(sMinX, sMinY), QPoint(sMaxX, sMaxY));
    return s;
}

double processCpuMs()
{
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec * 1.0e3 + ts.tv_nsec / 1.0e6;
}

QString screenshotDir()
{
    const QString dir = qEnvironmentVariable("MOCAPCUT_SCREENSHOT_DIR",
                                             QStringLiteral(MOCAPCUT_BINARY_DIR "/screenshots"));
    QDir().mkpath(dir);
    return dir;
}

/** Exposes paintGL so the test can time rendering including glFinish. */
class ProbeView : public SkeletonView {
public:
    double timedPaint()
    {
        makeCurrent();
        QElapsedTimer t;
        t.start();
        paintGL();
        context()->functions()->glFinish();
        const double ms = t.nsecsElapsed() / 1.0e6;
        doneCurrent();
        return ms;
    }
};

} // namespace

class TestSkeletonView : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void rendersUprightSkeleton_data();
    void rendersUprightSkeleton();
    void ghostsAndGridChangeTheImage();
    void interactionAndMenuState();
    void clearShowsOnlyBackground();
    void paintTiming();
    void cleanupTestCase();

private:
    bool load(const QString &relPath, Take &take, BoneMap &map);
    QImage grab();

    std::unique_ptr<ProbeView> mView;
    QImage mBackground;
};

bool TestSkeletonView::load(const QString &relPath, Take &take, BoneMap &map)
{
    LoadError error;
    const QString path = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/") + relPath;
    if (!BvhReader::readFile(path, take, error)) {
        qWarning("%s", qPrintable(error.message));
        return false;
    }
    const BoneMapResult result = detectBoneMap(take.skeleton);
    map = result.map;
    if (!result.ok())
        qWarning("bone map: %s", qPrintable(result.message));
    return true;
}

QImage TestSkeletonView::grab()
{
    return mView->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
}

void TestSkeletonView::initTestCase()
{
    mView = std::make_unique<ProbeView>();
    mView->resize(800, 600);
    mView->show();
    if (!QTest::qWaitForWindowExposed(mView.get()))
        QSKIP("The skeleton view window could not be exposed (no usable display)");
    // Rendering happens lazily; grabbing forces the context into existence.
    mBackground = grab();
    QOpenGLContext *ctx = mView->context();
    if (!ctx || !ctx->isValid())
        QSKIP("No OpenGL context could be created on this display (run under xvfb-run with Mesa)");
    if (ctx->format().version() < qMakePair(3, 3))
        QSKIP(qPrintable(QStringLiteral("OpenGL 3.3 core is not available: %1").arg(mView->renderError())));
    QVERIFY2(mView->renderError().isEmpty(), qPrintable(mView->renderError()));
    QCOMPARE(mBackground.size(), QSize(800, 600) * mView->devicePixelRatio());
    QCOMPARE(mView->frame(), -1);
}

void TestSkeletonView::rendersUprightSkeleton_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("frame");
    QTest::addColumn<bool>("zUp");
    QTest::addColumn<double>("minHeightShare"); // of the view height, after frame-all
    QTest::addColumn<bool>("expectTaller");     // not for T-poses: arm span ~ height
    // 13_29 starts in a T-pose, arms out, then the exercise; CMU inches*0.45.
    QTest::newRow("cmu 13_29 t-pose") << "cmu/bvh/13_29.bvh" << 0 << false << 0.45 << false;
    QTest::newRow("cmu 13_29 exercise") << "cmu/bvh/13_29.bvh" << 1500 << false << 0.45 << false;
    // Z-up skeleton (pybvh standard skeleton), a single T-pose frame.
    QTest::newRow("z-up single frame") << "bvh/single_frame__pybvh_standard_skeleton.bvh" << 0 << true << 0.6 << false;
    // Centimetres, walking.
    QTest::newRow("sfu walk cm") << "bvh/sfu_0005_Walking001__bvhtodeepmimic.bvh" << 40 << false << 0.3 << true;
}

void TestSkeletonView::rendersUprightSkeleton()
{
    QFETCH(QString, file);
    QFETCH(int, frame);
    QFETCH(bool, zUp);
    QFETCH(double, minHeightShare);
    QFETCH(bool, expectTaller);
    Take take;
    BoneMap map;
    QVERIFY2(load(file, take, map), qPrintable(file));
    QCOMPARE(take.upAxis == UpAxis::Z, zUp);
    QVERIFY(frame < take.motion.frameCount());

    mView->setTake(take.skeleton, &take.motion, take.upAxis, map);
    mView->setFrame(frame);
    QCOMPARE(mView->frame(), frame);
    const QImage img = grab();
    const QString name = QString::fromLatin1(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('_'));
    QVERIFY(img.save(screenshotDir() + QLatin1Char('/') + name + QStringLiteral(".png")));

    const int total = img.width() * img.height();
    const int changed = analyse(img, mBackground).changed;
    QVERIFY2(changed > total / 100, qPrintable(QStringLiteral("only %1 pixels drawn").arg(changed)));

    // Judge colours and shape without the grid, whose axis lines are tinted too.
    mView->setShowGrid(false);
    const ImageStats s = analyse(grab(), mBackground);
    mView->setShowGrid(true);
    // Every limb colour family is on screen (the bone map coloured the limbs).
    QVERIFY(map.isComplete());
    for (int f = 0; f < 4; ++f)
        QVERIFY2(s.family[f] > 40, qPrintable(QStringLiteral("colour family %1: %2 pixels").arg(f).arg(s.family[f])));
    // Upright: legs below arms on screen, and the figure is taller than wide.
    const double armsY = (s.familyY[0] + s.familyY[1]) / 2;
    const double legsY = (s.familyY[2] + s.familyY[3]) / 2;
    QVERIFY2(legsY > armsY + img.height() * 0.08,
             qPrintable(QStringLiteral("arms at y=%1, legs at y=%2").arg(armsY).arg(legsY)));
    const QRect box = s.figureBox;
    if (expectTaller)
        QVERIFY2(box.height() > box.width(),
             qPrintable(QStringLiteral("figure box %1x%2").arg(box.width()).arg(box.height())));
    // Whole and well framed: not cut by the border, filling a fair part of the height.
    QVERIFY2(box.top() > 2 && box.bottom() < img.height() - 3 && box.left() > 2 && box.right() < img.width() - 3,
             qPrintable(QStringLiteral("figure box %1,%2 %3x%4 touches the border")
                            .arg(box.left()).arg(box.top()).arg(box.width()).arg(box.height())));
    QVERIFY2(box.height() > img.height() * minHeightShare,
             qPrintable(QStringLiteral("figure only %1 px tall").arg(box.height())));
}

void TestSkeletonView::ghostsAndGridChangeTheImage()
{
    Take take;
    BoneMap map;
    QVERIFY(load(QStringLiteral("cmu/bvh/13_29.bvh"), take, map));
    mView->setTake(take.skeleton, &take.motion, take.upAxis, map);
    mView->setFrame(1500);
    const QImage plain = grab();

    mView->setGhostFrames(1440, 1560);
    const QImage ghosts = grab();
    QVERIFY(ghosts.save(screenshotDir() + QStringLiteral("/ghosts.png")));
    const ImageStats g = analyse(ghosts, plain);
    QVERIFY2(g.changed > 500, qPrintable(QString::number(g.changed)));

    QSignalSpy ghostSpy(mView.get(), &SkeletonView::showGhostsChanged);
    mView->setShowGhosts(false);
    QCOMPARE(ghostSpy.count(), 1);
    QCOMPARE(analyse(grab(), plain).changed, 0);
    mView->setShowGhosts(true);
    mView->setGhostFrames(-1, -1);
    QCOMPARE(analyse(grab(), plain).changed, 0);

    QSignalSpy gridSpy(mView.get(), &SkeletonView::showGridChanged);
    mView->setShowGrid(false);
    QCOMPARE(gridSpy.count(), 1);
    const QImage noGrid = grab();
    QVERIFY(noGrid.save(screenshotDir() + QStringLiteral("/no_grid.png")));
    QVERIFY(analyse(noGrid, plain).changed > 1000);
    mView->setShowGrid(true);
}

void TestSkeletonView::interactionAndMenuState()
{
    Take take;
    BoneMap map;
    QVERIFY(load(QStringLiteral("cmu/bvh/13_29.bvh"), take, map));
    mView->setTake(take.skeleton, &take.motion, take.upAxis, map);
    mView->setFrame(0);
    const QImage framed = grab();

    // Orbit with a left drag changes the picture.
    QTest::mousePress(mView.get(), Qt::LeftButton, {}, QPoint(400, 300));
    QMouseEvent move(QEvent::MouseMove, QPointF(520, 330), mView->mapToGlobal(QPointF(520, 330)),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(mView.get(), &move);
    QTest::mouseRelease(mView.get(), Qt::LeftButton, {}, QPoint(520, 330));
    const QImage orbited = grab();
    QVERIFY(orbited.save(screenshotDir() + QStringLiteral("/orbited.png")));
    QVERIFY(analyse(orbited, framed).changed > 2000);

    // Wheel zoom in makes the figure bigger.
    const ImageStats before = analyse(orbited, mBackground);
    QWheelEvent wheel(QPointF(400, 300), mView->mapToGlobal(QPointF(400, 300)), QPoint(), QPoint(0, 240),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(mView.get(), &wheel);
    const ImageStats zoomed = analyse(grab(), mBackground);
    QVERIFY2(zoomed.saturatedBox.height() > before.saturatedBox.height(),
             qPrintable(QStringLiteral("%1 -> %2").arg(before.saturatedBox.height()).arg(zoomed.saturatedBox.height())));

    // F frames all again and says so.
    QSignalSpy frameSpy(mView.get(), &SkeletonView::frameAllRequested);
    QTest::keyClick(mView.get(), Qt::Key_F);
    QCOMPARE(frameSpy.count(), 1);
    // Double click does the same.
    QTest::mouseDClick(mView.get(), Qt::LeftButton, {}, QPoint(300, 300));
    QCOMPARE(frameSpy.count(), 2);

    QSignalSpy followSpy(mView.get(), &SkeletonView::followRootChanged);
    mView->setFollowRoot(true);
    QVERIFY(mView->followRoot());
    QCOMPARE(followSpy.count(), 1);
    mView->setFrame(take.motion.frameCount() - 1);
    const ImageStats followed = analyse(grab(), mBackground);
    QVERIFY(followed.changed > 5000);
    mView->setFollowRoot(false);
    QCOMPARE(followSpy.count(), 2);

    // Out-of-range frames clamp.
    mView->setFrame(1 << 30);
    QCOMPARE(mView->frame(), take.motion.frameCount() - 1);
    mView->setFrame(-5);
    QCOMPARE(mView->frame(), 0);
}

void TestSkeletonView::clearShowsOnlyBackground()
{
    mView->clear();
    QCOMPARE(mView->frame(), -1);
    const ImageStats s = analyse(grab(), mBackground);
    QCOMPARE(s.changed, 0);
}

void TestSkeletonView::paintTiming()
{
    Take take;
    BoneMap map;
    QVERIFY(load(QStringLiteral("cmu/bvh/13_29.bvh"), take, map));
    mView->setTake(take.skeleton, &take.motion, take.upAxis, map);
    mView->setGhostFrames(100, 300);
    QSignalSpy swapped(mView.get(), &QOpenGLWidget::frameSwapped);
    // Move the playhead like playback does and wait for each frame to reach
    // the window: FK + upload + render + composition, as the user sees it.
    const int frames = 180;
    double cpuMs = 0.0;
    QElapsedTimer timer;
    for (int i = -10; i < frames; ++i) {
        if (i == 0)
            timer.start();
        mView->setFrame(200 + std::max(i, 0) * 4);
        const int before = swapped.count();
        QVERIFY(swapped.wait(2000) || swapped.count() > before);
        if (i >= 0)
            cpuMs += mView->lastPaintMs();
    }
    const double wallMs = timer.nsecsElapsed() / 1.0e6 / frames;

    // Rasterisation alone: paint into the widget's framebuffer and wait for the
    // (software) GPU to finish, so lazy command submission cannot hide the cost.
    // The machine may be shared: process CPU time (all llvmpipe threads) is
    // the load-independent cost, wall time what this run happened to get.
    double renderMs = 0.0;
    const double cpu0 = processCpuMs();
    const int probes = 60;
    for (int i = 0; i < probes; ++i) {
        mView->setFrame(400 + i);
        renderMs += mView->timedPaint();
    }
    const double renderCpuMs = (processCpuMs() - cpu0) / probes;
    renderMs /= probes;
    qInfo("SkeletonView 800x600, 2 ghosts: %.2f ms per displayed frame (setFrame to frameSwapped), "
          "%.2f ms paintGL+glFinish wall (%.2f ms process CPU time, all threads), %.3f ms CPU on the GUI thread inside paintGL",
          wallMs, renderMs, renderCpuMs, cpuMs / frames);
    // Reported, not asserted (benchmarks are not timed tests: docs/PERFORMANCE.md); the
    // target is < 16.7 ms for 60 fps on an idle 2-core machine.
    QVERIFY(renderCpuMs > 0.0);
    mView->setGhostFrames(-1, -1);
}

void TestSkeletonView::cleanupTestCase()
{
    mView.reset();
}

QTEST_MAIN(TestSkeletonView)
#include "tst_skeletonview.moc"
