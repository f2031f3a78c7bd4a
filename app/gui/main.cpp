// SPDX-License-Identifier: GPL-3.0-or-later
// The MocapCut editor: parses the command line, sets up the application and
// opens the files it was given. Everything else lives in mocapcut_ui.
#include "buildinfo.h"
#include "document/project.h"
#include "document/motiondocument.h"
#include "project/projectprefetch.h"
#include "project/takecache.h"
#include "project/takeloader.h"
#include "io/assimpimportprocess.h"
#include "io/takeformat.h"
#include "groundtruth/groundtruthcontroller.h"
#include "i18n/translationmanager.h"
#include "theme.h"
#include "window/documentcontroller.h"
#include "panels/takesview.h"
#include "window/mainwindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QSettings>
#include <QTimer>

#include <cstdio>

#include <sys/resource.h>

namespace {

/** True for the options that only print text, so that they work without a display (over ssh, in scripts). */
bool onlyPrints(int argc, char *argv[])
{
    for (int i = 1; i < argc; ++i) {
        const QByteArray a(argv[i]);
        if (a == "-h" || a == "--help" || a == "--help-all" || a == "-v" || a == "--version" || a == "-?")
            return true;
    }
    return false;
}

long peakMegabytes()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024;
}

/** User + system time of the process so far (every thread), in ms: what to compare on a shared machine. */
long long cpuMilliseconds()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto ms = [](const timeval &t) { return static_cast<long long>(t.tv_sec) * 1000 + t.tv_usec / 1000; };
    return ms(usage.ru_utime) + ms(usage.ru_stime);
}

/**
 * The rest of the open benchmark: switching to takes spread over the project (the chart from
 * the feature cache once the event loop is back, then the motion), and the Takes panel's
 * filter over every take (a label, a state, cleared again).
 */
void reportSwitchAndFilter(mocapcut::MainWindow &window)
{
    mocapcut::DocumentController *documents = window.documents();
    mocapcut::Project *project = documents->project();
    const int n = project->takeCount();
    for (int i : {n / 4, n / 2, (3 * n) / 4, n - 1}) {
        mocapcut::MotionDocument *doc = project->take(i);
        if (!doc || doc == documents->currentDocument())
            continue;
        QElapsedTimer t;
        t.start();
        documents->setCurrentDocument(doc);
        QCoreApplication::processEvents();
        const qint64 chart = t.elapsed();
        documents->takeLoader()->waitForIdle();
        QCoreApplication::processEvents();
        std::fprintf(stderr, "switch to %s: chart %s after %lld ms, motion shown after %lld ms\n", qPrintable(doc->name()),
                     doc->features() ? "drawn" : "EMPTY", static_cast<long long>(chart), static_cast<long long>(t.elapsed()));
    }
    for (const QString &text : {QStringLiteral("JumpJack"), QStringLiteral("uncurated"), QString()}) {
        QElapsedTimer t;
        t.start();
        window.takesView()->setFilterText(text);
        std::fprintf(stderr, "filter \"%s\" over %d takes: %d shown in %.1f ms\n", qPrintable(text), n,
                     window.takesView()->model()->rowCount(), double(t.nsecsElapsed()) / 1e6);
    }
    std::fprintf(stderr, "after switching and filtering, peak %ld MB\n", peakMegabytes());
}

/**
 * MOCAPCUT_OPEN_BENCHMARK=1 (scripts/bench-library.sh): prints when the window is usable
 * after opening the files (the event loop is back) and the CPU time used by then, whether the first take's chart is drawn
 * by then, and when its motion is in, with the peak memory; then switches takes and filters
 * (reportSwitchAndFilter()), then quits.
 */
void reportOpenBenchmark(mocapcut::MainWindow &window, const QElapsedTimer &sinceStart, qint64 openStartedMs)
{
    QTimer::singleShot(0, &window, [&window, &sinceStart, openStartedMs] {
        const qint64 usable = sinceStart.elapsed();
        std::fprintf(stderr, "usable %lld ms after the open began (%lld ms after start-up, %lld ms of CPU), peak %ld MB\n",
                     static_cast<long long>(usable - openStartedMs), static_cast<long long>(usable), cpuMilliseconds(),
                     peakMegabytes());
        const mocapcut::MotionDocument *doc = window.documents()->currentDocument();
        if (doc && !doc->isMotionLoaded())
            std::fprintf(stderr, "first take's chart %s while its motion loads\n",
                         doc->features() ? "drawn from the feature cache" : "EMPTY");
        window.documents()->takeLoader()->waitForIdle();
        const qint64 shown = sinceStart.elapsed();
        std::fprintf(stderr, "first take's motion shown %lld ms after the open began, peak %ld MB\n",
                     static_cast<long long>(shown - openStartedMs), peakMegabytes());
        reportSwitchAndFilter(window);
        QCoreApplication::quit();
    });
}

/**
 * MOCAPCUT_EXPORT_BENCHMARK=DIR (docs/PERFORMANCE.md): once the project is open, Export All
 * Takes into DIR without the questions, print the time and the peak memory, then quit.
 */
void runExportBenchmark(mocapcut::MainWindow &window, const QString &outDir)
{
    QTimer::singleShot(0, &window, [&window, outDir] {
        mocapcut::DocumentController *documents = window.documents();
        documents->setInteractive(false);
        QElapsedTimer timer;
        timer.start();
        const long before = peakMegabytes();
        const bool ok = documents->exportProject(outDir);
        std::fprintf(stderr, "export of %d take(s) %s in %lld ms, peak %ld MB (%ld MB before the export)\n",
                     documents->project()->takeCount(), ok ? "written" : "FAILED", static_cast<long long>(timer.elapsed()),
                     peakMegabytes(), before);
        QCoreApplication::quit();
    });
}

} // namespace

int main(int argc, char *argv[])
{
    QElapsedTimer sinceStart;
    sinceStart.start();
    if (onlyPrints(argc, argv) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("MocapCut"));
    QApplication::setOrganizationDomain(QStringLiteral("mocapcut.github.io"));
    QApplication::setApplicationName(QStringLiteral("MocapCut"));
    QApplication::setApplicationDisplayName(QStringLiteral("MocapCut"));
    QApplication::setApplicationVersion(mocapcut::BuildInfo::versionLine());
    QApplication::setDesktopFileName(QStringLiteral("io.github.mocapcut.MocapCut"));

    // Installed before the first translated string (the --help text below). --lang applies to
    // this session only; View > Language changes and remembers the choice.
    mocapcut::TranslationManager translations;
    translations.setLanguage(mocapcut::TranslationManager::startupLanguage(
        mocapcut::TranslationManager::languageFromArguments(QCoreApplication::arguments())));
    // A file that crashes or hangs Assimp must cost only its import, not the editor.
    mocapcut::AssimpImportProcess::useHelperBesideApplication();

    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "main", "Interactive segmentation of motion-capture takes into clips."));
    parser.addHelpOption();
    parser.addVersionOption();
    QCommandLineOption langOption(QStringLiteral("lang"),
                                  QCoreApplication::translate("main", "User interface language (e.g. en, zh_CN)."),
                                  QCoreApplication::translate("main", "language"));
    parser.addOption(langOption);
    QCommandLineOption groundTruthOption(QStringLiteral("ground-truth"),
                                         QCoreApplication::translate("main", "Ground-truth JSON of the take opened first (true cuts and scores)."),
                                         QCoreApplication::translate("main", "file"));
    parser.addOption(groundTruthOption);
    parser.addPositionalArgument(QStringLiteral("files"),
                                 QCoreApplication::translate("main", "Takes (%1) or a project (.mocapcut) to open.").arg(mocapcut::takeSuffixList()),
                                 QStringLiteral("[files...]"));
    parser.process(app);

    const QStringList files = parser.positionalArguments();
    // The first project on the command line is read on a worker thread while the window is
    // built and shown: both take a few hundred milliseconds for a large library.
    std::unique_ptr<mocapcut::ProjectPrefetch> prefetch;
    for (const QString &f : files)
        if (mocapcut::DocumentController::isProjectPath(f)) {
            mocapcut::ProjectCacheOptions options;
            options.location = mocapcut::cacheLocationSetting();
            prefetch = std::make_unique<mocapcut::ProjectPrefetch>(f, options);
            break;
        }

    mocapcut::applyEditorTheme(app);
    mocapcut::MainWindow window;
    window.documents()->setPrefetch(std::move(prefetch));
    window.show();
    const QString groundTruth = parser.value(groundTruthOption);
    const bool benchmark = qEnvironmentVariableIntValue("MOCAPCUT_OPEN_BENCHMARK") == 1;
    const QString exportBenchmark = qEnvironmentVariable("MOCAPCUT_EXPORT_BENCHMARK");
    if (!files.isEmpty())
        QTimer::singleShot(0, &window, [&window, files, groundTruth, benchmark, exportBenchmark, &sinceStart] {
            const qint64 openStarted = sinceStart.elapsed();
            // Opening runs a modal progress loop, so the take is current once openPaths returns.
            if (window.openPaths(files) && !groundTruth.isEmpty())
                window.groundTruth()->importFile(groundTruth);
            if (benchmark)
                reportOpenBenchmark(window, sinceStart, openStarted);
            else if (!exportBenchmark.isEmpty())
                runExportBenchmark(window, exportBenchmark);
        });
    return app.exec();
}
