// SPDX-License-Identifier: GPL-3.0-or-later
#include "skeleton/orbitcamera.h"

#include <QTest>
#include <QVector4D>
#include <cmath>

using namespace mocapcut;

class TestOrbitCamera : public QObject {
    Q_OBJECT
private slots:
    void fitAllPutsBoxInsideFrustum_data();
    void fitAllPutsBoxInsideFrustum();
    void orbitKeepsDistanceAndTarget();
    void orbitClampsPitch();
    void panMovesTargetInViewPlane();
    void panFollowsCursor();
    void zoomChangesDistanceAndClamps();
    void viewMatrixLooksAtTarget();
};

static QVector3D corner(const QVector3D &mn, const QVector3D &mx, int i)
{
    return QVector3D(i & 1 ? mx.x() : mn.x(), i & 2 ? mx.y() : mn.y(), i & 4 ? mx.z() : mn.z());
}

void TestOrbitCamera::fitAllPutsBoxInsideFrustum_data()
{
    QTest::addColumn<QVector3D>("boxMin");
    QTest::addColumn<QVector3D>("boxMax");
    QTest::addColumn<float>("aspect");
    QTest::addColumn<float>("yaw");
    QTest::addColumn<float>("pitch");
    // Units differ between files: CMU inches*0.45 (~40 tall), centimetres, metres.
    QTest::newRow("cmu units, wide") << QVector3D(-10, 0, -8) << QVector3D(12, 38, 30) << 800.0f / 600.0f << 30.0f << 15.0f;
    QTest::newRow("metres, tall widget") << QVector3D(-0.4f, 0, -0.3f) << QVector3D(0.5f, 1.8f, 0.2f) << 0.5f << -120.0f << 40.0f;
    QTest::newRow("centimetres, walk") << QVector3D(-300, 0, -40) << QVector3D(400, 175, 60) << 2.0f << 90.0f << -20.0f;
    QTest::newRow("flat box from above") << QVector3D(-1, 0, -1) << QVector3D(1, 0.01f, 1) << 1.0f << 0.0f << 89.0f;
}

void TestOrbitCamera::fitAllPutsBoxInsideFrustum()
{
    QFETCH(QVector3D, boxMin);
    QFETCH(QVector3D, boxMax);
    QFETCH(float, aspect);
    QFETCH(float, yaw);
    QFETCH(float, pitch);
    OrbitCamera cam;
    cam.setYaw(yaw);
    cam.setPitch(pitch);
    cam.setTarget(QVector3D(1000, -500, 42)); // far away before fitting
    cam.setDistance(0.001f);
    cam.fitBox(boxMin, boxMax, aspect);
    QVERIFY(qFuzzyCompare(cam.target(), (boxMin + boxMax) * 0.5f));
    const QMatrix4x4 mvp = cam.projectionMatrix(aspect) * cam.viewMatrix();
    float maxAbs = 0.0f;
    for (int i = 0; i < 8; ++i) {
        const QVector4D clip = mvp * QVector4D(corner(boxMin, boxMax, i), 1.0f);
        QVERIFY2(clip.w() > 0.0f, "corner behind the camera");
        const QVector3D ndc = clip.toVector3DAffine();
        QVERIFY2(std::abs(ndc.x()) <= 1.0f && std::abs(ndc.y()) <= 1.0f,
                 qPrintable(QStringLiteral("corner %1 at ndc %2 %3").arg(i).arg(ndc.x()).arg(ndc.y())));
        QVERIFY2(ndc.z() > -1.0f && ndc.z() < 1.0f, "corner outside near/far");
        maxAbs = std::max({maxAbs, std::abs(ndc.x()), std::abs(ndc.y())});
    }
    // Tight: the box fills the view in at least one direction (not a loose sphere fit).
    QVERIFY2(maxAbs > 0.8f, qPrintable(QString::number(maxAbs)));
}

void TestOrbitCamera::orbitKeepsDistanceAndTarget()
{
    OrbitCamera cam;
    cam.setTarget(QVector3D(1, 2, 3));
    cam.setDistance(7.5f);
    const QVector3D eye0 = cam.eye();
    cam.orbit(120.0f, -35.0f);
    QCOMPARE(cam.target(), QVector3D(1, 2, 3));
    QVERIFY(std::abs((cam.eye() - cam.target()).length() - 7.5f) < 1e-4f);
    QVERIFY((cam.eye() - eye0).length() > 1.0f);
    // Dragging right moves the eye to the left (the scene turns with the mouse).
    OrbitCamera c2;
    c2.setYaw(0);
    c2.setPitch(0);
    const QVector3D right = c2.right();
    const QVector3D before = c2.eye();
    c2.orbit(10.0f, 0.0f);
    QVERIFY(QVector3D::dotProduct(c2.eye() - before, right) < 0.0f);
}

void TestOrbitCamera::orbitClampsPitch()
{
    OrbitCamera cam;
    cam.orbit(0.0f, 1.0e5f);
    QCOMPARE(cam.pitch(), OrbitCamera::kMaxPitch);
    cam.orbit(0.0f, -1.0e5f);
    QCOMPARE(cam.pitch(), -OrbitCamera::kMaxPitch);
    // Up stays a proper unit vector even at the limit (no flip, no NaN).
    QVERIFY(std::abs(cam.up().length() - 1.0f) < 1e-4f);
    QVERIFY(cam.up().y() > 0.0f);
}

void TestOrbitCamera::panMovesTargetInViewPlane()
{
    OrbitCamera cam;
    cam.setTarget(QVector3D(0, 1, 0));
    cam.setDistance(10.0f);
    const QVector3D fwd = cam.forward();
    const float dist = cam.distance();
    cam.pan(50.0f, -20.0f, 600);
    const QVector3D moved = cam.target() - QVector3D(0, 1, 0);
    QVERIFY(moved.length() > 0.1f);
    QVERIFY(std::abs(QVector3D::dotProduct(moved, fwd)) < 1e-4f); // stays in the view plane
    QCOMPARE(cam.distance(), dist);
    QVERIFY(QVector3D::dotProduct(moved, cam.right()) < 0.0f);    // drag right: scene follows right
    QVERIFY(QVector3D::dotProduct(moved, cam.up()) < 0.0f);       // drag up: scene goes up
}

void TestOrbitCamera::panFollowsCursor()
{
    // A point at the target moves by exactly the dragged number of pixels.
    OrbitCamera cam;
    cam.setTarget(QVector3D(0, 0, 0));
    cam.setDistance(4.0f);
    const int w = 800, h = 600;
    const float aspect = float(w) / h;
    auto toPixels = [&](const QVector3D &p) {
        const QVector3D ndc = (cam.projectionMatrix(aspect) * cam.viewMatrix()).map(p);
        return QPointF((ndc.x() + 1) * 0.5 * w, (1 - ndc.y()) * 0.5 * h);
    };
    const QPointF before = toPixels(QVector3D(0, 0, 0));
    cam.pan(40.0f, 25.0f, h);
    const QPointF after = toPixels(QVector3D(0, 0, 0));
    QVERIFY2(std::abs(after.x() - before.x() - 40.0) < 0.5 && std::abs(after.y() - before.y() - 25.0) < 0.5,
             qPrintable(QStringLiteral("%1 %2").arg(after.x() - before.x()).arg(after.y() - before.y())));
}

void TestOrbitCamera::zoomChangesDistanceAndClamps()
{
    OrbitCamera cam;
    cam.setDistanceLimits(1.0f, 100.0f);
    cam.setDistance(10.0f);
    cam.zoom(1.0f);
    QVERIFY(cam.distance() < 10.0f);
    cam.zoom(-2.0f);
    QVERIFY(cam.distance() > 10.0f);
    cam.zoom(1000.0f);
    QCOMPARE(cam.distance(), 1.0f);
    cam.zoom(-1000.0f);
    QCOMPARE(cam.distance(), 100.0f);
    cam.setDistance(-5.0f);
    QCOMPARE(cam.distance(), 1.0f);
}

void TestOrbitCamera::viewMatrixLooksAtTarget()
{
    OrbitCamera cam;
    cam.setTarget(QVector3D(3, 4, 5));
    cam.setYaw(77);
    cam.setPitch(-30);
    cam.setDistance(12);
    const QVector3D inView = cam.viewMatrix().map(cam.target());
    QVERIFY(std::abs(inView.x()) < 1e-4f && std::abs(inView.y()) < 1e-4f);
    QVERIFY(std::abs(inView.z() + 12.0f) < 1e-3f);
    // World up projects upwards on screen.
    const QVector3D upInView = cam.viewMatrix().mapVector(QVector3D(0, 1, 0));
    QVERIFY(upInView.y() > 0.5f);
}

QTEST_GUILESS_MAIN(TestOrbitCamera)
#include "tst_orbitcamera.moc"
