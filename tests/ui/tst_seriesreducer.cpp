// SPDX-License-Identifier: GPL-3.0-or-later
#include "chart/seriesreducer.h"

#include <QElapsedTimer>
#include <QRandomGenerator>
#include <QTest>
#include <cmath>

using namespace mocapcut;

class TestSeriesReducer : public QObject {
    Q_OBJECT
private:
    static std::vector<float> noisySine(int n, quint32 seed)
    {
        QRandomGenerator rng(seed);
        std::vector<float> v(static_cast<size_t>(n));
        for (int i = 0; i < n; ++i)
            v[static_cast<size_t>(i)] = float(std::sin(i * 0.01) + 0.3 * rng.generateDouble());
        return v;
    }

private slots:
    void exactForFewPoints()
    {
        SeriesReducer r({1.f, 3.f, 2.f, 5.f, 4.f});
        const QList<QPointF> pts = r.reduce(0, 4, 100);
        QCOMPARE(pts.size(), 5);
        for (int i = 0; i < 5; ++i) {
            QCOMPARE(pts[i].x(), double(i));
            QCOMPARE(pts[i].y(), double(r.values()[size_t(i)]));
        }
        // Fractional range includes the neighbours so the line reaches the edges.
        const QList<QPointF> part = r.reduce(1.5, 2.5, 100);
        QCOMPARE(part.size(), 3);
        QCOMPARE(part.first().x(), 1.0);
        QCOMPARE(part.last().x(), 3.0);
    }

    void emptyAndOutOfRange()
    {
        SeriesReducer r;
        QVERIFY(r.reduce(0, 100, 100).isEmpty());
        SeriesReducer one({2.f});
        QCOMPARE(one.reduce(-5, 5, 10).size(), 1);
        SeriesReducer s(noisySine(100, 1));
        QVERIFY(s.reduce(10, 5, 10).isEmpty());
        QCOMPARE(s.reduce(-100, 1000, 1000).size(), 100);
    }

    void extremesPreserved_data()
    {
        QTest::addColumn<int>("n");
        QTest::addColumn<int>("pixels");
        QTest::newRow("10k/800") << 10000 << 800;
        QTest::newRow("100k/1500") << 100000 << 1500;
        QTest::newRow("odd 12345/7") << 12345 << 7;
    }
    void extremesPreserved()
    {
        QFETCH(int, n);
        QFETCH(int, pixels);
        std::vector<float> v = noisySine(n, 7);
        v[size_t(n / 3)] = 50.f;   // a spike must survive the reduction
        v[size_t(n / 2)] = -50.f;
        SeriesReducer r(v);
        const QList<QPointF> pts = r.reduce(0, n - 1, pixels);
        QVERIFY(pts.size() <= 2 * pixels);
        QVERIFY(pts.size() >= pixels / 2);
        bool spike = false, dip = false;
        double prevX = -1;
        for (const QPointF &p : pts) {
            QVERIFY(p.x() > prevX); // strictly increasing frames
            prevX = p.x();
            QCOMPARE(p.y(), double(v[size_t(p.x())]));
            spike |= p.y() == 50.0;
            dip |= p.y() == -50.0;
        }
        QVERIFY(spike);
        QVERIFY(dip);
        QCOMPARE(pts.first().x(), 0.0);
    }

    void pyramidEqualsBruteForce()
    {
        QRandomGenerator rng(42);
        for (int trial = 0; trial < 300; ++trial) {
            const int n = 1 + int(rng.bounded(20000));
            std::vector<float> v = noisySine(n, quint32(trial));
            if (trial % 3 == 0) // plateaus exercise the tie rule
                for (float &x : v)
                    x = std::round(x * 4.f) / 4.f;
            SeriesReducer r(v);
            const double a = rng.bounded(double(n));
            const double b = a + rng.bounded(double(n));
            const int px = 2 + int(rng.bounded(2000));
            QCOMPARE(r.reduce(a, b, px), r.reduceBruteForce(a, b, px));
        }
    }

    void rangeMinMaxMatchesScan()
    {
        SeriesReducer r(noisySine(5000, 3));
        QRandomGenerator rng(5);
        for (int t = 0; t < 2000; ++t) {
            const int b = int(rng.bounded(4999));
            const int e = b + 1 + int(rng.bounded(5000 - b));
            int lo, hi;
            r.rangeMinMax(b, e, lo, hi);
            const auto first = r.values().begin() + b, last = r.values().begin() + e;
            QCOMPARE(lo, int(std::min_element(first, last) - r.values().begin()));
            QCOMPARE(hi, int(std::max_element(first, last) - r.values().begin()));
        }
    }

    void oneHourTakeIsFast()
    {
        SeriesReducer r(noisySine(432000, 9));
        QList<QPointF> out;
        r.reduce(0, 431999, 1600, out); // warm up
        QElapsedTimer t;
        t.start();
        const int runs = 50;
        for (int i = 0; i < runs; ++i)
            r.reduce(i * 100.0, 431999 - i * 100.0, 1600, out);
        const double ms = t.nsecsElapsed() / 1e6 / runs;
        qInfo("reduce 432k frames to 1600 px: %.3f ms", ms);
        QVERIFY(out.size() <= 3200);
        QVERIFY2(ms < 5.0, qPrintable(QString::number(ms))); // generous bound for shared CI cores
    }
};

QTEST_GUILESS_MAIN(TestSeriesReducer)
#include "tst_seriesreducer.moc"
