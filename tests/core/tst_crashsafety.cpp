// Crash safety of project saving and autosave (issue 8).
//
// The test binary doubles as the child process: started with --save-child it
// saves a project over and over through the real ProjectWriter/QSaveFile; with
// --autosave-child it edits a project and lets AutosaveManager write a recovery.
// The parent kills the child with SIGKILL (QProcess::kill) at random, seeded
// moments and checks what is left on disk.
#include "document/autosavemanager.h"
#include "document/motiondocument.h"
#include "document/project.h"
#include "io/projectloader.h"
#include "io/projectreader.h"
#include "io/projectwriter.h"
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

#include <cstdio>

using namespace mocapcut;

namespace {

constexpr int kSpacing = 4;        ///< base cuts every kSpacing frames
constexpr int kCycle = 1000;       ///< generations wrap so the extra cuts stay inside the take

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
        TakeData d = base;
        d.cuts = CutList::fromCuts(frames, cutsOfGeneration(frames, g));
        project.addTake(std::move(d));
        project.take(0)->setClipLabel(0, generationLabel(g)); // through the document, like the editor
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
    if (data.takes.size() != 1) {
        *why = QStringLiteral("%1 takes").arg(data.takes.size());
        return false;
    }
    const TakeData &t = data.takes.front();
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
    *g = found;
    return true;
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
    const QString project = dir.filePath(QStringLiteral("crash.mocapcut"));
    TakeData base;
    QString why;
    QVERIFY2(loadTakeData(takePath(), base, &why), qPrintable(why));
    const int frames = base.take.motion.frameCount();

    const quint32 seed = qEnvironmentVariableIsSet("MOCAPCUT_CRASH_SEED")
        ? quint32(qEnvironmentVariableIntValue("MOCAPCUT_CRASH_SEED")) : 20261213u;
    QRandomGenerator rng(seed);
    const int kills = qEnvironmentVariableIsSet("MOCAPCUT_CRASH_KILLS") ? qEnvironmentVariableIntValue("MOCAPCUT_CRASH_KILLS") : 60;
    qInfo("seed %u, %d kills of a child saving %s", seed, kills, qPrintable(QFileInfo(takePath()).fileName()));

    qint64 generation = -1;      // what the file holds now; -1 = no file yet
    int midWrite = 0;            // kills that left a QSaveFile temporary behind
    int savesTotal = 0;
    QElapsedTimer total;
    total.start();
    for (int i = 0; i < kills; ++i) {
        QProcess child;
        child.setProcessChannelMode(QProcess::SeparateChannels);
        child.start(QCoreApplication::applicationFilePath(),
                    {QStringLiteral("--save-child"), project, takePath(), QString::number(generation + 1)});
        QVERIFY2(child.waitForStarted(10000), qPrintable(child.errorString()));
        QByteArray out;
        while (!out.contains("ready\n")) {
            QVERIFY2(child.waitForReadyRead(30000), qPrintable(QString::fromLocal8Bit(child.readAllStandardError())));
            out += child.readAllStandardOutput();
        }
        // Kill somewhere in the first few saves: before the first, inside one, between two.
        const int delayMs = rng.bounded(0, 120);
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < delayMs) {
            child.waitForReadyRead(qMax<qint64>(1, delayMs - t.elapsed()));
            out += child.readAllStandardOutput();
        }
        child.kill(); // SIGKILL
        QVERIFY(child.waitForFinished(10000));
        out += child.readAllStandardOutput();
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        QVERIFY2(child.readAllStandardError().isEmpty(), "the child reported an error");

        const qint64 reported = lastSaved(out);
        if (reported >= 0)
            savesTotal += int(reported - generation);
        const QStringList temps = QDir(dir.path()).entryList({QStringLiteral("crash.mocapcut.*")}, QDir::Files | QDir::Hidden);
        if (!temps.isEmpty())
            ++midWrite;
        for (const QString &tmp : temps) // what a user would see as leftovers; never the project
            QFile::remove(dir.filePath(tmp));

        if (!QFile::exists(project)) {
            // Killed before its first commit: only allowed while nothing was ever committed.
            QCOMPARE(generation, qint64(-1));
            QCOMPARE(reported, qint64(-1));
            continue;
        }
        qint64 found = -1;
        QVERIFY2(readGeneration(project, frames, &found, &why),
                 qPrintable(QStringLiteral("kill %1 (after %2 ms): corrupt project: %3").arg(i).arg(delayMs).arg(why)));
        // Old or new: the last committed one we heard of, or the one whose
        // commit() returned just before the kill (its "saved" line not written yet).
        const qint64 known = std::max(reported, generation);
        QVERIFY2(found == known || found == known + 1,
                 qPrintable(QStringLiteral("kill %1: file holds generation %2, expected %3 or %4").arg(i).arg(found).arg(known).arg(known + 1)));
        generation = found;
    }
    qInfo("%d kills, %d saves committed, %d kills left a QSaveFile temporary (killed mid-write), %lld ms",
          kills, savesTotal, midWrite, static_cast<long long>(total.elapsed()));
    QVERIFY(generation > 0);      // the children did save
    QVERIFY(savesTotal >= kills / 2);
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
