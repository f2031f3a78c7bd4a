// SPDX-License-Identifier: GPL-3.0-or-later
// Runs every libFuzzer target's entry point (tests/fuzz/fuzz_*.cpp, compiled here
// as plain functions) over its seed corpus and every file of tests/data/broken
// and tests/data/projects, so CI replays the fuzz findings without clang. A
// crash, a sanitizer report (in the ASan build) or a violated invariant (the
// targets trap) fails the test.
#define MOCAPCUT_FUZZ_ENTRY mocapcutFuzzBvh
#include "../fuzz/fuzz_bvh.cpp"
#undef MOCAPCUT_FUZZ_ENTRY
#define MOCAPCUT_FUZZ_ENTRY mocapcutFuzzAsfAmc
#include "../fuzz/fuzz_asfamc.cpp"
#undef MOCAPCUT_FUZZ_ENTRY
#define MOCAPCUT_FUZZ_ENTRY mocapcutFuzzProject
#include "../fuzz/fuzz_project.cpp"
#undef MOCAPCUT_FUZZ_ENTRY
#define MOCAPCUT_FUZZ_ENTRY mocapcutFuzzAssimp
#include "../fuzz/fuzz_assimp.cpp"
#undef MOCAPCUT_FUZZ_ENTRY
#define MOCAPCUT_FUZZ_ENTRY mocapcutFuzzFeatureCache
#include "../fuzz/fuzz_featurecache.cpp"
#undef MOCAPCUT_FUZZ_ENTRY

#include "io/assimpimportprocess.h"

#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QtTest>
#include "filebytes.h"
#include "timelimits.h"

using FuzzEntry = int (*)(const uint8_t *, size_t);

class TestFuzzRegression : public QObject {
    Q_OBJECT
private slots:
    void replay_data();
    void replay();
    void corporaAreThere();
    void assimpCrashesCostOnlyTheirImport();

private:
    static QStringList filesIn(const QString &dir)
    {
        QStringList out;
        QDirIterator it(dir, QDir::Files);
        while (it.hasNext())
            out << it.next();
        out.sort();
        return out;
    }
    static QString data(const QString &rel) { return QStringLiteral(MOCAPCUT_TEST_DATA_DIR "/") + rel; }
    static QString fuzz(const QString &rel) { return QStringLiteral(MOCAPCUT_SOURCE_DIR "/tests/fuzz/") + rel; }
};

void TestFuzzRegression::replay_data()
{
    QTest::addColumn<int>("target");      // 0 bvh, 1 asf/amc, 2 project, 3 assimp, 4 feature cache
    QTest::addColumn<QByteArray>("input");

    // broken/limits: the resource-limit regressions (NUL bytes, long lines).
    const QStringList broken = filesIn(data(QStringLiteral("broken"))) + filesIn(data(QStringLiteral("broken/limits")));
    const QStringList projects = filesIn(data(QStringLiteral("projects")));
    const QByteArray goodAsf = mocapcut::testing::fileBytes(data(QStringLiteral("cmu/asf_amc/02.asf")));
    const QByteArray goodAmc = mocapcut::testing::fileBytes(data(QStringLiteral("cmu/asf_amc/02_01.amc")));
    const QByteArray sep(mocapcut_fuzz_asfamc::kSeparator);

    auto add = [](int target, const QString &path, const QByteArray &bytes) {
        static const char *names[] = {"bvh", "asfamc", "project", "assimp", "featurecache"};
        const QByteArray tag = QByteArray(names[target]) + ':' + QFileInfo(path).fileName().toUtf8();
        QTest::newRow(tag.constData()) << target << bytes;
    };
    // Every corpus seed goes to its own target.
    for (const QString &f : filesIn(fuzz(QStringLiteral("corpus/bvh"))))
        add(0, f, mocapcut::testing::fileBytes(f));
    for (const QString &f : filesIn(fuzz(QStringLiteral("corpus/asfamc"))))
        add(1, f, mocapcut::testing::fileBytes(f));
    for (const QString &f : filesIn(fuzz(QStringLiteral("corpus/project"))))
        add(2, f, mocapcut::testing::fileBytes(f));
    for (const QString &f : filesIn(fuzz(QStringLiteral("corpus/assimp"))))
        add(3, f, mocapcut::testing::fileBytes(f));
    for (const QString &f : filesIn(fuzz(QStringLiteral("corpus/featurecache")))) {
        const QByteArray bytes = mocapcut::testing::fileBytes(f);
        add(4, f, bytes);
        // Every cut of a good file (truncations) and a byte flipped in each part.
        for (qsizetype n = 0; n < bytes.size(); n += std::max<qsizetype>(1, bytes.size() / 61))
            add(4, f + QStringLiteral("+truncated%1").arg(n), bytes.left(n));
        for (qsizetype at = 0; at < bytes.size(); at += std::max<qsizetype>(1, bytes.size() / 37)) {
            QByteArray flipped = bytes;
            flipped[at] = char(flipped[at] ^ 0x5a);
            add(4, f + QStringLiteral("+flip%1").arg(at), flipped);
        }
    }
    // Every broken file goes to every target (all of them must survive any bytes);
    // AMC files are also paired with the good skeleton so their motion is parsed.
    for (const QString &f : broken + projects) {
        const QByteArray bytes = mocapcut::testing::fileBytes(f);
        add(0, f, bytes);
        add(1, f, bytes);
        if (f.endsWith(QLatin1String(".amc")))
            add(1, f + QStringLiteral("+02.asf"), goodAsf + sep + bytes);
        if (f.endsWith(QLatin1String(".asf")))
            add(1, f + QStringLiteral("+02_01.amc"), bytes + sep + goodAmc);
        add(2, f, bytes);
        // Assimp is told to expect the file's own format (its extension) and, through the
        // first byte of the broken file itself, some other one.
        static const QStringList formats{QStringLiteral("fbx"), QStringLiteral("glb"), QStringLiteral("gltf"), QStringLiteral("dae")};
        const int own = int(formats.indexOf(QFileInfo(f).suffix().toLower()));
        if (own >= 0)
            add(3, f + QStringLiteral("+hint"), QByteArray(1, char('0' + own)) + bytes);
        add(3, f, bytes);
        add(4, f, bytes);
    }
}

void TestFuzzRegression::replay()
{
    QFETCH(int, target);
    QFETCH(QByteArray, input);
    static const FuzzEntry entries[] = {mocapcutFuzzBvh, mocapcutFuzzAsfAmc, mocapcutFuzzProject, mocapcutFuzzAssimp,
                                        mocapcutFuzzFeatureCache};
    QElapsedTimer timer;
    timer.start();
    // libFuzzer hands the target exactly size bytes with no terminator; so do we
    // (a heap copy of exactly that size, so ASan catches a read past the end).
    std::unique_ptr<uint8_t[]> exact(new uint8_t[size_t(std::max<qsizetype>(input.size(), 1))]);
    std::memcpy(exact.get(), input.constData(), size_t(input.size()));
    QCOMPARE(entries[target](exact.get(), size_t(input.size())), 0);
    // libFuzzer's default -timeout is 1200 s; we hold the readers to far less.
    QVERIFY2(timer.elapsed() < mocapcut::testing::timeLimitMs(5000), qPrintable(QStringLiteral("took %1 ms").arg(timer.elapsed())));
}

void TestFuzzRegression::corporaAreThere()
{
    // An empty glob would make replay() pass vacuously.
    QVERIFY(filesIn(fuzz(QStringLiteral("corpus/bvh"))).size() >= 10);
    QVERIFY(filesIn(fuzz(QStringLiteral("corpus/asfamc"))).size() >= 10);
    QVERIFY(filesIn(fuzz(QStringLiteral("corpus/assimp"))).size() >= 4);
    QVERIFY(filesIn(fuzz(QStringLiteral("corpus/featurecache"))).size() >= 2);
    QVERIFY(filesIn(data(QStringLiteral("broken"))).size() >= 50);
    QVERIFY(filesIn(data(QStringLiteral("broken/limits"))).size() >= 2);
    QVERIFY(filesIn(data(QStringLiteral("projects"))).size() >= 20);
}

/**
 * The inputs fuzz_assimp found that crash, abort or hang Assimp itself (tests/fuzz/triage.py
 * sorted them out; they are never fed to Assimp in this process). Through the import helper each
 * costs only its import: a failed read with a message, never a crash of ours.
 */
void TestFuzzRegression::assimpCrashesCostOnlyTheirImport()
{
#ifndef MOCAPCUT_IMPORT_PATH
    QSKIP("built without the import helper");
#else
    const QStringList files = filesIn(fuzz(QStringLiteral("assimp-crashes")));
    QVERIFY(!files.isEmpty());
    // In the ASan build the helper is instrumented too: ASan would catch Assimp's SEGV, print
    // its report and exit 1, where a release helper dies of the signal. Let the signal through,
    // so both builds see what a user's helper does (the variable means nothing without ASan).
    const QByteArray asanOptions = qgetenv("ASAN_OPTIONS");
    qputenv("ASAN_OPTIONS", asanOptions + (asanOptions.isEmpty() ? "" : ":") + "handle_segv=0:handle_sigbus=0:handle_abort=0");
    const auto restore = qScopeGuard([&] { qputenv("ASAN_OPTIONS", asanOptions); });
    for (const QString &f : files) {
        mocapcut::Take take;
        mocapcut::LoadError error;
        const bool ok = mocapcut::AssimpImportProcess::readFile(QStringLiteral(MOCAPCUT_IMPORT_PATH), f, take, error, {}, {}, {},
                                                                mocapcut::testing::timeLimitMs(20000));
        QVERIFY2(!ok, qPrintable(f));
        QVERIFY2(!error.message.isEmpty(), qPrintable(f));
        if (QFileInfo(f).fileName().startsWith(QLatin1String("crash-")))
            QVERIFY2(error.message.contains(QLatin1String("crashed while reading")), qPrintable(f + QLatin1String(": ") + error.message));
    }
#endif
}

QTEST_GUILESS_MAIN(TestFuzzRegression)
#include "tst_fuzzregression.moc"
