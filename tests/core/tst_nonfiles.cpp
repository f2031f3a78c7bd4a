// SPDX-License-Identifier: GPL-3.0-or-later
// Paths that are not regular files: a symbolic link to /dev/zero (read forever), a FIFO (open()
// blocks until a writer comes), a Unix socket and a directory. Every reader and every place that
// opens a take, project, cache, bone map or ground-truth file refuses them at once with
// "NAME is a folder, not a file" / "NAME is not a regular file (...)", before reading a byte; the CLI exits 2 with it.
#include "analysis/evaluation.h"
#include "io/bonemapjson.h"
#include "io/featurecachefile.h"
#include "io/projectreader.h"
#include "io/sha256.h"
#include "io/sourceindex.h"
#include "io/takereader.h"
#include "model/regularfile.h"

#include "clirunner.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cstring>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

using namespace mocapcut;

namespace {

enum class Kind { Device, Fifo, Socket, Directory };

/** Makes a non-file of kind at path; false (with a warning) when the machine does not allow it. */
bool makeNonFile(Kind kind, const QString &path)
{
    const QByteArray p = QFile::encodeName(path);
    switch (kind) {
    case Kind::Device:
        return QFile::link(QStringLiteral("/dev/zero"), path);
    case Kind::Fifo:
        return ::mkfifo(p.constData(), 0600) == 0;
    case Kind::Directory:
        return QDir().mkpath(path);
    case Kind::Socket: {
        sockaddr_un addr{};
        addr.sun_family = AF_UNIX;
        if (p.size() >= qsizetype(sizeof(addr.sun_path)))
            return false;
        std::memcpy(addr.sun_path, p.constData(), size_t(p.size()));
        const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
        const bool ok = fd >= 0 && ::bind(fd, reinterpret_cast<const sockaddr *>(&addr), sizeof(addr)) == 0;
        if (fd >= 0)
            ::close(fd); // the socket file stays on disk
        return ok;
    }
    }
    return false;
}

QString dataFile(const QString &rel) { return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/") + rel; }

} // namespace

class TestNonFiles : public QObject {
    Q_OBJECT

    QTemporaryDir mDir;

    /** The non-file of the current row's kind, named name inside a fresh folder. */
    QString nonFile(const QString &name)
    {
        QFETCH(int, kind);
        static int n = 0;
        const QString dir = mDir.filePath(QString::number(++n));
        if (!QDir().mkpath(dir))
            return QString();
        const QString path = dir + QLatin1Char('/') + name;
        if (!makeNonFile(Kind(kind), path))
            return QString();
        return path;
    }

    static void addKinds()
    {
        QTest::addColumn<int>("kind");
        QTest::newRow("symlink to /dev/zero") << int(Kind::Device);
        QTest::newRow("fifo") << int(Kind::Fifo);
        QTest::newRow("socket") << int(Kind::Socket);
        QTest::newRow("directory") << int(Kind::Directory);
    }

    /** The message names the file and what it is instead (the current row's kind). */
    static void verifyRefused(const QString &message, const QString &name)
    {
        QFETCH(int, kind);
        const QString expected = Kind(kind) == Kind::Directory ? name + QLatin1String(" is a folder, not a file")
                                                               : name + QLatin1String(" is not a regular file (a device, a pipe or a socket)");
        QVERIFY2(message.contains(expected), qPrintable(message));
    }

private slots:
    void initTestCase() { QVERIFY(mDir.isValid()); }

    void takeReaders_data() { addKinds(); }
    void takeReaders()
    {
        for (const QString &name : {QStringLiteral("take.bvh"), QStringLiteral("02_01.amc"), QStringLiteral("take.fbx"),
                                   QStringLiteral("take.glb")}) {
            const QString path = nonFile(name);
            QVERIFY2(!path.isEmpty(), qPrintable(name));
            if (name.endsWith(QLatin1String(".amc")))
                QVERIFY(QFile::copy(dataFile(QStringLiteral("cmu/asf_amc/02.asf")), QFileInfo(path).dir().filePath(QStringLiteral("02.asf"))));
            QElapsedTimer clock;
            clock.start();
            Take take;
            LoadError error;
            QVERIFY2(!readTake(path, take, error), qPrintable(name));
            verifyRefused(error.message, name);
            QCOMPARE(error.file, path);
            QVERIFY(clock.elapsed() < 2000);
        }
    }

    void asfSkeleton_data() { addKinds(); }
    void asfSkeleton()
    {
        const QString asf = nonFile(QStringLiteral("02.asf"));
        QVERIFY(!asf.isEmpty());
        Take take;
        LoadError error;
        QVERIFY(!AsfAmcReader::readFile(dataFile(QStringLiteral("cmu/asf_amc/02_01.amc")), asf, take, error));
        verifyRefused(error.message, QStringLiteral("02.asf"));
    }

    void projectAndCaches_data() { addKinds(); }
    void projectAndCaches()
    {
        const QString project = nonFile(QStringLiteral("library.mocapcut"));
        QVERIFY(!project.isEmpty());
        ProjectData data;
        LoadError error;
        QVERIFY(!ProjectReader::readFile(project, data, error));
        verifyRefused(error.message, QStringLiteral("library.mocapcut"));
        QCOMPARE(ProjectReader::peekVersion(project), 0);

        const QString cache = nonFile(QStringLiteral("take.mcfeat"));
        QVERIFY(!cache.isEmpty());
        FeatureCacheReader reader;
        QString why;
        QVERIFY(!reader.open(cache, &why));
        verifyRefused(why, QStringLiteral("take.mcfeat"));

        const QString index = nonFile(QStringLiteral("sources.json"));
        QVERIFY(!index.isEmpty());
        SourceIndex sources;
        why.clear();
        QVERIFY(!sources.load(index, &why));
        verifyRefused(why, QStringLiteral("sources.json"));

        why.clear();
        QVERIFY(Sha256::hashFile(nonFile(QStringLiteral("hashed.bvh")), &why).isEmpty());
        verifyRefused(why, QStringLiteral("hashed.bvh"));
    }

    void groundTruthAndBoneMap_data() { addKinds(); }
    void groundTruthAndBoneMap()
    {
        QString why;
        const QString truth = nonFile(QStringLiteral("13_29.json"));
        QVERIFY(!truth.isEmpty());
        QVERIFY(!GroundTruth::readFile(truth, &why));
        verifyRefused(why, QStringLiteral("13_29.json"));

        const QString map = nonFile(QStringLiteral("bones.json"));
        QVERIFY(!map.isEmpty());
        BoneMapNames names;
        LoadError error;
        QVERIFY(!readBoneMapFile(map, names, error));
        verifyRefused(error.message, QStringLiteral("bones.json"));
    }

    /** What a pipeline sees: exit 2 at once, the message on stderr, for a take and for a project. */
    void cli_data() { addKinds(); }
    void cli()
    {
        const QString take = nonFile(QStringLiteral("take.bvh"));
        QVERIFY(!take.isEmpty());
        QElapsedTimer clock;
        clock.start();
        const testing::CliRun info = testing::runCli({QStringLiteral("info"), take});
        QCOMPARE(info.exitCode, 2);
        verifyRefused(QString::fromUtf8(info.err), QStringLiteral("take.bvh"));
        QVERIFY2(clock.elapsed() < 10000, "the CLI must refuse before reading");

        const QString project = nonFile(QStringLiteral("library.mocapcut"));
        QVERIFY(!project.isEmpty());
        const testing::CliRun show = testing::runCli({QStringLiteral("project"), QStringLiteral("show"), project});
        QCOMPARE(show.exitCode, 2);
        verifyRefused(QString::fromUtf8(show.err), QStringLiteral("library.mocapcut"));
    }

    void regularFilesStillRead()
    {
        QVERIFY(isRegularFile(dataFile(QStringLiteral("cmu/bvh/13_29.bvh"))));
        const QString link = mDir.filePath(QStringLiteral("linked.bvh"));
        QVERIFY(QFile::link(dataFile(QStringLiteral("cmu/bvh/13_29.bvh")), link));
        QVERIFY(isRegularFile(link)); // a link to a file is a file
        QVERIFY(notRegularFileReason(link).isEmpty());
        QVERIFY(!isRegularFile(mDir.filePath(QStringLiteral("missing.bvh"))));
    }
};

QTEST_GUILESS_MAIN(TestNonFiles)
#include "tst_nonfiles.moc"
