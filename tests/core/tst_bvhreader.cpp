// SPDX-License-Identifier: GPL-3.0-or-later
#include "bvhsamples.h"
#include "filebytes.h"
#include "io/takereader.h"
#include "timelimits.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QProcess>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <charconv>
#include <clocale>
#include <cstring>
#include <cstdlib>

using namespace mocapcut;

namespace {

QString dataPath(const QString &relative)
{
    return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/") + relative;
}

/** A sample under tests/data that the tests below cannot do without. */
QByteArray sampleBytes(const QString &relative)
{
    const QString path = dataPath(relative);
    if (!QFileInfo(path).isReadable())
        qFatal("cannot read %s", qPrintable(path));
    return testing::fileBytes(path);
}

bool load(const QByteArray &bytes, Take &take, LoadError &error, const ReadLimits &limits = {})
{
    return BvhReader::readData(bytes, QStringLiteral("variant.bvh"), take, error, {}, limits);
}

Take mustLoad(const QByteArray &bytes, const ReadLimits &limits = {})
{
    Take take;
    LoadError error;
    if (!load(bytes, take, error, limits))
        qWarning("unexpected load error: %s", qPrintable(error.toString()));
    return take;
}

QByteArray lfOnly(QByteArray text)
{
    return text.replace("\r\n", "\n");
}

/** The walk file repeated `copies` times in MOTION (LF endings), with Frames: set right. */
QByteArray repeatedTake(const QByteArray &base, int copies, int *framesOut = nullptr, QByteArray *rowsOut = nullptr)
{
    const QByteArray text = lfOnly(base);
    const qsizetype timeLine = text.indexOf("Frame Time:");
    const qsizetype rowsStart = text.indexOf('\n', timeLine) + 1;
    QByteArray rows = text.mid(rowsStart);
    if (!rows.endsWith('\n'))
        rows += '\n';
    const int framesPerCopy = int(rows.count('\n'));
    const QByteArray header = QString::fromLatin1(text.left(rowsStart))
                                  .replace(QRegularExpression(QStringLiteral("Frames:\\s*\\d+")),
                                           QStringLiteral("Frames: %1").arg(framesPerCopy * copies))
                                  .toLatin1();
    QByteArray out = header;
    out.reserve(header.size() + rows.size() * copies);
    for (int i = 0; i < copies; ++i)
        out += rows;
    if (framesOut)
        *framesOut = framesPerCopy * copies;
    if (rowsOut)
        *rowsOut = rows;
    return out;
}

int lineOfOffset(const QByteArray &lfText, qsizetype offset)
{
    return int(lfText.left(offset).count('\n')) + 1;
}

} // namespace

class TestBvhReader : public QObject {
    Q_OBJECT
private slots:
    void goodFiles_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("joints");    // ROOT + JOINT
        QTest::addColumn<int>("endSites");
        QTest::addColumn<int>("channels");
        QTest::addColumn<int>("frames");
        QTest::addColumn<QByteArray>("frameTime");
        QTest::addColumn<QString>("rootName");
        QTest::addColumn<float>("firstValue"); // row 0, column 0
        QTest::addColumn<float>("lastValue");  // last row, last column
        QTest::addColumn<bool>("zUp");
        // Numbers counted from the files (ROOT/JOINT and End Site keywords, CHANNELS sums,
        // non-empty rows after "Frame Time:"), not from this reader.
        QTest::newRow("biovision") << "bvh/biovision_spec_example__bvhio.bvh" << 18 << 5 << 57 << 2 << QByteArray("0.033333") << "Hips" << 8.03f << 0.0f << false;
        QTest::newRow("cgspeed 01_01") << "bvh/cgspeed_cmu_01_01__assimp.bvh" << 31 << 7 << 96 << 2752 << QByteArray(".0083333") << "Hips" << 9.3722f << -0.9244f << false;
        QTest::newRow("cgspeed 12_01") << "bvh/cgspeed_cmu_12_01_walk__pybvh.bvh" << 31 << 7 << 96 << 524 << QByteArray(".0083333") << "Hips" << 0.0265f << 9.5953f << false;
        QTest::newRow("full precision") << "bvh/full_precision_frame_time__pybvh.bvh" << 2 << 1 << 9 << 3 << QByteArray("0.0417083750417") << "Hips" << 0.0f << 8.0f << false;
        QTest::newRow("mixamo") << "bvh/mixamo_style__bvh-python_test_freebvh.bvh" << 55 << 15 << 168 << 69 << QByteArray("0.0333333") << "mixamorig:Hips" << -0.2399f << -3.8636f << false;
        QTest::newRow("rotation first") << "bvh/rotation_first_root__pybvh.bvh" << 4 << 2 << 15 << 4 << QByteArray("0.04") << "Hips" << 5.0f << 10.5f << false;
        QTest::newRow("sfu") << "bvh/sfu_0005_Walking001__bvhtodeepmimic.bvh" << 25 << 5 << 78 << 270 << QByteArray("0.008333") << "Hips" << 5.1427f << 0.0f << false;
        QTest::newRow("single frame z-up") << "bvh/single_frame__pybvh_standard_skeleton.bvh" << 24 << 5 << 75 << 1 << QByteArray("0.008333") << "Hips" << 0.0f << 0.0f << true;
        QTest::newRow("pirouette") << "bvh/threejs_pirouette_first3frames.bvh" << 20 << 5 << 60 << 3 << QByteArray("0.00833333") << "hip" << 0.0f << -25.0968953807105f << false;
        QTest::newRow("xia") << "bvh/xia_style_neutral_01_000__deep-motion-editing.bvh" << 31 << 7 << 96 << 327 << QByteArray("0.008333") << "Hips" << 27.27681f << 0.0f << false;
        QTest::newRow("13_29") << "cmu/bvh/13_29.bvh" << 31 << 7 << 96 << 4593 << QByteArray(".0083333") << "Hips" << -0.0035f << 2.6414f << false;
        QTest::newRow("13_30") << "cmu/bvh/13_30.bvh" << 31 << 7 << 96 << 2466 << QByteArray(".0083333") << "Hips" << 0.1899f << -2.2752f << false;
        QTest::newRow("13_31") << "cmu/bvh/13_31.bvh" << 31 << 7 << 96 << 3018 << QByteArray(".0083333") << "Hips" << -1.3065f << -3.0252f << false;
        QTest::newRow("14_14") << "cmu/bvh/14_14.bvh" << 31 << 7 << 96 << 4654 << QByteArray(".0083333") << "Hips" << -1.9935f << -0.7946f << false;
        QTest::newRow("14_20") << "cmu/bvh/14_20.bvh" << 31 << 7 << 96 << 4645 << QByteArray(".0083333") << "Hips" << -0.912f << -0.7318f << false;
    }

    void goodFiles()
    {
        QFETCH(QString, file);
        QFETCH(int, joints);
        QFETCH(int, endSites);
        QFETCH(int, channels);
        QFETCH(int, frames);
        QFETCH(QByteArray, frameTime);
        QFETCH(QString, rootName);
        QFETCH(float, firstValue);
        QFETCH(float, lastValue);
        QFETCH(bool, zUp);

        Take take;
        LoadError error;
        const bool ok = BvhReader::readFile(dataPath(file), take, error);
        QVERIFY2(ok, qPrintable(error.toString()));
        QVERIFY(!error.isError());
        const Skeleton &s = take.skeleton;
        QCOMPARE(s.animatedJointCount(), joints);
        QCOMPARE(s.jointCount() - s.animatedJointCount(), endSites);
        QCOMPARE(s.channelCount(), channels);
        QCOMPARE(take.motion.channelCount(), channels);
        QCOMPARE(take.motion.frameCount(), frames);
        QCOMPARE(take.motion.data().size(), size_t(frames) * size_t(channels));
        QCOMPARE(take.motion.frameTime(), frameTime.toDouble());
        QCOMPARE(s.joint(0).name, rootName);
        QCOMPARE(s.joint(0).parent, -1);
        QCOMPARE(take.motion.value(0, 0), firstValue);
        QCOMPARE(take.motion.value(frames - 1, channels - 1), lastValue);
        QCOMPARE(take.upAxis, zUp ? UpAxis::Z : UpAxis::Y);
        QCOMPARE(take.formatName, QStringLiteral("BVH"));
        QVERIFY(QFileInfo(take.sourcePath).isAbsolute());
        QCOMPARE(QFileInfo(take.sourcePath).canonicalFilePath(), QFileInfo(dataPath(file)).canonicalFilePath());
        QVERIFY2(take.warnings.isEmpty(), qPrintable(take.warnings.join(QLatin1Char('\n'))));
        for (int i = 0; i < s.jointCount(); ++i) {
            const Joint &j = s.joint(i);
            QVERIFY(j.parent < i);
            QVERIFY(i == 0 || j.parent >= 0);
            if (j.isEndSite) {
                QVERIFY(j.channels.empty());
                QVERIFY(!j.endSiteNamed);
                QCOMPARE(j.name, s.joint(j.parent).name + QStringLiteral("_End"));
            }
        }
        for (float v : take.motion.data())
            QVERIFY(std::isfinite(v));
    }

    void brokenFiles_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("line");
        QTest::addColumn<int>("column");
        QTest::addColumn<QString>("message");
        // Positions computed independently by tests/data/broken/generate.py (see README.md there).
        QTest::newRow("empty.bvh") << "empty.bvh" << 1 << 1 << QStringLiteral("the file is empty");
        QTest::newRow("whitespace_only.bvh") << "whitespace_only.bvh" << 4 << 1 << QStringLiteral("contains only whitespace");
        QTest::newRow("binary_garbage.bvh") << "binary_garbage.bvh" << 1 << 1 << QStringLiteral("expected HIERARCHY");
        QTest::newRow("utf16.bvh") << "utf16.bvh" << 1 << 1 << QStringLiteral("UTF-16");
        QTest::newRow("missing_hierarchy.bvh") << "missing_hierarchy.bvh" << 1 << 1 << QStringLiteral("expected HIERARCHY");
        QTest::newRow("no_root.bvh") << "no_root.bvh" << 2 << 1 << QStringLiteral("has no ROOT");
        QTest::newRow("missing_motion.bvh") << "missing_motion.bvh" << 16 << 1 << QStringLiteral("expected ROOT or MOTION, found end of file");
        QTest::newRow("truncated_hierarchy.bvh") << "truncated_hierarchy.bvh" << 10 << 1 << QStringLiteral("ends inside joint 'Head' opened at line 6");
        QTest::newRow("truncated_in_offset.bvh") << "truncated_in_offset.bvh" << 8 << 18 << QStringLiteral("ends inside the OFFSET of joint 'Head'");
        QTest::newRow("truncated_motion_row.bvh") << "truncated_motion_row.bvh" << 21 << 17 << QStringLiteral("ends in the middle of frame 2 (4 of 9 values)");
        QTest::newRow("truncated_after_frames.bvh") << "truncated_after_frames.bvh" << 18 << 1 << QStringLiteral("expected 'Frame Time:' after the frame count, found end of file");
        QTest::newRow("frames_without_rows.bvh") << "frames_without_rows.bvh" << 19 << 1 << QStringLiteral("no motion rows follow");
        QTest::newRow("extra_closing_brace.bvh") << "extra_closing_brace.bvh" << 16 << 1 << QStringLiteral("unexpected '}' outside of any joint");
        QTest::newRow("missing_closing_brace.bvh") << "missing_closing_brace.bvh" << 15 << 1 << QStringLiteral("expected '}' to close joint 'Hips' opened at line 2, found 'MOTION'");
        QTest::newRow("too_few_values.bvh") << "too_few_values.bvh" << 20 << 33 << QStringLiteral("frame 1 has 8 values, expected 9");
        QTest::newRow("too_many_values.bvh") << "too_many_values.bvh" << 19 << 38 << QStringLiteral("frame 0 has more than the 9 values");
        QTest::newRow("letter_in_value.bvh") << "letter_in_value.bvh" << 21 << 18 << QStringLiteral("expected a number in frame 2, found 'abc'");
        QTest::newRow("number_with_suffix.bvh") << "number_with_suffix.bvh" << 21 << 18 << QStringLiteral("found '4.0f'");
        QTest::newRow("decimal_comma.bvh") << "decimal_comma.bvh" << 20 << 5 << QStringLiteral("not a comma");
        QTest::newRow("nan_value.bvh") << "nan_value.bvh" << 20 << 5 << QStringLiteral("contains 'nan', which is not a finite number");
        QTest::newRow("inf_value.bvh") << "inf_value.bvh" << 21 << 10 << QStringLiteral("contains '-inf', which is not a finite number");
        QTest::newRow("value_out_of_range.bvh") << "value_out_of_range.bvh" << 21 << 10 << QStringLiteral("'1e39' in frame 2 is out of range");
        QTest::newRow("nan_offset.bvh") << "nan_offset.bvh" << 8 << 14 << QStringLiteral("OFFSET of joint 'Head' is not a finite number");
        QTest::newRow("offset_letters.bvh") << "offset_letters.bvh" << 8 << 14 << QStringLiteral("OFFSET of joint 'Head' needs 3 numbers; found 'twelve'");
        QTest::newRow("frames_absurd.bvh") << "frames_absurd.bvh" << 17 << 9 << QStringLiteral("Frames: 99999999999 is more than the 50000000 frames");
        QTest::newRow("frames_overflow.bvh") << "frames_overflow.bvh" << 17 << 9 << QStringLiteral("is more than the 50000000 frames");
        QTest::newRow("frames_negative.bvh") << "frames_negative.bvh" << 17 << 9 << QStringLiteral("cannot be negative");
        QTest::newRow("frames_not_a_number.bvh") << "frames_not_a_number.bvh" << 17 << 9 << QStringLiteral("expected the number of frames after 'Frames:', found 'many'");
        QTest::newRow("missing_frames_line.bvh") << "missing_frames_line.bvh" << 17 << 1 << QStringLiteral("expected 'Frames:' after MOTION, found 'Frame'");
        QTest::newRow("frame_time_zero.bvh") << "frame_time_zero.bvh" << 18 << 13 << QStringLiteral("frame time must be positive");
        QTest::newRow("frame_time_negative.bvh") << "frame_time_negative.bvh" << 18 << 13 << QStringLiteral("frame time must be positive, found '-0.0333333'");
        QTest::newRow("frame_time_nan.bvh") << "frame_time_nan.bvh" << 18 << 13 << QStringLiteral("frame time must be a finite number");
        QTest::newRow("text_after_frame_time.bvh") << "text_after_frame_time.bvh" << 18 << 23 << QStringLiteral("unexpected 'fps' after the frame time");
        QTest::newRow("channels_count_mismatch.bvh") << "channels_count_mismatch.bvh" << 5 << 11 << QStringLiteral("CHANNELS declares 6 channels but the line lists 3");
        QTest::newRow("channels_count_extra_names.bvh") << "channels_count_extra_names.bvh" << 9 << 12 << QStringLiteral("CHANNELS declares 2 channels but the line lists more");
        QTest::newRow("channels_count_out_of_range.bvh") << "channels_count_out_of_range.bvh" << 9 << 12 << QStringLiteral("CHANNELS 7 is out of range");
        QTest::newRow("channels_count_not_a_number.bvh") << "channels_count_not_a_number.bvh" << 9 << 12 << QStringLiteral("expected the number of channels after CHANNELS, found 'three'");
        QTest::newRow("unknown_channel.bvh") << "unknown_channel.bvh" << 9 << 24 << QStringLiteral("unknown channel 'Wrotation'");
        QTest::newRow("duplicate_channel.bvh") << "duplicate_channel.bvh" << 9 << 24 << QStringLiteral("channel 'Zrotation' appears twice in joint 'Head'");
        QTest::newRow("endsite_with_channels.bvh") << "endsite_with_channels.bvh" << 13 << 4 << QStringLiteral("an End Site cannot have CHANNELS");
        QTest::newRow("endsite_with_joint.bvh") << "endsite_with_joint.bvh" << 13 << 4 << QStringLiteral("an End Site cannot have child joints");
        QTest::newRow("missing_offset.bvh") << "missing_offset.bvh" << 13 << 2 << QStringLiteral("joint 'Head' has no OFFSET");
        QTest::newRow("duplicate_offset.bvh") << "duplicate_offset.bvh" << 9 << 3 << QStringLiteral("joint 'Head' has a second OFFSET");
        QTest::newRow("missing_joint_name.bvh") << "missing_joint_name.bvh" << 6 << 7 << QStringLiteral("expected a joint name after JOINT");
        QTest::newRow("missing_open_brace.bvh") << "missing_open_brace.bvh" << 7 << 3 << QStringLiteral("expected '{' after 'Head', found 'OFFSET'");
        QTest::newRow("unexpected_keyword.bvh") << "unexpected_keyword.bvh" << 8 << 3 << QStringLiteral("unexpected 'ROTATION' in joint 'Head'");
        QTest::newRow("end_without_site.bvh") << "end_without_site.bvh" << 10 << 7 << QStringLiteral("expected 'Site' after 'End', found 'Sight'");
        QTest::newRow("nul_in_motion.bvh") << "nul_in_motion.bvh" << 21 << 14 << QStringLiteral("expected a number in frame 2, found '\\x00");
        QTest::newRow("deep_nesting.bvh") << "deep_nesting.bvh" << 516 << 1 << QStringLiteral("nested more than 256 levels deep");
        QTest::newRow("too_many_joints.bvh") << "too_many_joints.bvh" << 4098 << 2 << QStringLiteral("more than 1024 joints");
    }

    /** A file cut off inside a value ("-" of "-12.5", as `head -c` leaves it) says it is truncated. */
    void aValueCutOffAtTheEndSaysTruncated()
    {
        QFile source(dataPath(QStringLiteral("broken/truncated_motion_row.bvh")));
        QVERIFY(source.open(QIODevice::ReadOnly));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("cut.bvh"));
        QFile cut(path);
        QVERIFY(cut.open(QIODevice::WriteOnly));
        cut.write(source.readAll() + " -");
        cut.close();
        Take take;
        LoadError error;
        QVERIFY(!BvhReader::readFile(path, take, error));
        QVERIFY2(error.message.contains(QStringLiteral("the file ends in the middle of a value of frame 2 ('-'); it is truncated")),
                 qPrintable(error.message));
        QCOMPARE(error.line, 21);
        // The same bad value with more text after it is a wrong value, not a cut-off file.
        QVERIFY(cut.open(QIODevice::WriteOnly | QIODevice::Append));
        cut.write(" 5.0\n");
        cut.close();
        QVERIFY(!BvhReader::readFile(path, take, error));
        QVERIFY2(error.message.contains(QStringLiteral("expected a number in frame 2, found '-'")), qPrintable(error.message));
    }

    void brokenFiles()
    {
        QFETCH(QString, file);
        QFETCH(int, line);
        QFETCH(int, column);
        QFETCH(QString, message);
        const QString path = dataPath(QStringLiteral("broken/") + file);
        QVERIFY(QFileInfo::exists(path));
        Take take;
        take.formatName = QStringLiteral("untouched");
        LoadError error;
        QVERIFY(!BvhReader::readFile(path, take, error));
        QVERIFY(error.isError());
        QVERIFY(!error.cancelled);
        QCOMPARE(error.line, line);
        QCOMPARE(error.column, column);
        const QString text = error.toString();
        QVERIFY2(text.contains(file), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral(":%1:%2: ").arg(line).arg(column)), qPrintable(text));
        QVERIFY2(text.contains(message), qPrintable(text));
        QCOMPARE(take.formatName, QStringLiteral("untouched")); // a failed read leaves the output alone

        // The same bytes through readData report the same place under the display name.
        LoadError dataError;
        QVERIFY(!BvhReader::readData(sampleBytes(QStringLiteral("broken/") + file), QStringLiteral("x.bvh"), take, dataError));
        QCOMPARE(dataError.line, line);
        QCOMPARE(dataError.column, column);
        QCOMPARE(dataError.message, error.message);
        QVERIFY(dataError.toString().startsWith(QStringLiteral("x.bvh:")));
    }

    void everyBrokenFileHasARow()
    {
        const QDir dir(dataPath(QStringLiteral("broken")));
        const QStringList files = dir.entryList({QStringLiteral("*.bvh")}, QDir::Files);
        QVERIFY(files.size() >= 40);
        QFile readme(dir.filePath(QStringLiteral("README.md")));
        QVERIFY(readme.open(QIODevice::ReadOnly));
        const QString table = QString::fromUtf8(readme.readAll());
        QFile self(QStringLiteral(MOCAPCUT_SOURCE_DIR "/tests/core/tst_bvhreader.cpp"));
        QVERIFY(self.open(QIODevice::ReadOnly));
        const QString source = QString::fromUtf8(self.readAll());
        for (const QString &f : files) {
            QVERIFY2(table.contains(QStringLiteral("| ") + f + QStringLiteral(" |")), qPrintable(f));
            QVERIFY2(source.contains(QStringLiteral("QTest::newRow(\"") + f + QLatin1Char('"')), qPrintable(f));
        }
    }

    void deepNestingLoadsWithRaisedLimits()
    {
        // The 10,000-deep file is well formed; with limits raised it must load without
        // recursion (a recursive parser would overflow the stack here).
        ReadLimits limits;
        limits.maxDepth = 20000;
        limits.maxJoints = 20000;
        Take take;
        LoadError error;
        QVERIFY2(BvhReader::readFile(dataPath(QStringLiteral("broken/deep_nesting.bvh")), take, error, {}, limits),
                 qPrintable(error.toString()));
        QCOMPARE(take.skeleton.jointCount(), 10001);
        QCOMPARE(take.skeleton.joint(10000).parent, 9999);
        QVERIFY(take.skeleton.joint(10000).isEndSite);
        QCOMPARE(take.motion.frameCount(), 1);
    }

    void variants_data()
    {
        QTest::addColumn<QByteArray>("text");
        const QByteArray base = sampleBytes(QStringLiteral("bvh/cgspeed_cmu_12_01_walk__pybvh.bvh"));
        const QByteArray lf = lfOnly(base);
        QTest::newRow("LF only") << lf;
        QByteArray cr = lf;
        QTest::newRow("CR only") << cr.replace('\n', '\r');
        QTest::newRow("CRLF") << QByteArray(lf).replace("\n", "\r\n");
        {
            const QList<QByteArray> lines = lf.split('\n');
            static const char *endings[] = {"\r\n", "\n", "\r", "\n", "\r\n", "\r"};
            QByteArray mixed;
            for (int i = 0; i < lines.size(); ++i)
                mixed += lines[i] + (i + 1 < lines.size() ? QByteArray(endings[i % 6]) : QByteArray());
            QTest::newRow("mixed endings") << mixed;
        }
        QTest::newRow("UTF-8 BOM") << QByteArray("\xEF\xBB\xBF") + base;
        QTest::newRow("tabs everywhere") << QByteArray(lf).replace(' ', '\t');
        QTest::newRow("spaces, no tabs") << QByteArray(lf).replace('\t', "    ");
        QTest::newRow("blank lines") << QByteArray(lf).replace("\n", "\n\n \t\n");
        QTest::newRow("trailing blanks") << QByteArray(lf).replace("\n", " \t \n");
        {
            QString s = QString::fromLatin1(lf);
            s.replace(QRegularExpression(QStringLiteral("((?:ROOT|JOINT|End Site)[^\\n]*)\\n\\s*\\{")), QStringLiteral("\\1 {"));
            QTest::newRow("{ on the JOINT line") << s.toLatin1();
        }
        {
            QString s = QString::fromLatin1(lf);
            s.replace(QRegularExpression(QStringLiteral("\\b(HIERARCHY|ROOT|JOINT|OFFSET|CHANNELS|End Site|MOTION|Frames|Frame Time|[XYZ](?:position|rotation))\\b")),
                      QStringLiteral("\\1"));
            QString lower = s;
            for (const char *k : {"HIERARCHY", "ROOT", "JOINT", "OFFSET", "CHANNELS", "End Site", "MOTION", "Frames:", "Frame Time:",
                                  "Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"})
                lower.replace(QLatin1String(k), QString::fromLatin1(k).toLower());
            QTest::newRow("lower-case keywords") << lower.toLatin1();
            QString upper = s;
            for (const char *k : {"End Site", "Frames:", "Frame Time:", "Xposition", "Yposition", "Zposition", "Xrotation",
                                  "Yrotation", "Zrotation"})
                upper.replace(QLatin1String(k), QString::fromLatin1(k).toUpper());
            QTest::newRow("upper-case keywords") << upper.toLatin1();
        }
        {
            QByteArray s = lf;
            while (s.endsWith('\n'))
                s.chop(1);
            QTest::newRow("last row without newline") << s;
            QTest::newRow("last row without newline, CR") << QByteArray(s).replace('\n', '\r');
        }
        QTest::newRow("glued and spaced labels")
            << QByteArray(lf).replace("Frames: 524", "Frames:524").replace("Frame Time: ", "FRAME TIME :\t");
        {
            // Same values written as "+12.5e0" and "-12.5E+00".
            QString s = QString::fromLatin1(lf);
            s.replace(QRegularExpression(QStringLiteral("(?<![\\w.+-])(\\d+\\.\\d+)(?=[ \\t\\n])")), QStringLiteral("+\\1e0"));
            s.replace(QRegularExpression(QStringLiteral("-(\\d+\\.\\d+)(?=[ \\t\\n])")), QStringLiteral("-\\1E+00"));
            QVERIFY(s.contains(QStringLiteral("e0 ")) && s.contains(QStringLiteral("E+00 ")));
            QTest::newRow("plus signs and exponents") << s.toLatin1();
        }
    }

    void variants()
    {
        QFETCH(QByteArray, text);
        static const Take reference = mustLoad(sampleBytes(QStringLiteral("bvh/cgspeed_cmu_12_01_walk__pybvh.bvh")));
        QCOMPARE(reference.motion.frameCount(), 524);
        Take take;
        LoadError error;
        QVERIFY2(load(text, take, error), qPrintable(error.toString()));
        QVERIFY(take.skeleton == reference.skeleton);
        QCOMPARE(take.motion.frameCount(), reference.motion.frameCount());
        QVERIFY(take.motion == reference.motion);
        QVERIFY2(take.warnings.isEmpty(), qPrintable(take.warnings.join(QLatin1Char('\n'))));
    }

    void framesMismatchWarns_data()
    {
        QTest::addColumn<int>("declared");
        QTest::newRow("more declared") << 600;
        QTest::newRow("fewer declared") << 10;
        QTest::newRow("zero declared") << 0;
        QTest::newRow("absurd but allowed") << 40'000'000; // must not allocate 40M rows
    }

    void framesMismatchWarns()
    {
        QFETCH(int, declared);
        QByteArray text = sampleBytes(QStringLiteral("bvh/cgspeed_cmu_12_01_walk__pybvh.bvh"));
        text.replace("Frames: 524", "Frames: " + QByteArray::number(declared));
        QElapsedTimer timer;
        timer.start();
        const Take take = mustLoad(text);
        QVERIFY(timer.elapsed() < mocapcut::testing::timeLimitMs(2000));
        QCOMPARE(take.motion.frameCount(), 524);
        QVERIFY(take.motion.data().capacity() < size_t(2 * 524 * 96) + 8192);
        QCOMPARE(take.warnings.size(), 1);
        QVERIFY2(take.warnings[0].contains(QString::number(declared)), qPrintable(take.warnings[0]));
        QVERIFY2(take.warnings[0].contains(QStringLiteral("524")), qPrintable(take.warnings[0]));
    }

    void namesLayoutsEndSitesAndRoots()
    {
        const QByteArray text = bvhsamples::mixedLayouts();
        Take take;
        LoadError error;
        QVERIFY2(load(text, take, error), qPrintable(error.toString()));
        const Skeleton &s = take.skeleton;
        QCOMPARE(s.jointCount(), 8);
        const QStringList names = {"mixamorig:Hips", "Bip01 L UpperArm", "Bone.001", "Bone.001_tip",
                                   "NoChannels", "NoChannels_End", "Prop", "Prop_End"};
        const std::vector<int> parents = {-1, 0, 1, 2, 1, 4, -1, 6};
        for (int i = 0; i < 8; ++i) {
            QCOMPARE(s.joint(i).name, names[i]);
            QCOMPARE(s.joint(i).parent, parents[size_t(i)]);
        }
        QVERIFY(s.joint(3).isEndSite && s.joint(3).endSiteNamed);
        QVERIFY(s.joint(5).isEndSite && !s.joint(5).endSiteNamed);
        QVERIFY(s.joint(7).isEndSite && !s.joint(7).endSiteNamed);
        QCOMPARE(s.joint(3).offset, Eigen::Vector3d(0, 1.5, 0));
        QCOMPARE(s.joint(6).offset, Eigen::Vector3d(5, 0, -25));
        QCOMPARE(s.joint(1).channels, (std::vector<Channel>{Channel::Xposition, Channel::Yrotation, Channel::Zposition}));
        QCOMPARE(s.joint(4).channels.size(), size_t(0));
        QCOMPARE(s.joint(6).channels, (std::vector<Channel>{Channel::Yrotation, Channel::Xrotation}));
        QCOMPARE(s.joint(1).firstChannel, 6);
        QCOMPARE(s.joint(2).firstChannel, 9);
        QCOMPARE(s.joint(6).firstChannel, 10);
        QCOMPARE(s.channelCount(), 12);
        QCOMPARE(take.motion.frameCount(), 2);
        QCOMPARE(take.motion.value(0, 11), 12.0f);
        QCOMPARE(take.motion.value(1, 9), -10.0f);
        QCOMPARE(take.motion.frameTime(), 0.5);
    }

    void rotationOrdersPerJoint()
    {
        Take take = mustLoad(sampleBytes(QStringLiteral("bvh/rotation_first_root__pybvh.bvh")));
        using C = Channel;
        QCOMPARE(take.skeleton.joint(0).channels,
                 (std::vector<C>{C::Zrotation, C::Xrotation, C::Yrotation, C::Xposition, C::Yposition, C::Zposition}));
        QCOMPARE(take.skeleton.joint(2).channels, (std::vector<C>{C::Zrotation, C::Yrotation, C::Xrotation}));
        QCOMPARE(take.skeleton.indexOf(QStringLiteral("LeftLeg")), 4);
        QCOMPARE(take.skeleton.joint(4).channels, (std::vector<C>{C::Xrotation, C::Yrotation, C::Zrotation}));
        QCOMPARE(take.motion.value(3, 3), 13.0f); // Xposition of the root comes after its rotations
    }

    void exponentsAreExact()
    {
        Take take = mustLoad(sampleBytes(QStringLiteral("bvh/threejs_pirouette_first3frames.bvh")));
        QCOMPARE(take.skeleton.joint(0).channels.size(), size_t(3)); // root without position channels
        QCOMPARE(take.motion.value(0, 9), 9.27476E-16f);
        QCOMPARE(take.motion.value(1, 12), 7.65152999999998E-14f);
    }

    void valuesMatchFromChars()
    {
        // Rows of random decimals in the forms exporters write; every value must be the
        // float std::from_chars gives for the same text (the reader has a fast path).
        QRandomGenerator rng(7);
        QByteArray text = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                          "End Site\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 20000\nFrame Time: 0.01\n";
        std::vector<QByteArray> tokens;
        for (int i = 0; i < 20000 * 6; ++i) {
            QByteArray t;
            if (rng.bounded(2))
                t += '-';
            const int form = int(rng.bounded(6));
            const int intDigits = int(rng.bounded(form == 5 ? 12 : 5));
            for (int d = 0; d < intDigits; ++d)
                t += char('0' + rng.bounded(10));
            if (form != 4) {
                t += '.';
                const int decimals = int(rng.bounded(form == 3 ? 14 : 8));
                for (int d = 0; d < decimals; ++d)
                    t += char('0' + rng.bounded(10));
            }
            if (t.isEmpty() || t == "-" || t == "." || t == "-.")
                t = "0";
            tokens.push_back(t);
            text += t;
            text += (i % 6 == 5) ? '\n' : ' ';
        }
        Take take;
        LoadError error;
        QVERIFY2(load(text, take, error), qPrintable(error.toString()));
        QCOMPARE(take.motion.frameCount(), 20000);
        for (size_t i = 0; i < tokens.size(); ++i) {
            float expected = 0;
            const auto r = std::from_chars(tokens[i].constData(), tokens[i].constData() + tokens[i].size(), expected);
            QVERIFY(r.ec == std::errc());
            const float got = take.motion.data()[i];
            if (std::memcmp(&got, &expected, sizeof got) != 0)
                QFAIL(qPrintable(QStringLiteral("%1 read as %2, from_chars %3").arg(QString::fromLatin1(tokens[i])).arg(got, 0, 'g', 9).arg(expected, 0, 'g', 9)));
        }
    }

    void numbersIgnoreTheLocale()
    {
        const QByteArray text = sampleBytes(QStringLiteral("bvh/cgspeed_cmu_12_01_walk__pybvh.bvh"));
        const Take reference = mustLoad(text);
        const char *names[] = {"de_DE.UTF-8", "de_DE.utf8", "de_DE"};
        const char *active = nullptr;
        for (const char *n : names)
            if ((active = std::setlocale(LC_ALL, n)))
                break;
        if (!active) {
            // Debian images often ship without de_DE; compile it once into the build tree.
            const QString dir = QStringLiteral(MOCAPCUT_BINARY_DIR "/test-locales");
            const QString localedef = QStandardPaths::findExecutable(QStringLiteral("localedef"));
            if (!QFileInfo::exists(dir + QStringLiteral("/de_DE.UTF-8/LC_NUMERIC")) && !localedef.isEmpty()) {
                QDir().mkpath(dir);
                QProcess::execute(localedef, {QStringLiteral("-i"), QStringLiteral("de_DE"), QStringLiteral("-f"), QStringLiteral("UTF-8"),
                                              dir + QStringLiteral("/de_DE.UTF-8")});
            }
            qputenv("LOCPATH", QFile::encodeName(dir));
            active = std::setlocale(LC_ALL, "de_DE.UTF-8");
        }
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
        if (!active)
            QSKIP("no de_DE locale available and localedef failed");
        // Prove the locale is in force: the C library now reads "0.5" as 0.
        QCOMPARE(std::strtod("0.5", nullptr), 0.0);
        QCOMPARE(std::strtod("0,5", nullptr), 0.5);
        const Take take = mustLoad(text);
        std::setlocale(LC_ALL, "C");
        qunsetenv("LOCPATH");
        QLocale::setDefault(QLocale::c());
        QVERIFY(take.skeleton == reference.skeleton);
        QVERIFY(take.motion == reference.motion);
        QCOMPARE(take.motion.frameTime(), 0.0083333);
    }

    void progressIsReported()
    {
        const QString path = dataPath(QStringLiteral("cmu/bvh/13_29.bvh"));
        const qint64 size = QFileInfo(path).size();
        QList<QPair<qint64, qint64>> calls;
        Take take;
        LoadError error;
        QVERIFY(BvhReader::readFile(path, take, error, [&](qint64 done, qint64 total) {
            calls.append({done, total});
            return true;
        }));
        QVERIFY2(calls.size() >= 4, qPrintable(QString::number(calls.size()))); // 3.4 MB: start, ~3 steps, end
        qint64 previous = -1;
        for (const auto &c : calls) {
            QCOMPARE(c.second, size);
            QVERIFY(c.first >= previous);
            QVERIFY(c.first - std::max<qint64>(previous, 0) <= (qint64(1) << 20) + (qint64(1) << 16)); // 1 MB of rows plus the header
            previous = c.first;
        }
        QCOMPARE(calls.first().first, qint64(0));
        QCOMPARE(calls.last().first, size);
    }

    void progressIsReportedInParallel()
    {
        const QByteArray big = repeatedTake(sampleBytes(QStringLiteral("bvh/cgspeed_cmu_12_01_walk__pybvh.bvh")), 64);
        QList<qint64> done;
        Take take;
        LoadError error;
        QVERIFY(BvhReader::readData(big, QStringLiteral("big.bvh"), take, error, [&](qint64 d, qint64 total) {
            if (total != big.size())
                return false;
            done.append(d);
            return true;
        }));
        // Workers pass a step every 1 MB; the reporting thread may merge a few when busy.
        QVERIFY2(done.size() >= big.size() / (4 << 20), qPrintable(QString::number(done.size())));
        QVERIFY(std::is_sorted(done.begin(), done.end()));
        QCOMPARE(done.last(), qint64(big.size()));
    }

    void cancelStops_data()
    {
        QTest::addColumn<int>("threads");
        QTest::addColumn<int>("stopAtCall");
        QTest::newRow("single, at start") << 1 << 0;
        QTest::newRow("single, in the rows") << 1 << 2;
        QTest::newRow("parallel, in the rows") << 0 << 1;
    }

    void cancelStops()
    {
        QFETCH(int, threads);
        QFETCH(int, stopAtCall);
        const QByteArray big = repeatedTake(sampleBytes(QStringLiteral("bvh/cgspeed_cmu_12_01_walk__pybvh.bvh")), 64);
        QVERIFY(big.size() > 20 << 20);
        ReadLimits limits;
        limits.maxThreads = threads;
        int calls = 0;
        Take take;
        take.formatName = QStringLiteral("untouched");
        LoadError error;
        QVERIFY(!BvhReader::readData(big, QStringLiteral("big.bvh"), take, error,
                                     [&](qint64, qint64) { return calls++ < stopAtCall; }, limits));
        QVERIFY(error.cancelled);
        QVERIFY(error.isError());
        QCOMPARE(calls, stopAtCall + 1); // no call after the one that said stop
        QCOMPARE(take.formatName, QStringLiteral("untouched"));
    }

    void parallelMatchesSingle()
    {
        int frames = 0;
        QByteArray rows;
        const QByteArray big = repeatedTake(sampleBytes(QStringLiteral("bvh/cgspeed_cmu_12_01_walk__pybvh.bvh")), 64, &frames, &rows);
        ReadLimits one;
        one.maxThreads = 1;
        ReadLimits four;
        four.maxThreads = 4;
        const Take single = mustLoad(big, one);
        const Take parallel = mustLoad(big);
        const Take parallel4 = mustLoad(big, four);
        QCOMPARE(single.motion.frameCount(), frames);
        QVERIFY(parallel.motion == single.motion);
        QVERIFY(parallel4.motion == single.motion);
        const Take base = mustLoad(sampleBytes(QStringLiteral("bvh/cgspeed_cmu_12_01_walk__pybvh.bvh")));
        const size_t perCopy = base.motion.data().size();
        for (int copy : {0, 31, 63})
            QVERIFY(std::equal(base.motion.data().begin(), base.motion.data().end(),
                               parallel.motion.data().begin() + std::ptrdiff_t(perCopy) * copy));

        // Blank lines leave holes in the pieces' slots that must be closed.
        QByteArray gappy = big;
        gappy.replace("\n0.", "\n\n \n0.");
        const Take gapped = mustLoad(gappy);
        QVERIFY(gapped.motion == single.motion);
    }

    void parallelErrorsKeepExactLines_data()
    {
        QTest::addColumn<double>("where"); // fraction of the file
        QTest::newRow("first piece") << 0.2;
        QTest::newRow("second piece") << 0.7;
        QTest::newRow("last row") << 0.9999;
    }

    void parallelErrorsKeepExactLines()
    {
        QFETCH(double, where);
        int frames = 0;
        QByteArray big = repeatedTake(sampleBytes(QStringLiteral("bvh/cgspeed_cmu_12_01_walk__pybvh.bvh")), 64, &frames);
        qsizetype at = big.indexOf(' ', qsizetype(big.size() * where)) + 1;
        big.insert(at, "oops");
        const int line = lineOfOffset(big, at);
        const int column = int(at - big.lastIndexOf('\n', at - 1));
        const int frame = line - 1 - int(big.left(big.indexOf("Frame Time:")).count('\n')) - 1;
        for (int threads : {0, 1, 3}) {
            ReadLimits limits;
            limits.maxThreads = threads;
            Take take;
            LoadError error;
            QVERIFY(!load(big, take, error, limits));
            QCOMPARE(error.line, line);
            QCOMPARE(error.column, column);
            QVERIFY2(error.message.contains(QStringLiteral("frame %1,").arg(frame)), qPrintable(error.message));
            QVERIFY2(error.message.contains(QStringLiteral("oops")), qPrintable(error.message));
        }
        // With a second error later in the file, the first one is still reported.
        big.insert(big.size() - 10, "zz");
        Take take;
        LoadError error;
        QVERIFY(!load(big, take, error));
        QCOMPARE(error.line, line);
    }

    void limitsAreEnforced()
    {
        const QByteArray text = sampleBytes(QStringLiteral("bvh/rotation_first_root__pybvh.bvh"));
        ReadLimits limits;
        limits.maxFrames = 3;
        Take take;
        LoadError error;
        QVERIFY(!load(text, take, error, limits)); // "Frames: 4" is over the limit
        QVERIFY2(error.message.contains(QStringLiteral("more than the 3 frames")), qPrintable(error.message));
        QByteArray understated = text;
        understated.replace("Frames: 4", "Frames: 2");
        QVERIFY(!load(understated, take, error, limits)); // the rows are over the limit
        QVERIFY2(error.message.contains(QStringLiteral("more than 3 frames")), qPrintable(error.message));
        QCOMPARE(error.line, 36); // the 4th row
        limits = ReadLimits();
        limits.maxJoints = 3;
        QVERIFY(!load(text, take, error, limits));
        QVERIFY(error.message.contains(QStringLiteral("more than 3 joints")));
        limits = ReadLimits();
        limits.maxFileBytes = 100;
        QVERIFY(!load(text, take, error, limits));
        QVERIFY(error.message.contains(QStringLiteral("larger than 100 bytes")));
    }

    void randomDamageNeverCrashes()
    {
        // Thousands of damaged copies of real files: every one must either load or give
        // an error with a position; run under -DMOCAPCUT_SANITIZE=ON this also checks memory.
        const QByteArray sources[] = {sampleBytes(QStringLiteral("bvh/biovision_spec_example__bvhio.bvh")),
                                      sampleBytes(QStringLiteral("bvh/rotation_first_root__pybvh.bvh")),
                                      bvhsamples::mixedLayouts()};
        static const char alphabet[] = "{}\r\n\t 0123456789.-+eE:abcXYZ\0\xEF\xBB\xBF";
        QRandomGenerator rng(2026);
        int loaded = 0;
        int failed = 0;
        for (int round = 0; round < 3000; ++round) {
            QByteArray text = sources[round % 3];
            const int edits = 1 + int(rng.bounded(4));
            for (int e = 0; e < edits && !text.isEmpty(); ++e) {
                const qsizetype at = rng.bounded(int(text.size()));
                switch (rng.bounded(4)) {
                case 0: text[at] = alphabet[rng.bounded(int(sizeof alphabet - 1))]; break;
                case 1: text.remove(at, 1 + rng.bounded(40)); break;
                case 2: text.insert(at, alphabet[rng.bounded(int(sizeof alphabet - 1))]); break;
                default: text.truncate(at); break;
                }
            }
            Take take;
            LoadError error;
            if (BvhReader::readData(text, QStringLiteral("damaged.bvh"), take, error)) {
                ++loaded;
                QCOMPARE(take.motion.data().size(), size_t(take.motion.frameCount()) * size_t(take.skeleton.channelCount()));
            } else {
                ++failed;
                QVERIFY2(error.line >= 1 && !error.message.isEmpty(), qPrintable(error.toString()));
            }
        }
        QVERIFY(loaded > 100);
        QVERIFY(failed > 1000);
    }

    void missingFile()
    {
        Take take;
        LoadError error;
        const QString path = dataPath(QStringLiteral("bvh/does_not_exist.bvh"));
        QVERIFY(!BvhReader::readFile(path, take, error));
        QVERIFY(error.toString().startsWith(path));
        QCOMPARE(error.message, QStringLiteral("does_not_exist.bvh does not exist"));
    }
};

QTEST_GUILESS_MAIN(TestBvhReader)
#include "tst_bvhreader.moc"
