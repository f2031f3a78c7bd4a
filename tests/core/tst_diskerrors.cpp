// SPDX-License-Identifier: GPL-3.0-or-later
// Saving when the disk says no: a read-only folder, a full
// filesystem, and the source take replaced on disk while the project is open.
// Every case: a specific message (path + reason) that went through translate(),
// the project stays modified (undo stacks not clean), nothing already on disk is lost.
//
// The read-only and disk-full cases need a small tmpfs; as root (CI containers)
// the test mounts one (`mount -t tmpfs -o size=64k`), otherwise a read-only
// folder is made with chmod and the disk-full case is skipped with the reason.
#include "document/motiondocument.h"
#include "document/project.h"
#include "project/projectio.h"
#include "io/amcparser.h"
#include "io/asfamcconverter.h"
#include "io/asfparser.h"
#include "io/projectreader.h"
#include "io/projectwriter.h"
#include "io/sha256.h"
#include "io/takereader.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTranslator>
#include <QtTest>

#include <unistd.h>
#include "filebytes.h"
#include "timelimits.h"

using namespace mocapcut;
using mocapcut::testing::fileBytes;

namespace {

QString dataFile(const QString &rel) { return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/") + rel; }

/**
 * Marks every translate() call, so a test can
 * tell a translated message from a hard-coded one: "⟦source⟧".
 */
class MarkingTranslator : public QTranslator {
public:
    QString translate(const char *, const char *sourceText, const char *, int) const override
    {
        return QStringLiteral("\u27e6%1\u27e7").arg(QString::fromUtf8(sourceText));
    }
    bool isEmpty() const override { return false; }
};

/** A tmpfs of the given size at dir (root only); unmounted by the destructor. */
class TmpfsMount {
public:
    TmpfsMount(const QString &dir, const QString &options) : mDir(dir)
    {
        if (::geteuid() != 0) {
            mWhy = QStringLiteral("not root: cannot mount a tmpfs");
            return;
        }
        QProcess p;
        p.start(QStringLiteral("mount"), {QStringLiteral("-t"), QStringLiteral("tmpfs"), QStringLiteral("-o"), options,
                                          QStringLiteral("tmpfs"), dir});
        if (!p.waitForFinished(10000) || p.exitCode() != 0) {
            mWhy = QStringLiteral("mount -t tmpfs failed: %1").arg(QString::fromLocal8Bit(p.readAllStandardError()).trimmed());
            return;
        }
        mMounted = true;
    }
    ~TmpfsMount()
    {
        if (mMounted)
            QProcess::execute(QStringLiteral("umount"), {mDir});
    }
    bool remount(const QString &options)
    {
        return QProcess::execute(QStringLiteral("mount"), {QStringLiteral("-o"), QStringLiteral("remount,") + options, mDir}) == 0;
    }
    bool ok() const { return mMounted; }
    const QString &why() const { return mWhy; }

private:
    QString mDir;
    QString mWhy;
    bool mMounted = false;
};

/** A project with one real take (13_29, many cuts) ready to save. */
bool makeProject(Project &project, const QString &take, int spacing)
{
    TakeData d;
    LoadError error;
    if (!readTake(take, d.take, error))
        return false;
    d.name = QFileInfo(take).completeBaseName();
    d.source.absolutePath = QFileInfo(take).absoluteFilePath();
    d.source.sha256 = sha256OfFile(take);
    d.source.frameCount = d.take.motion.frameCount();
    std::vector<Cut> cuts;
    for (int f = spacing; f < d.take.motion.frameCount(); f += spacing) {
        Cut c;
        c.frame = f;
        cuts.push_back(c);
    }
    d.cuts = CutList::fromCuts(d.take.motion.frameCount(), cuts);
    project.addTake(std::move(d));
    return true;
}

} // namespace

class TestDiskErrors : public QObject {
    Q_OBJECT
private:
    /** Copies 13_29 to take, saves a project of it at path, and opens that file into project (no warnings). */
    void openSavedProject(const QString &take, const QString &path, Project &project)
    {
        QVERIFY(QFile::copy(dataFile(QStringLiteral("cmu/bvh/13_29.bvh")), take));
        {
            Project p;
            QVERIFY(makeProject(p, take, 100));
            QString why;
            QVERIFY2(saveProject(p, path, &why), qPrintable(why));
        }
        LoadedProject loaded;
        LoadError error;
        QVERIFY(loadProject(path, loaded, error));
        QVERIFY(loaded.warnings.isEmpty());
        applyLoadedProject(project, std::move(loaded));
    }
    MarkingTranslator mTranslator;

    /** The common postconditions of a refused save. */
    void checkRefusedSave(Project &project, const QString &path, const QString &message, const char *reason)
    {
        QVERIFY2(message.contains(QDir::toNativeSeparators(path)), qPrintable(message));
        // went through translate("ProjectWriter", "Cannot save %1: %2")
        QVERIFY2(message.startsWith(QStringLiteral("\u27e6Cannot save ")), qPrintable(message));
        if (reason) // the translated source text (the marker shows it went through translate())
            QVERIFY2(message.contains(QString::fromUtf8(reason)), qPrintable(message));
        QVERIFY(project.isModified());
        QVERIFY(!project.take(0)->undoStack()->isClean());
        QVERIFY(project.path() != QFileInfo(path).absoluteFilePath() || project.isModified());
    }

private slots:
    void initTestCase() { QCoreApplication::installTranslator(&mTranslator); }
    void cleanupTestCase() { QCoreApplication::removeTranslator(&mTranslator); }

    void readOnlyFolder()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString folder = dir.filePath(QStringLiteral("ro"));
        QVERIFY(QDir().mkpath(folder));
        std::unique_ptr<TmpfsMount> mount;
        if (::geteuid() == 0) {
            // root ignores permission bits: a read-only filesystem is the honest equivalent
            mount = std::make_unique<TmpfsMount>(folder, QStringLiteral("size=256k,ro"));
            if (!mount->ok())
                QSKIP(qPrintable(mount->why()));
        } else {
            QVERIFY(QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::ExeOwner));
        }
        Project project;
        QVERIFY(makeProject(project, dataFile(QStringLiteral("cmu/bvh/13_29.bvh")), 40));
        QVERIFY(project.take(0)->insertCut(21).ok());
        const QString path = QDir(folder).filePath(QStringLiteral("p.mocapcut"));
        QString message;
        QVERIFY(!saveProject(project, path, &message));
        qInfo("%s", qPrintable(message));
        checkRefusedSave(project, path, message,
                         ::geteuid() == 0 ? "is on a read-only disk; save the project somewhere else." : "\u27e6permission denied: you may not write in the folder ");
        QVERIFY(!QFile::exists(path));
        QVERIFY(QDir(folder).entryList(QDir::Files | QDir::Hidden).isEmpty());
        // The edit is still there and a save elsewhere keeps it.
        const QString elsewhere = dir.filePath(QStringLiteral("p.mocapcut"));
        QVERIFY(saveProject(project, elsewhere, &message));
        QVERIFY(!project.isModified());
        ProjectData data;
        LoadError error;
        QVERIFY(ProjectReader::readFile(elsewhere, data, error));
        QVERIFY(data.takes.front().cuts.indexOf(21) >= 0);
        if (!mount)
            QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    }

    void diskFull()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString folder = dir.filePath(QStringLiteral("full"));
        QVERIFY(QDir().mkpath(folder));
        TmpfsMount mount(folder, QStringLiteral("size=64k"));
        if (!mount.ok())
            QSKIP(qPrintable(QStringLiteral("disk full needs a tiny filesystem: %1").arg(mount.why())));
        const QString path = QDir(folder).filePath(QStringLiteral("p.mocapcut"));
        // The old version: few cuts, fits.
        Project project;
        QVERIFY(makeProject(project, dataFile(QStringLiteral("cmu/bvh/13_29.bvh")), 400));
        QString message;
        QVERIFY2(saveProject(project, path, &message), qPrintable(message));
        const QByteArray old = fileBytes(path);
        QVERIFY(old.size() > 1000 && old.size() < 32 * 1024);
        // The new version: thousands of cuts, far more than the 64 KiB left.
        for (int f = 2; f < project.take(0)->take().motion.frameCount(); f += 3)
            project.take(0)->insertCut(f);
        QVERIFY(project.take(0)->cutList().cutCount() > 1000);
        QVERIFY(!saveProject(project, path, &message));
        qInfo("%s", qPrintable(message));
        // QSaveFile alone reports "Unknown error" here; the reason must be the full disk, translated.
        checkRefusedSave(project, path, message, "\u27e6the disk is full: the project needs ");
        QVERIFY2(message.contains(QLatin1String("Free some space")), qPrintable(message));
        QVERIFY2(!message.contains(QLatin1String("Unknown error")), qPrintable(message));
        // Nothing lost: the old file is intact and no temporary is left behind.
        QCOMPARE(fileBytes(path), old);
        QCOMPARE(QDir(folder).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("p.mocapcut")});
        // Once there is room again (the user freed space elsewhere) the same document saves.
        const QString elsewhere = dir.filePath(QStringLiteral("p.mocapcut"));
        QVERIFY2(saveProject(project, elsewhere, &message), qPrintable(message));
        QVERIFY(!project.isModified());
    }

    /**
     * Resource bounds: a 2 GB file (sparse, QFile::resize) of garbage is refused
     * by every reader in well under a second, without being read in, with a message
     * that says where and what (expected: a substring of the message).
     */
    void hugeGarbageFileIsRejectedQuickly_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("head");   // bytes before the zeros
        QTest::addColumn<int>("line");          // of the error; 0 = none
        QTest::addColumn<QString>("expected");  // in the message; empty = any message
        const QByteArray noise = QByteArray::fromHex("9f3c00ffe1a2b37c4d5e6f708192a3b4c5d6e7f8091a2b3c4d5e6f70");
        for (const char *ext : {"bvh", "amc", "asf", "mocapcut"}) {
            const QString name = QStringLiteral("02_99.%1").arg(QLatin1String(ext));
            const bool bvh = ext == QByteArray("bvh");
            const bool project = ext == QByteArray("mocapcut");
            const QString kind = QLatin1String(bvh ? "a BVH file" : ext == QByteArray("amc") ? "an AMC motion file" : "an ASF skeleton file");
            const QString tooLong = QStringLiteral("line 1 is longer than 1 MiB; this does not look like %1").arg(kind);
            const QString nul = QStringLiteral("contains a NUL byte (binary data); this does not look like %1").arg(kind);
            QTest::newRow(qPrintable(QStringLiteral("%1 zeros").arg(QLatin1String(ext))))
                << name << QByteArray() << (project ? 0 : 1) << (project ? QString() : bvh ? tooLong : QStringLiteral("line 1 ") + nul);
            QTest::newRow(qPrintable(QStringLiteral("%1 noise").arg(QLatin1String(ext))))
                << name << noise.repeated(100) << (project ? 0 : 1) << (project ? QString() : bvh ? tooLong : QStringLiteral("line 1 ") + nul);
            QTest::newRow(qPrintable(QStringLiteral("%1 plausible start").arg(QLatin1String(ext)))) << name
                << QByteArray(bvh ? "HIERARCHY\nROOT Hips\n{\n" : project ? "{\"format\": \"mocapcut-project\", \"x\": \"" : ":version 1.10\n:name x\n")
                << (project ? 0 : bvh ? 4 : 3)
                << (project ? QString() : bvh ? QStringLiteral("line 4 is longer than 1 MiB; this does not look like a BVH file") : QStringLiteral("line 3 ") + nul);
        }
        // A real file with a zero-filled tail (an interrupted copy): refused at the tail
        // without parsing 2 GB of rows, or at the first bad line after the real ones.
        QTest::newRow("bvh real take, zero tail") << QStringLiteral("13_29.bvh") << fileBytes(dataFile(QStringLiteral("cmu/bvh/13_29.bvh")))
                                                  << 0 << QStringLiteral("the file ends in binary data (a NUL byte at byte");
        const QByteArray amc = fileBytes(dataFile(QStringLiteral("cmu/asf_amc/02_01.amc")));
        QTest::newRow("amc real take, zero tail") << QStringLiteral("02_99.amc") << amc << int(amc.count('\n')) + 1
                                                  << QStringLiteral("contains a NUL byte (binary data); this does not look like an AMC motion file");
        const QByteArray asf = fileBytes(dataFile(QStringLiteral("cmu/asf_amc/02.asf")));
        QTest::newRow("asf real skeleton, zero tail") << QStringLiteral("02_99.asf") << asf << int(asf.count('\n')) + 1
                                                      << QStringLiteral("contains a NUL byte (binary data); this does not look like an ASF skeleton file");
    }
    void hugeGarbageFileIsRejectedQuickly()
    {
        QFETCH(QString, name);
        QFETCH(QByteArray, head);
        QFETCH(int, line);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(name);
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QCOMPARE(f.write(head), head.size());
            QVERIFY2(f.resize(qint64(2) << 30), qPrintable(f.errorString())); // sparse: no disk used
        }
        QCOMPARE(QFileInfo(path).size(), qint64(2) << 30);
        // An .amc needs its skeleton beside it (02_99.amc -> 02.asf); an .asf is read through a good motion.
        const QString goodAsf = dir.filePath(QStringLiteral("02.asf"));
        QVERIFY(QFile::copy(dataFile(QStringLiteral("cmu/asf_amc/02.asf")), goodAsf));
        QElapsedTimer timer;
        timer.start();
        LoadError error;
        bool ok = true;
        if (name.endsWith(QLatin1String(".mocapcut"))) {
            LoadedProject project;
            ok = loadProject(path, project, error);
        } else if (name.endsWith(QLatin1String(".asf"))) {
            Take take;
            ok = AsfAmcReader::readFile(dataFile(QStringLiteral("cmu/asf_amc/02_01.amc")), path, take, error);
        } else {
            Take take;
            ok = readTake(path, take, error);
        }
        const qint64 ms = timer.elapsed();
        qInfo("%s: %lld ms: %s", qPrintable(name), static_cast<long long>(ms), qPrintable(error.toString()));
        QVERIFY(!ok);
        QVERIFY(!error.message.isEmpty());
        QVERIFY2(error.file.endsWith(name), qPrintable(error.file));
        QVERIFY2(error.message.startsWith(QChar(0x27e6)), qPrintable(error.message)); // went through translate()
        if (!expected.isEmpty()) {
            QVERIFY2(error.message.contains(expected), qPrintable(error.message));
            QCOMPARE(error.line, line);
        }
        QVERIFY2(ms < mocapcut::testing::timeLimitMs(1000), qPrintable(QStringLiteral("%1 took %2 ms").arg(name).arg(ms)));
    }

    /**
     * The same limits on small inputs: ReadLimits::maxLineBytes lowered to 256 bytes
     * so every place a long line can hide is reachable (name, OFFSET, blank run, last row).
     */
    void longLinesAreRefused_data()
    {
        QTest::addColumn<QString>("format");   // bvh, asf, amc
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("expected");
        const QByteArray x(300, 'x');
        const QByteArray digits(300, '7');
        const QByteArray hierarchy = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n"
                                     "  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: 2\nFrame Time: 0.04\n";
        const QString bvhLine = QStringLiteral("is longer than 256 bytes; this does not look like a BVH file");
        QTest::newRow("bvh first line") << "bvh" << x << 1 << QStringLiteral("line 1 ") + bvhLine;
        QTest::newRow("bvh blank first line") << "bvh" << QByteArray(300, ' ') + "\nHIERARCHY\n" << 1 << QStringLiteral("line 1 ") + bvhLine;
        QTest::newRow("bvh joint name") << "bvh" << QByteArray("HIERARCHY\nROOT ") + x + "\n{\n" << 2 << QStringLiteral("line 2 ") + bvhLine;
        QTest::newRow("bvh offset") << "bvh" << QByteArray("HIERARCHY\nROOT Hips\n{\n  OFFSET ") + digits + "\n" << 4 << QStringLiteral("line 4 ") + bvhLine;
        QTest::newRow("bvh frames") << "bvh" << QByteArray(hierarchy).replace("Frames: 2", "Frames: " + digits) << 12 << QStringLiteral("line 12 ") + bvhLine;
        QTest::newRow("bvh last row") << "bvh" << hierarchy + "1 2 3\n" + digits + "\n\n" << 0
                                      << QStringLiteral("the last line of the file is longer than 256 bytes");
        QTest::newRow("bvh header without MOTION") << "bvh" << QByteArray("HIERARCHY\n") + QByteArray("\n").repeated(5000) << 4088
                                                   << QStringLiteral("the first 4 KiB of the file hold no complete MOTION header");
        QTest::newRow("bvh just under the limit") << "bvh" << QByteArray("HIERARCHY\nROOT ") + QByteArray(250, 'y') + "\n" << 3
                                                  << QStringLiteral("expected '{' after '");
        const QString asfLine = QStringLiteral("is longer than 256 bytes; this does not look like an ASF skeleton file");
        QTest::newRow("asf first line") << "asf" << x << 1 << QStringLiteral("line 1 ") + asfLine;
        QTest::newRow("asf in a skipped section") << "asf" << QByteArray(":version 1.10\n:documentation\n") + x << 3 << QStringLiteral("line 3 ") + asfLine;
        QTest::newRow("asf NUL in a skipped section") << "asf" << QByteArrayLiteral(":documentation\n  made by \0 tool\n") << 2
                                                      << QStringLiteral("line 2 contains a NUL byte (binary data); this does not look like an ASF skeleton file");
        const QString amcLine = QStringLiteral("is longer than 256 bytes; this does not look like an AMC motion file");
        QTest::newRow("amc first line") << "amc" << x << 1 << QStringLiteral("line 1 ") + amcLine;
        QTest::newRow("amc comment") << "amc" << QByteArray("# ") + x + "\n" << 1 << QStringLiteral("line 1 ") + amcLine;
        QTest::newRow("amc NUL in the header") << "amc" << QByteArrayLiteral(":FULLY-SPECIFIED\n:DEGREES\x00\n") << 2
                                               << QStringLiteral("line 2 contains a NUL byte (binary data); this does not look like an AMC motion file");
    }
    void longLinesAreRefused()
    {
        QFETCH(QString, format);
        QFETCH(QByteArray, text);
        QFETCH(int, line);
        QFETCH(QString, expected);
        ReadLimits limits;
        limits.maxLineBytes = 256;
        limits.maxHeaderBytes = 4096;
        LoadError error;
        QStringList warnings;
        bool ok = true;
        if (format == QLatin1String("bvh")) {
            Take take;
            ok = BvhReader::readData(text, QStringLiteral("x.bvh"), take, error, {}, limits);
        } else {
            AsfSkeleton asf;
            const QByteArray skeleton = format == QLatin1String("asf") ? text : fileBytes(dataFile(QStringLiteral("cmu/asf_amc/02.asf")));
            ok = AsfParser::parse(skeleton, QStringLiteral("x.asf"), asf, warnings, error, limits);
            if (format == QLatin1String("amc")) {
                QVERIFY2(ok, qPrintable(error.toString()));
                AsfAmcConverter converter(asf);
                AmcMotion motion;
                ok = AmcParser::parse(text, QStringLiteral("x.amc"), asf, converter, motion, warnings, error, {}, limits);
            }
        }
        qInfo("%s", qPrintable(error.toString()));
        QVERIFY(!ok);
        QVERIFY2(error.message.startsWith(QChar(0x27e6)), qPrintable(error.message));
        QVERIFY2(error.message.contains(expected), qPrintable(error.message));
        QCOMPARE(error.line, line);
        // With the default limits (1 MiB) the same short lines are no problem for the scanners.
        LoadError relaxed;
        if (format == QLatin1String("bvh")) {
            Take take;
            BvhReader::readData(text, QStringLiteral("x.bvh"), take, relaxed);
            QVERIFY2(!relaxed.message.contains(QLatin1String("longer than")), qPrintable(relaxed.toString()));
        }
    }

    /**
     * The small regression files of tests/data/broken/limits: a NUL byte where the
     * scanner used to pass it on (an ASF :documentation line was skipped, an AMC
     * header became an unknown keyword and the angles silently radians).
     */
    void limitRegressionFiles_data()
    {
        QTest::addColumn<QString>("asf");
        QTest::addColumn<QString>("amc");
        QTest::addColumn<QString>("broken");
        QTest::addColumn<int>("line");
        QTest::addColumn<int>("column");
        QTest::addColumn<QString>("message");
        const QString good = dataFile(QStringLiteral("cmu/asf_amc/"));
        const QString limits = dataFile(QStringLiteral("broken/limits/"));
        QTest::newRow("nul_in_documentation.asf") << limits + "nul_in_documentation.asf" << good + "02_01.amc" << limits + "nul_in_documentation.asf" << 11 << 9
                                                  << QStringLiteral("\u27e6line 11 contains a NUL byte (binary data); this does not look like an ASF skeleton file\u27e7");
        QTest::newRow("nul_in_header.amc") << good + "02.asf" << limits + "nul_in_header.amc" << limits + "nul_in_header.amc" << 3 << 9
                                           << QStringLiteral("\u27e6line 3 contains a NUL byte (binary data); this does not look like an AMC motion file\u27e7");
    }
    void limitRegressionFiles()
    {
        QFETCH(QString, asf);
        QFETCH(QString, amc);
        QFETCH(QString, broken);
        QFETCH(int, line);
        QFETCH(int, column);
        QFETCH(QString, message);
        Take take;
        LoadError error;
        QVERIFY(!AsfAmcReader::readFile(amc, asf, take, error));
        QCOMPARE(error.file, broken);
        QCOMPARE(error.line, line);
        QCOMPARE(error.column, column);
        QCOMPARE(error.message, message);
    }

    /** Absurd counts and nesting are refused with a message, before anything large is allocated. */
    void absurdCountsAreRefused_data()
    {
        QTest::addColumn<QString>("format");
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<QString>("expected");
        QByteArray deep = "HIERARCHY\nROOT j\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
        for (int i = 0; i < 300; ++i)
            deep += "JOINT j" + QByteArray::number(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n";
        QTest::newRow("bvh 300 levels") << "bvh" << deep << QStringLiteral("nested more than 256 levels deep");
        QByteArray wide = "HIERARCHY\nROOT j\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
        for (int i = 0; i < 1100; ++i)
            wide += "JOINT j" + QByteArray::number(i) + "\n{\nOFFSET 0 1 0\n}\n";
        QTest::newRow("bvh 1100 joints") << "bvh" << wide << QStringLiteral("more than 1024 joints");
        QTest::newRow("bvh 10^11 frames") << "bvh" << QByteArray("HIERARCHY\nROOT j\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 99999999999\nFrame Time: 0.1\n1\n")
                                          << QStringLiteral("is more than the 50000000 frames");
        QByteArray bones = ":root\n order TX TY TZ RX RY RZ\n axis XYZ\n:bonedata\n";
        for (int i = 0; i < 1100; ++i)
            bones += " begin\n name b" + QByteArray::number(i) + "\n direction 0 1 0\n length 1\n axis 0 0 0 XYZ\n dof rx\n end\n";
        bones += ":hierarchy\n begin\n root b0\n end\n";
        QTest::newRow("asf 1100 bones") << "asf" << bones << QStringLiteral("more than 1024 bones");
        QByteArray chain = ":root\n order TX TY TZ RX RY RZ\n axis XYZ\n:bonedata\n";
        for (int i = 0; i < 300; ++i)
            chain += " begin\n name b" + QByteArray::number(i) + "\n direction 0 1 0\n length 1\n axis 0 0 0 XYZ\n end\n";
        chain += ":hierarchy\n begin\n root b0\n";
        for (int i = 0; i + 1 < 300; ++i)
            chain += " b" + QByteArray::number(i) + " b" + QByteArray::number(i + 1) + "\n";
        chain += " end\n";
        QTest::newRow("asf 300 levels") << "asf" << chain << QStringLiteral("nested more than 256 levels deep");
    }
    void absurdCountsAreRefused()
    {
        QFETCH(QString, format);
        QFETCH(QByteArray, text);
        QFETCH(QString, expected);
        LoadError error;
        bool ok = true;
        QElapsedTimer timer;
        timer.start();
        if (format == QLatin1String("bvh")) {
            Take take;
            ok = BvhReader::readData(text, QStringLiteral("x.bvh"), take, error);
        } else {
            AsfSkeleton asf;
            QStringList warnings;
            ok = AsfParser::parse(text, QStringLiteral("x.asf"), asf, warnings, error);
        }
        qInfo("%s (%lld ms)", qPrintable(error.toString()), static_cast<long long>(timer.elapsed()));
        QVERIFY(!ok);
        QVERIFY2(error.message.startsWith(QChar(0x27e6)), qPrintable(error.message));
        QVERIFY2(error.message.contains(expected), qPrintable(error.message));
        QVERIFY(error.line > 0);
    }

    /** An AMC with more frames than ReadLimits::maxFrames stops at the limit; Frames: in a BVH is only a hint. */
    void frameLimits()
    {
        ReadLimits limits;
        limits.maxFrames = 10;
        Take take;
        LoadError error;
        QVERIFY(!AsfAmcReader::readFile(dataFile(QStringLiteral("cmu/asf_amc/02_01.amc")), QString(), take, error, {}, limits));
        QVERIFY2(error.message.contains(QLatin1String("more than")), qPrintable(error.toString()));
        QVERIFY2(error.line > 10 * 30, qPrintable(error.toString())); // after ten frames of ~30 lines
        // A BVH that claims 49,999,999 frames of 6 channels but has 2 rows: sized from the text, not from Frames:.
        const QByteArray claim = "HIERARCHY\nROOT j\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation\n}\n"
                                 "MOTION\nFrames: 49999999\nFrame Time: 0.1\n1 2 3 4 5 6\n1 2 3 4 5 6\n";
        QVERIFY2(BvhReader::readData(claim, QStringLiteral("x.bvh"), take, error), qPrintable(error.toString()));
        QCOMPARE(take.motion.frameCount(), 2);
        QCOMPARE(take.warnings.size(), 1);
    }

    void sourceReplacedWhileOpen()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString take = dir.filePath(QStringLiteral("take.bvh"));
        const QString path = dir.filePath(QStringLiteral("p.mocapcut"));
        Project project;
        openSavedProject(take, path, project);
        if (QTest::currentTestFailed())
            return;
        LoadError error;
        QVERIFY(project.take(0)->insertCut(150).ok());
        const int cutsBefore = project.take(0)->cutList().cutCount();

        // Another program replaces the take (a re-export) while the project is open.
        QVERIFY(QFile::remove(take));
        QVERIFY(QFile::copy(dataFile(QStringLiteral("cmu/bvh/13_30.bvh")), take));

        // Saving keeps the user's work and records the hash of the take the cuts were made on ...
        QString why;
        const QByteArray loadedHash = project.take(0)->source().sha256;
        QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        ProjectData data;
        QVERIFY(ProjectReader::readFile(path, data, error));
        QCOMPARE(data.takes.front().source.sha256, loadedHash);
        QCOMPARE(data.takes.front().cuts.cutCount(), cutsBefore);
        // ... so reopening reports the change: specific (path + what changed) and translated.
        LoadedProject reloaded;
        QVERIFY(loadProject(path, reloaded, error));
        QCOMPARE(reloaded.warnings.size(), 1);
        const QString warning = reloaded.warnings.first();
        qInfo("%s", qPrintable(warning));
        QVERIFY2(warning.contains(QDir::toNativeSeparators(take)), qPrintable(warning));
        QVERIFY2(warning.contains(QStringLiteral("\u27e6its contents differ")), qPrintable(warning));
        QVERIFY2(warning.startsWith(QChar(0x27e6)), qPrintable(warning));
        const TakeData &t = reloaded.data.takes.front();
        QCOMPARE(t.source.state, SourceState::Changed);
        // The cuts inside the new take's range are all still there.
        int kept = 0;
        for (const Cut &c : data.takes.front().cuts.cuts())
            kept += c.frame < t.take.motion.frameCount() ? 1 : 0;
        QCOMPARE(t.cuts.cutCount(), kept);
    }

    void projectFileReplacedWhileOpen()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString take = dir.filePath(QStringLiteral("take.bvh"));
        const QString path = dir.filePath(QStringLiteral("p.mocapcut"));
        Project project;
        openSavedProject(take, path, project);
        if (QTest::currentTestFailed())
            return;
        // Saving an unchanged file twice is fine (the stamp follows our own saves).
        QVERIFY(project.take(0)->insertCut(150).ok());
        QString why;
        QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        QVERIFY(project.take(0)->insertCut(250).ok());
        QVERIFY2(saveProject(project, path, &why), qPrintable(why));
        QVERIFY(project.take(0)->insertCut(350).ok());
        QVERIFY(project.isModified());

        // Another program (a colleague's MocapCut, a sync tool) rewrites the project file.
        QFile other(path);
        QVERIFY(other.open(QIODevice::ReadOnly));
        QByteArray theirs = other.readAll();
        other.close();
        theirs.replace("\"name\"", "\"name\" ");
        QVERIFY(other.open(QIODevice::WriteOnly | QIODevice::Truncate));
        QCOMPARE(other.write(theirs), qint64(theirs.size()));
        other.close();

        // Save refuses with a specific, translated message; their file and our edits both survive.
        QVERIFY(!saveProject(project, path, &why));
        qInfo("%s", qPrintable(why));
        QVERIFY2(why.startsWith(QChar(0x27e6)), qPrintable(why));
        QVERIFY2(why.contains(QDir::toNativeSeparators(path)) && why.contains(QStringLiteral("another program")), qPrintable(why));
        QVERIFY(project.isModified());
        QVERIFY(other.open(QIODevice::ReadOnly));
        QCOMPARE(other.readAll(), theirs);
        other.close();
        // Save As elsewhere works; a confirmed overwrite (Save As onto the same name) works too.
        QVERIFY2(saveProject(project, dir.filePath(QStringLiteral("mine.mocapcut")), &why), qPrintable(why));
        QVERIFY(project.take(0)->insertCut(450).ok());
        QVERIFY2(saveProject(project, path, &why, true), qPrintable(why));
        QVERIFY(!project.isModified());
    }
};

QTEST_GUILESS_MAIN(TestDiskErrors)
#include "tst_diskerrors.moc"
