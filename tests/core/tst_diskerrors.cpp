// Saving when the disk says no (issue 8): a read-only folder, a full
// filesystem, and the source take replaced on disk while the project is open.
// Every case: a specific message (path + reason) that went through translate(),
// the project stays modified (undo stacks not clean), nothing already on disk is lost.
//
// The read-only and disk-full cases need a small tmpfs; as root (CI containers)
// the test mounts one (`mount -t tmpfs -o size=64k`), otherwise a read-only
// folder is made with chmod and the disk-full case is skipped with the reason.
#include "document/motiondocument.h"
#include "document/project.h"
#include "io/projectloader.h"
#include "io/projectreader.h"
#include "io/projectwriter.h"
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

using namespace mocapcut;

namespace {

QString dataFile(const QString &rel) { return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/") + rel; }

QByteArray fileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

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
    MarkingTranslator mTranslator;

    /** The common postconditions of a refused save. */
    void checkRefusedSave(Project &project, const QString &path, const QString &message, const char *reason)
    {
        QVERIFY2(message.contains(QDir::toNativeSeparators(path)), qPrintable(message));
        // went through translate("ProjectWriter", "Cannot save %1: %2")
        QVERIFY2(message.startsWith(QStringLiteral("\u27e6Cannot save ")), qPrintable(message));
        if (reason)
            QVERIFY2(message.contains(QLatin1String(reason), Qt::CaseInsensitive), qPrintable(message));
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
        checkRefusedSave(project, path, message, ::geteuid() == 0 ? "read-only" : "denied");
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
        checkRefusedSave(project, path, message, nullptr);
        // OPEN BUG (issue 8): QSaveFile::commit() fails with errorString() "Unknown error" when the
        // disk is full, so the message names the path but not the reason.
        QEXPECT_FAIL("", "ProjectWriter passes on QSaveFile's 'Unknown error' for ENOSPC", Continue);
        QVERIFY2(message.contains(QLatin1String("space"), Qt::CaseInsensitive), qPrintable(message));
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
     * by every reader in well under a second, without being read in.
     */
    void hugeGarbageFileIsRejectedQuickly_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("head");   // bytes before the zeros
        const QByteArray noise = QByteArray::fromHex("9f3c00ffe1a2b37c4d5e6f708192a3b4c5d6e7f8091a2b3c4d5e6f70");
        for (const char *ext : {"bvh", "amc", "asf", "mocapcut"}) {
            const QString name = QStringLiteral("02_99.%1").arg(QLatin1String(ext));
            QTest::newRow(qPrintable(QStringLiteral("%1 zeros").arg(QLatin1String(ext)))) << name << QByteArray();
            QTest::newRow(qPrintable(QStringLiteral("%1 noise").arg(QLatin1String(ext)))) << name << noise.repeated(100);
            QTest::newRow(qPrintable(QStringLiteral("%1 plausible start").arg(QLatin1String(ext)))) << name
                << QByteArray(ext == QByteArray("bvh") ? "HIERARCHY\nROOT Hips\n{\n" : ext == QByteArray("mocapcut") ? "{\"format\": \"mocapcut-project\", \"x\": \"" : ":version 1.10\n:name x\n");
        }
    }
    void hugeGarbageFileIsRejectedQuickly()
    {
        QFETCH(QString, name);
        QFETCH(QByteArray, head);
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
        // OPEN BUGS (issue 8), measured 3.5-10 s: the ASF line scanner and the AMC parser walk a
        // whole 2 GB "line" before failing, and the BVH tokenizer a whole 2 GB token of NULs.
        const bool knownSlow = name.endsWith(QLatin1String(".asf")) || name.endsWith(QLatin1String(".amc"))
            || (name.endsWith(QLatin1String(".bvh")) && !head.startsWith('\x9f'));
        if (knownSlow)
            QEXPECT_FAIL("", "unbounded line/token length in the ASF/AMC scanner and BVH tokenizer", Continue);
        QVERIFY2(ms < 1000, qPrintable(QStringLiteral("%1 took %2 ms").arg(name).arg(ms)));
    }

    void sourceReplacedWhileOpen()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString take = dir.filePath(QStringLiteral("take.bvh"));
        QVERIFY(QFile::copy(dataFile(QStringLiteral("cmu/bvh/13_29.bvh")), take));
        const QString path = dir.filePath(QStringLiteral("p.mocapcut"));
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
        Project project;
        applyLoadedProject(project, std::move(loaded));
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
};

QTEST_GUILESS_MAIN(TestDiskErrors)
#include "tst_diskerrors.moc"
