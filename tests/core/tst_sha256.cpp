// SPDX-License-Identifier: GPL-3.0-or-later
// Sha256 (core/io/sha256.h) must give exactly QCryptographicHash's SHA-256: projects
// saved before it replaced QCryptographicHash store those digests, and a different
// value would mark every take of them as "changed".
#include "project/projectio.h"
#include "io/sha256.h"
#include "io/takereader.h"

#include <QCryptographicHash>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace mocapcut;

namespace {

QByteArray testBytes(int n)
{
    QByteArray data(n, Qt::Uninitialized);
    quint32 x = 2463534242u;
    for (int i = 0; i < n; ++i) {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        data[i] = static_cast<char>(x);
    }
    return data;
}

QByteArray qtHex(const QByteArray &data)
{
    return QCryptographicHash::hash(data, QCryptographicHash::Sha256).toHex();
}

} // namespace

class TestSha256 : public QObject {
    Q_OBJECT
private slots:
    void knownVectors_data()
    {
        QTest::addColumn<QByteArray>("input");
        QTest::addColumn<QByteArray>("hex");
        // FIPS 180-4 examples.
        QTest::newRow("empty") << QByteArray() << QByteArray("e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
        QTest::newRow("abc") << QByteArray("abc") << QByteArray("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
        QTest::newRow("two blocks") << QByteArray("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")
                                    << QByteArray("248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    }
    void knownVectors()
    {
        QFETCH(QByteArray, input);
        QFETCH(QByteArray, hex);
        Sha256 h;
        h.addData(input);
        QCOMPARE(h.resultHex(), hex);
    }

    /** Every length around the block and padding boundaries, fed in uneven pieces. */
    void matchesQt()
    {
        const QByteArray data = testBytes(4200);
        for (int n = 0; n <= 1100; ++n) {
            Sha256 h;
            int pos = 0;
            int step = 1 + n % 13;
            while (pos < n) {
                const int k = std::min(step, n - pos);
                h.addData(data.constData() + pos, k);
                pos += k;
                step = step * 2 + 1;
            }
            QCOMPARE(h.resultHex(), qtHex(data.left(n)));
        }
        Sha256 whole;
        whole.addData(data);
        QCOMPARE(whole.resultHex(), qtHex(data));
    }

    /** The hash the BVH reader computes from the bytes it parses is the file's hash. */
    void readerHashIsFileHash()
    {
        const QString path = QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/13_29.bvh");
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray expected = qtHex(f.readAll());
        QCOMPARE(Sha256::hashFile(path), expected);
        QCOMPARE(sha256OfFile(path), expected);
        Take take;
        LoadError error;
        QByteArray fromReader;
        QVERIFY2(readTake(path, take, error, {}, {}, &fromReader), qPrintable(error.toString()));
        QCOMPARE(fromReader, expected);
        QVERIFY(take.motion.frameCount() > 0);
    }

    void missingFile()
    {
        QString error;
        QVERIFY(Sha256::hashFile(QStringLiteral("/nonexistent/take.bvh"), &error).isEmpty());
        QVERIFY(!error.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestSha256)
#include "tst_sha256.moc"
