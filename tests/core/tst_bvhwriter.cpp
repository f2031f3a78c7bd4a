// SPDX-License-Identifier: GPL-3.0-or-later
#include "bvhsamples.h"
#include "io/bvhwriter.h"
#include "io/takereader.h"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

#include <cstring>

using namespace mocapcut;

namespace {

QString dataPath(const QString &relative)
{
    return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/") + relative;
}

Take readOrFail(const QString &path)
{
    Take take;
    LoadError error;
    if (!BvhReader::readFile(path, take, error))
        qWarning("cannot read %s: %s", qPrintable(path), qPrintable(error.toString()));
    return take;
}

QByteArray writeToBytes(const Skeleton &s, const Motion &m, int first, int last, QString *error = nullptr)
{
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    if (!BvhWriter::write(buffer, s, m, first, last, error))
        return {};
    return buffer.data();
}

bool readBytes(const QByteArray &bytes, Take &take)
{
    LoadError error;
    const bool ok = BvhReader::readData(bytes, QStringLiteral("written.bvh"), take, error);
    if (!ok)
        qWarning("written file does not read back: %s", qPrintable(error.toString()));
    return ok;
}

void compareJointsExactly(const Skeleton &a, const Skeleton &b)
{
    QCOMPARE(a.jointCount(), b.jointCount());
    for (int i = 0; i < a.jointCount(); ++i) {
        QCOMPARE(b.joint(i).name, a.joint(i).name);
        QCOMPARE(b.joint(i).parent, a.joint(i).parent);
        QCOMPARE(b.joint(i).isEndSite, a.joint(i).isEndSite);
        QCOMPARE(b.joint(i).endSiteNamed, a.joint(i).endSiteNamed);
        QCOMPARE(b.joint(i).offset, a.joint(i).offset); // exact, not within a tolerance
        QVERIFY(b.joint(i).channels == a.joint(i).channels);
    }
}

} // namespace

class TestBvhWriter : public QObject {
    Q_OBJECT
private slots:
    void roundTrip_data()
    {
        QTest::addColumn<QString>("file");
        const QStringList dirs = {QStringLiteral("bvh"), QStringLiteral("cmu/bvh")};
        for (const QString &d : dirs) {
            const QStringList files = QDir(dataPath(d)).entryList({QStringLiteral("*.bvh")}, QDir::Files, QDir::Name);
            for (const QString &f : files)
                QTest::newRow(qPrintable(f)) << dataPath(d + QLatin1Char('/') + f);
        }
    }

    void roundTrip()
    {
        QFETCH(QString, file);
        const Take original = readOrFail(file);
        QVERIFY(original.skeleton.jointCount() > 0);
        QString error;
        const QByteArray written = writeToBytes(original.skeleton, original.motion, 0,
                                                original.motion.frameCount() - 1, &error);
        QVERIFY2(!written.isEmpty(), qPrintable(error));
        Take again;
        QVERIFY(readBytes(written, again));
        QVERIFY(again.skeleton == original.skeleton);
        compareJointsExactly(original.skeleton, again.skeleton);
        QVERIFY(again.motion == original.motion); // every float bit-exact, frame time exact
        QCOMPARE(again.motion.frameTime(), original.motion.frameTime());
        QVERIFY(again.warnings.isEmpty());
        QCOMPARE(again.upAxis, original.upAxis);

        // The text itself: tabs for indentation, the right counts, LF endings.
        QVERIFY(written.startsWith("HIERARCHY\nROOT "));
        QVERIFY(written.contains("\n{\n\tOFFSET "));
        QVERIFY(written.contains("\n\tJOINT ") || original.skeleton.jointCount() == 1);
        QVERIFY(!written.contains('\r'));
        QVERIFY(written.contains("\nMOTION\nFrames: " + QByteArray::number(original.motion.frameCount()) + "\nFrame Time: "));
        QVERIFY(written.endsWith('\n'));
        const qsizetype rows = written.mid(written.indexOf("Frame Time:")).count('\n') - 1;
        QCOMPARE(rows, qsizetype(original.motion.frameCount()));

        // Writing what was read from our own output gives the same bytes.
        QCOMPARE(writeToBytes(again.skeleton, again.motion, 0, again.motion.frameCount() - 1), written);
    }

    void mixedLayoutsRoundTrip()
    {
        Take original;
        LoadError loadError;
        QVERIFY(BvhReader::readData(bvhsamples::mixedLayouts(), QStringLiteral("mixed.bvh"), original, loadError));
        const QByteArray written = writeToBytes(original.skeleton, original.motion, 0, 1);
        QVERIFY(written.contains("\nROOT Prop\n"));
        QVERIFY(written.contains("\t\tJOINT Bone.001\n"));
        QVERIFY(written.contains("\t\t\tEnd Site Bone.001_tip\n"));
        QVERIFY(written.contains("\t\t\tEnd Site\n"));
        QVERIFY(written.contains("\tJOINT Bip01 L UpperArm\n"));
        QVERIFY(written.contains("\t\tCHANNELS 3 Xposition Yrotation Zposition\n"));
        QVERIFY(written.contains("\t\t\tCHANNELS 0\n"));
        QVERIFY(written.contains("\tOFFSET 5 0 -25\n"));
        Take again;
        QVERIFY(readBytes(written, again));
        compareJointsExactly(original.skeleton, again.skeleton);
        QVERIFY(again.motion == original.motion);
    }

    void frameRange_data()
    {
        QTest::addColumn<int>("first");
        QTest::addColumn<int>("last");
        QTest::newRow("middle") << 100 << 199;
        QTest::newRow("first frame only") << 0 << 0;
        QTest::newRow("last frame only") << 4644 << 4644;
        QTest::newRow("all") << 0 << 4644;
    }

    void frameRange()
    {
        QFETCH(int, first);
        QFETCH(int, last);
        static const Take take = readOrFail(dataPath(QStringLiteral("cmu/bvh/14_20.bvh")));
        QCOMPARE(take.motion.frameCount(), 4645);
        const QByteArray written = writeToBytes(take.skeleton, take.motion, first, last);
        QVERIFY(written.contains("\nFrames: " + QByteArray::number(last - first + 1) + "\n"));
        Take clip;
        QVERIFY(readBytes(written, clip));
        QVERIFY(clip.skeleton == take.skeleton);
        QCOMPARE(clip.motion.frameCount(), last - first + 1);
        QVERIFY(clip.motion == take.motion.slice(first, last));
        QCOMPARE(clip.motion.value(0, 5), take.motion.value(first, 5));
    }

    void writeFileIsAtomic()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const Take take = readOrFail(dataPath(QStringLiteral("bvh/rotation_first_root__pybvh.bvh")));
        const QString path = dir.filePath(QStringLiteral("clip.bvh"));
        QString error;
        QVERIFY2(BvhWriter::writeFile(path, take.skeleton, take.motion, 1, 2, &error), qPrintable(error));
        const Take clip = readOrFail(path);
        QVERIFY(clip.motion == take.motion.slice(1, 2));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray before = f.readAll();
        f.close();

        // A failing write leaves the existing file as it was.
        QVERIFY(!BvhWriter::writeFile(path, take.skeleton, take.motion, 2, 9, &error));
        QVERIFY(error.contains(QStringLiteral("outside")));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
        f.close();
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("clip.bvh")});

        QVERIFY(!BvhWriter::writeFile(dir.filePath(QStringLiteral("no/such/dir/x.bvh")), take.skeleton, take.motion, &error));
        QVERIFY(!error.isEmpty());
    }

    void rejectsWhatCannotBeWritten()
    {
        const Take take = readOrFail(dataPath(QStringLiteral("bvh/rotation_first_root__pybvh.bvh")));
        QString error;
        QBuffer buffer;
        buffer.open(QIODevice::WriteOnly);
        QVERIFY(!BvhWriter::write(buffer, take.skeleton, take.motion, -1, 2, &error));
        QVERIFY(!BvhWriter::write(buffer, take.skeleton, take.motion, 3, 1, &error));
        QVERIFY(!BvhWriter::write(buffer, take.skeleton, take.motion, 0, 4, &error));
        QVERIFY(error.contains(QStringLiteral("4 frames")));
        QVERIFY(!BvhWriter::write(buffer, take.skeleton, Motion(2, 3, 0.1), 0, 1, &error));
        QVERIFY(error.contains(QStringLiteral("3 channels")));
        QVERIFY(!BvhWriter::write(buffer, Skeleton(), Motion(), 0, -1, &error));
        Motion noTime = take.motion;
        noTime.setFrameTime(0);
        QVERIFY(!BvhWriter::write(buffer, take.skeleton, noTime, &error));
        std::vector<Joint> joints = take.skeleton.joints();
        joints[1].name = QStringLiteral("bad\nname");
        QVERIFY(!BvhWriter::write(buffer, Skeleton(joints), take.motion, &error));
        QVERIFY(error.contains(QStringLiteral("name")));
        QCOMPARE(buffer.size(), qint64(0)); // nothing written when the input is refused

        // An empty clip is valid BVH.
        QVERIFY(BvhWriter::write(buffer, take.skeleton, take.motion, 2, 1, &error));
        QVERIFY(buffer.data().endsWith("Frames: 0\nFrame Time: 0.04\n"));
    }

    void columnsFollowTheWrittenHierarchy()
    {
        // Joints stored as root, A, B, A1 (A1 child of A): BVH lists them root, A, A1, B,
        // so the columns of B and A1 must swap in the written rows.
        std::vector<Joint> joints(5);
        joints[0].name = QStringLiteral("root");
        joints[0].channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
        joints[1].name = QStringLiteral("A");
        joints[1].parent = 0;
        joints[1].offset = {1, 0, 0};
        joints[1].channels = {Channel::Zrotation};
        joints[2].name = QStringLiteral("B");
        joints[2].parent = 0;
        joints[2].offset = {-1, 0, 0};
        joints[2].channels = {Channel::Xrotation};
        joints[3].name = QStringLiteral("A1");
        joints[3].parent = 1;
        joints[3].offset = {0, 1, 0};
        joints[3].channels = {Channel::Yrotation};
        joints[4].name = QStringLiteral("A1_End");
        joints[4].parent = 3;
        joints[4].isEndSite = true;
        joints[4].offset = {0, 0.5, 0};
        const Skeleton skeleton(joints);
        Motion motion(2, 6, 1.0 / 30);
        for (int f = 0; f < 2; ++f)
            for (int c = 0; c < 6; ++c)
                motion.row(f)[c] = float(f * 10 + c);
        const QByteArray written = writeToBytes(skeleton, motion, 0, 1);
        Take back;
        QVERIFY(readBytes(written, back));
        QCOMPARE(back.skeleton.joint(2).name, QStringLiteral("A1"));
        QCOMPARE(back.skeleton.joint(4).name, QStringLiteral("B"));
        for (const QString &name : {QStringLiteral("root"), QStringLiteral("A"), QStringLiteral("B"), QStringLiteral("A1")}) {
            const Joint &was = skeleton.joint(skeleton.indexOf(name));
            const Joint &now = back.skeleton.joint(back.skeleton.indexOf(name));
            QVERIFY(now.channels == was.channels);
            QCOMPARE(now.offset, was.offset);
            for (int f = 0; f < 2; ++f)
                for (size_t c = 0; c < was.channels.size(); ++c)
                    QCOMPARE(back.motion.value(f, now.firstChannel + int(c)), motion.value(f, was.firstChannel + int(c)));
        }
    }

    void everyFloatRoundTrips()
    {
        // Random bit patterns: normal, denormal, huge and tiny values, negative zero.
        const Take take = readOrFail(dataPath(QStringLiteral("bvh/full_precision_frame_time__pybvh.bvh")));
        const int frames = 20000;
        Motion motion(frames, take.skeleton.channelCount(), take.motion.frameTime());
        QRandomGenerator rng(12345);
        for (float &v : motion.data()) {
            do {
                const quint32 bits = rng.generate();
                std::memcpy(&v, &bits, sizeof v);
            } while (!std::isfinite(v));
        }
        motion.row(0)[0] = -0.0f;
        motion.row(0)[1] = std::numeric_limits<float>::denorm_min();
        motion.row(0)[2] = std::numeric_limits<float>::max();
        motion.row(0)[3] = std::numeric_limits<float>::lowest();
        motion.row(0)[4] = std::numeric_limits<float>::min();
        const QByteArray written = writeToBytes(take.skeleton, motion, 0, frames - 1);
        Take back;
        QVERIFY(readBytes(written, back));
        QCOMPARE(back.motion.frameCount(), frames);
        QCOMPARE(back.motion.frameTime(), 0.0417083750417);
        QVERIFY(std::memcmp(back.motion.data().data(), motion.data().data(), motion.data().size() * sizeof(float)) == 0);
    }
};

QTEST_GUILESS_MAIN(TestBvhWriter)
#include "tst_bvhwriter.moc"
