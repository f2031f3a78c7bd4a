// SPDX-License-Identifier: GPL-3.0-or-later
// Crash safety of project saving and autosave.
//
// The test binary doubles as the child process: started with --save-child it
// saves a project over and over through the real ProjectWriter/QSaveFile; with
// --autosave-child it edits a project and lets AutosaveManager write a recovery.
// The parent kills the child with SIGKILL at random, seeded moments inside the
// write window of a save (while QSaveFile's temporary file is open, seen through
// /proc/<pid>/fd) and checks what is left on disk.
#include "project/autosavemanager.h"
#include "document/motiondocument.h"
#include "document/project.h"
#include "project/projectio.h"
#include "io/projectreader.h"
#include "io/projectwriter.h"
#include "io/sha256.h"
#include "io/takereader.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRandomGenerator>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTextStream>
#include <QThread>
#include <QtTest>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include <dirent.h>
#include <signal.h>
#include <unistd.h>

using namespace mocapcut;

namespace {

constexpr int kSpacing = 4;        ///< base cuts every kSpacing frames
constexpr int kCycle = 1000;       ///< generations wrap so the extra cuts stay inside the take
constexpr int kTakes = 2;          ///< takes per project: ~700 KB to write, a write window of milliseconds

QString takePath()
{
    // A real take: 13_29 (CMU, 120 fps) gives ~1300 base cuts, a project file of a few hundred KB.
    return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/cmu/bvh/13_29.bvh");
}

/** The label every version g of the project carries on clip 0. */
QString generationLabel(qint64 g) { return QStringLiteral("generation %1").arg(g); }

/**
 * The cuts of generation g: a cut every kSpacing frames plus (g mod kCycle)
 * cuts between them. Deterministic, so the parent knows what version g holds.
 */
std::vector<Cut> cutsOfGeneration(int frameCount, qint64 g)
{
    std::vector<Cut> cuts;
    const int extra = static_cast<int>(g % kCycle);
    for (int f = kSpacing; f < frameCount; f += kSpacing) {
        Cut c;
        c.frame = f;
        cuts.push_back(c);
        const int k = f / kSpacing - 1;
        if (k < extra && f + kSpacing / 2 < frameCount) {
            Cut between;
            between.frame = f + kSpacing / 2;
            cuts.push_back(between);
        }
    }
    return cuts;
}

int expectedCutCount(int frameCount, qint64 g) { return static_cast<int>(cutsOfGeneration(frameCount, g).size()); }

bool loadTakeData(const QString &path, TakeData &d, QString *why)
{
    LoadError error;
    if (!readTake(path, d.take, error)) {
        *why = error.toString();
        return false;
    }
    d.name = QFileInfo(path).completeBaseName();
    d.source.absolutePath = QFileInfo(path).absoluteFilePath();
    d.source.sha256 = sha256OfFile(path, why);
    d.source.frameCount = d.take.motion.frameCount();
    return !d.source.sha256.isEmpty();
}

/** --save-child PROJECT TAKE FIRST_GENERATION: saves generations FIRST, FIRST+1, ... until killed. */
int runSaveChild(const QString &projectPath, const QString &take, qint64 first)
{
    TakeData base;
    QString why;
    if (!loadTakeData(take, base, &why)) {
        std::fprintf(stderr, "save child: %s\n", qPrintable(why));
        return 2;
    }
    const int frames = base.take.motion.frameCount();
    std::fprintf(stdout, "ready\n");
    std::fflush(stdout);
    for (qint64 g = first;; ++g) {
        Project project;
        for (int t = 0; t < kTakes; ++t) {
            TakeData d = base;
            d.name = QStringLiteral("%1 #%2").arg(base.name).arg(t + 1);
            d.cuts = CutList::fromCuts(frames, cutsOfGeneration(frames, g));
            project.addTake(std::move(d));
            project.take(t)->setClipLabel(0, generationLabel(g)); // through the document, like the editor
        }
        std::fprintf(stdout, "saving %lld\n", static_cast<long long>(g)); // lets the parent sleep until now
        std::fflush(stdout);
        if (!saveProject(project, projectPath, &why)) {
            std::fprintf(stderr, "save child: %s\n", qPrintable(why));
            return 3;
        }
        std::fprintf(stdout, "saved %lld\n", static_cast<long long>(g));
        std::fflush(stdout);
    }
}

/** --autosave-child RECOVERY_DIR PROJECT: opens the project, edits, autosaves, then waits to be killed. */
int runAutosaveChild(const QString &recoveryDir, const QString &projectPath)
{
    AutosaveManager::setRecoveryDirectory(recoveryDir);
    LoadedProject loaded;
    LoadError error;
    if (!loadProject(projectPath, loaded, error)) {
        std::fprintf(stderr, "autosave child: %s\n", qPrintable(error.toString()));
        return 2;
    }
    Project project;
    applyLoadedProject(project, std::move(loaded));
    AutosaveManager autosave(&project);
    autosave.setQuietPeriod(20);
    MotionDocument *doc = project.take(0);
    // The "edits of a session": three new cuts and a label, none saved by the user.
    for (int f : {3, 5, 7})
        if (!doc->insertCut(f).ok())
            return 4;
    if (!doc->setClipLabel(1, QStringLiteral("unsaved edit")).ok())
        return 4;
    QObject::connect(&autosave, &AutosaveManager::saved, [](const QString &file) {
        std::fprintf(stdout, "autosaved %s\n", qPrintable(file));
        std::fflush(stdout);
    });
    QObject::connect(&autosave, &AutosaveManager::failed, [](const QString &message) {
        std::fprintf(stderr, "autosave child: %s\n", qPrintable(message));
        QCoreApplication::exit(5);
    });
    return QCoreApplication::exec(); // until SIGKILL
}

/** Generation of a project file: parses it fully and checks it is exactly version g. */
bool readGeneration(const QString &path, int frameCount, qint64 *g, QString *why)
{
    ProjectData data;
    LoadError error;
    if (!ProjectReader::readFile(path, data, error)) {
        *why = error.toString();
        return false;
    }
    if (data.takes.size() != kTakes) {
        *why = QStringLiteral("%1 takes").arg(data.takes.size());
        return false;
    }
    qint64 first = -1;
    for (const TakeData &t : data.takes) {
    const QString label = t.cuts.clipAttributes(0).label;
    bool ok = false;
    const qint64 found = label.mid(generationLabel(0).size() - 1).toLongLong(&ok);
    if (!label.startsWith(QLatin1String("generation ")) || !ok) {
        *why = QStringLiteral("clip 0 label '%1'").arg(label);
        return false;
    }
    if (t.cuts.cutCount() != expectedCutCount(frameCount, found)) {
        *why = QStringLiteral("generation %1 has %2 cuts, expected %3").arg(found).arg(t.cuts.cutCount()).arg(expectedCutCount(frameCount, found));
        return false;
    }
    const std::vector<Cut> expected = cutsOfGeneration(frameCount, found);
    for (size_t i = 0; i < expected.size(); ++i)
        if (t.cuts.cut(static_cast<int>(i)).frame != expected[i].frame) {
            *why = QStringLiteral("generation %1: cut %2 at %3").arg(found).arg(i).arg(t.cuts.cut(static_cast<int>(i)).frame);
            return false;
        }
    if (first >= 0 && found != first) {
        *why = QStringLiteral("takes of generations %1 and %2 in one file").arg(first).arg(found);
        return false;
    }
    first = found;
    }
    *g = first;
    return true;
}

/**
 * True while the child has a file open in dir other than the project itself: the
 * temporary QSaveFile writes before it renames (or, with O_TMPFILE, links) it over
 * the project. Plain POSIX so that one look costs microseconds, not a QDir listing.
 */
bool savingNow(qint64 pid, const QByteArray &dir, const QByteArray &project)
{
    char fdDir[64];
    std::snprintf(fdDir, sizeof fdDir, "/proc/%lld/fd", static_cast<long long>(pid));
    DIR *d = ::opendir(fdDir);
    if (!d)
        return false;
    bool found = false;
    char path[4096];
    char link[4096];
    while (const dirent *e = ::readdir(d)) {
        if (e->d_name[0] == '.')
            continue;
        std::snprintf(path, sizeof path, "%s/%s", fdDir, e->d_name);
        const ssize_t n = ::readlink(path, link, sizeof link - 1);
        if (n <= 0)
            continue;
        link[n] = 0;
        if (std::strncmp(link, dir.constData(), static_cast<size_t>(dir.size())) == 0 && link[dir.size()] == '/'
            && project != link) {
            found = true;
            break;
        }
    }
    ::closedir(d);
    return found;
}

/** Blocks (without polling) until the child has announced its n-th save with a "saving" line. */
bool waitForSave(QProcess &child, QByteArray &out, int n)
{
    while (out.count("saving ") < n) {
        if (!child.waitForReadyRead(30000))
            return false;
        out += child.readAllStandardOutput();
    }
    return true;
}

/** Polls savingNow() until it equals `state`; false when timeoutMs pass or the child died first. */
bool waitSaving(QProcess &child, const QByteArray &dir, const QByteArray &project, bool state, qint64 timeoutMs,
                qint64 *atNs, const QElapsedTimer &clock)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeoutMs) {
        if (savingNow(child.processId(), dir, project) == state) {
            *atNs = clock.nsecsElapsed();
            return true;
        }
        if (child.state() != QProcess::Running)
            return false;
        ::usleep(100); // fine enough for a window of milliseconds, and leaves the CPU to the child
    }
    return false;
}

/** Last "saved N" line of the child's output so far, or -1. */
qint64 lastSaved(const QByteArray &out)
{
    qint64 last = -1;
    for (const QByteArray &line : out.split('\n'))
        if (line.startsWith("saved "))
            last = line.mid(6).toLongLong();
    return last;
}

} // namespace

class TestCrashSafety : public QObject {
    Q_OBJECT
private slots:
    void killedWhileSavingLeavesOldOrNewVersion();
    void recoveryAfterKilledSessionRestoresEdits();
};

void TestCrashSafety::killedWhileSavingLeavesOldOrNewVersion()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString folder = QFileInfo(dir.path()).canonicalFilePath(); // what /proc/<pid>/fd shows
    const QString project = folder + QStringLiteral("/crash.mocapcut");
    const QByteArray folderBytes = QFile::encodeName(folder);
    const QByteArray projectBytes = QFile::encodeName(project);
    TakeData base;
    QString why;
    QVERIFY2(loadTakeData(takePath(), base, &why), qPrintable(why));
    const int frames = base.take.motion.frameCount();

    const quint32 seed = qEnvironmentVariableIsSet("MOCAPCUT_CRASH_SEED")
        ? quint32(qEnvironmentVariableIntValue("MOCAPCUT_CRASH_SEED")) : 20261213u;
    QRandomGenerator rng(seed);
    const int kills = qEnvironmentVariableIsSet("MOCAPCUT_CRASH_KILLS") ? qEnvironmentVariableIntValue("MOCAPCUT_CRASH_KILLS") : 60;
    qInfo("seed %u, %d kills of a child saving %d x %s", seed, kills, kTakes, qPrintable(QFileInfo(takePath()).fileName()));

    auto startChild = [&](QProcess &child, qint64 first, QByteArray &out) {
        child.setProcessChannelMode(QProcess::SeparateChannels);
        child.start(QCoreApplication::applicationFilePath(),
                    {QStringLiteral("--save-child"), project, takePath(), QString::number(first)});
        if (!child.waitForStarted(10000))
            return false;
        while (!out.contains("ready\n")) {
            if (!child.waitForReadyRead(30000))
                return false;
            out += child.readAllStandardOutput();
        }
        return true;
    };
    QElapsedTimer clock;
    clock.start();

    // Calibration: how long the temporary file of one save stays open on this machine.
    std::vector<qint64> windows;
    qint64 generation = -1; // what the file holds now; -1 = no file yet
    {
        QProcess child;
        QByteArray out;
        QVERIFY2(startChild(child, 0, out), qPrintable(QString::fromLocal8Bit(child.readAllStandardError())));
        for (int i = 0; i < 5; ++i) {
            qint64 opened = 0, closed = 0;
            QVERIFY(waitForSave(child, out, i + 1));
            QVERIFY(waitSaving(child, folderBytes, projectBytes, true, 10000, &opened, clock));
            QVERIFY(waitSaving(child, folderBytes, projectBytes, false, 10000, &closed, clock));
            windows.push_back(closed - opened);
        }
        child.kill();
        QVERIFY(child.waitForFinished(10000));
        out += child.readAllStandardOutput();
        QVERIFY2(readGeneration(project, frames, &generation, &why), qPrintable(why));
    }
    std::sort(windows.begin(), windows.end());
    // The second shortest: windows vary (page cache, fsync), and a kill meant for the write
    // should rarely overshoot it.
    const qint64 window = std::max<qint64>(windows[1], 20000);
    qInfo("write window (temporary file open): kills within %.2f ms; median %.2f ms, min %.2f ms, max %.2f ms",
          window / 1e6, windows[windows.size() / 2] / 1e6, windows.front() / 1e6, windows.back() / 1e6);

    int midWrite = 0;   // killed while the temporary was open and before it replaced the project
    int afterCommit = 0; // killed after the new version was in place (its "saved" line not written yet)
    for (int i = 0; i < kills; ++i) {
        QProcess child;
        QByteArray out;
        QVERIFY2(startChild(child, generation + 1, out), qPrintable(QString::fromLocal8Bit(child.readAllStandardError())));
        // Inside the write of the 1st or 2nd save of this child, at a uniform moment of the window.
        const int saveIndex = int(rng.bounded(1, 3));
        for (int k = 1; k < saveIndex; ++k) {
            qint64 at = 0;
            QVERIFY(waitForSave(child, out, k));
            QVERIFY(waitSaving(child, folderBytes, projectBytes, true, 10000, &at, clock));
            QVERIFY(waitSaving(child, folderBytes, projectBytes, false, 10000, &at, clock));
        }
        qint64 opened = 0;
        QVERIFY(waitForSave(child, out, saveIndex));
        QVERIFY(waitSaving(child, folderBytes, projectBytes, true, 10000, &opened, clock));
        const qint64 delay = qint64(rng.bounded(quint32(window)));
        while (clock.nsecsElapsed() < opened + delay) {
        }
        const bool stillSaving = savingNow(child.processId(), folderBytes, projectBytes);
        ::kill(pid_t(child.processId()), SIGKILL);
        QVERIFY(child.waitForFinished(10000));
        out += child.readAllStandardOutput();
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        QVERIFY2(child.readAllStandardError().isEmpty(), "the child reported an error");

        const qint64 reported = lastSaved(out);
        const QStringList temps = QDir(folder).entryList({QStringLiteral("crash.mocapcut.*")}, QDir::Files | QDir::Hidden);
        for (const QString &tmp : temps) // what a user would see as leftovers; never the project
            QFile::remove(QDir(folder).filePath(tmp));

        const qint64 known = std::max(reported, generation); // last committed one we heard of
        qint64 found = -1;
        if (!QFile::exists(project)) {
            // Killed inside the very first save: only allowed while nothing was ever committed.
            QCOMPARE(generation, qint64(-1));
            QCOMPARE(reported, qint64(-1));
        } else {
            QVERIFY2(readGeneration(project, frames, &found, &why),
                     qPrintable(QStringLiteral("kill %1 (%2 ms into save %3): corrupt project: %4")
                                    .arg(i).arg(delay / 1e6).arg(saveIndex).arg(why)));
            // Old or new: the last committed one we heard of, or the one whose
            // commit() returned just before the kill.
            QVERIFY2(found == known || found == known + 1,
                     qPrintable(QStringLiteral("kill %1: file holds generation %2, expected %3 or %4").arg(i).arg(found).arg(known).arg(known + 1)));
            generation = found;
        }
        if (found == known && stillSaving)
            ++midWrite;
        else
            ++afterCommit;
    }
    qInfo("%d kills: %d inside the write window (old version left), %d after the commit (new version); "
          "generation %lld on disk; %lld ms",
          kills, midWrite, afterCommit, static_cast<long long>(generation), static_cast<long long>(clock.elapsed()));
    QVERIFY(generation > kills / 2); // the children did save
    // 58-60 of 60 on an idle machine; a loaded one (CI neighbours, ASan) delays some kills past
    // the commit. A third mid-write still proves the test hits the write, without flaking.
    QVERIFY2(midWrite * 3 > kills, qPrintable(QStringLiteral("only %1 of %2 kills landed mid-write").arg(midWrite).arg(kills)));
}

void TestCrashSafety::recoveryAfterKilledSessionRestoresEdits()
{
    QTemporaryDir dir;
    QTemporaryDir recovery;
    QVERIFY(dir.isValid() && recovery.isValid());
    AutosaveManager::setRecoveryDirectory(recovery.path());
    const QString project = dir.filePath(QStringLiteral("session.mocapcut"));
    {
        Project p;
        TakeData d;
        QString why;
        QVERIFY2(loadTakeData(takePath(), d, &why), qPrintable(why));
        d.cuts = CutList::fromCuts(d.take.motion.frameCount(), cutsOfGeneration(d.take.motion.frameCount(), 0));
        p.addTake(std::move(d));
        QVERIFY2(saveProject(p, project, &why), qPrintable(why));
    }
    QFile f(project);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray userFile = f.readAll();
    f.close();

    QProcess child;
    child.start(QCoreApplication::applicationFilePath(), {QStringLiteral("--autosave-child"), recovery.path(), project});
    QVERIFY(child.waitForStarted(10000));
    QByteArray out;
    while (!out.contains("autosaved ")) {
        QVERIFY2(child.waitForReadyRead(30000), qPrintable(QString::fromLocal8Bit(child.readAllStandardError())));
        out += child.readAllStandardOutput();
    }
    const qint64 pid = child.processId();
    child.kill();
    QVERIFY(child.waitForFinished(10000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);

    // The user's own file is untouched by autosave.
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), userFile);
    f.close();

    // Next start: the recovery is found (this is the list the editor offers) ...
    const QList<RecoveryInfo> found = AutosaveManager::findRecoveries();
    QCOMPARE(found.size(), 1);
    QCOMPARE(found.first().projectPath, QFileInfo(project).absoluteFilePath());
    QCOMPARE(found.first().pid, pid);
    QCOMPARE(found.first().takeCount, 1);
    // ... and restores the edits, as unsaved changes of the original project.
    Project restored;
    LoadError error;
    QVERIFY2(AutosaveManager::restore(found.first(), restored, error), qPrintable(error.toString()));
    QCOMPARE(restored.path(), QFileInfo(project).absoluteFilePath());
    QVERIFY(restored.isModified());
    QCOMPARE(restored.takeCount(), 1);
    const CutList &cuts = restored.take(0)->cutList();
    const int frames = restored.take(0)->take().motion.frameCount();
    QCOMPARE(cuts.cutCount(), expectedCutCount(frames, 0) + 3);
    QCOMPARE(cuts.cut(0).frame, 3);
    QCOMPARE(cuts.cut(1).frame, 4);
    QCOMPARE(cuts.cut(2).frame, 5);
    QCOMPARE(cuts.cut(3).frame, 7);
    QCOMPARE(cuts.clipAttributes(1).label, QStringLiteral("unsaved edit"));
    // Saving the restored project writes the edits to the user's file and retires the recovery.
    QString why;
    QVERIFY2(saveProject(restored, project, &why), qPrintable(why));
    QVERIFY(!restored.isModified());
    AutosaveManager::removeRecovery(found.first());
    QVERIFY(AutosaveManager::findRecoveries().isEmpty());
}

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    if (args.size() == 5 && args.at(1) == QLatin1String("--save-child"))
        return runSaveChild(args.at(2), args.at(3), args.at(4).toLongLong());
    if (args.size() == 4 && args.at(1) == QLatin1String("--autosave-child"))
        return runAutosaveChild(args.at(2), args.at(3));
    TestCrashSafety tc;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&tc, argc, argv);
}

#include "tst_crashsafety.moc"
