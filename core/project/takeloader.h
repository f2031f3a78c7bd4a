// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "project/projectcache.h"

#include <QFutureWatcher>
#include <QHash>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QString>

#include <atomic>
#include <memory>

namespace mocapcut {

class MotionDocument;
class Project;

/**
 * Lazy takes for the editor. A project opened from its feature caches has takes without
 * motion; TakeLoader reads a take's motion on a worker thread when it is shown, and puts the
 * cached features in at once so the chart is drawn while the motion loads (the takes of a
 * missing source get only those), keeps the last few
 * shown takes in memory within a budget and drops the rest, and analyses the takes without
 * a cache in the background (all cores, cancelled when the project is replaced) so that the
 * library-wide work finds them next time.
 *
 * Settings (QSettings): cache/keptTakes (takes kept besides the shown one, default 3) and
 * cache/motionBudgetMB (default 1024).
 */
class TakeLoader : public QObject {
    Q_OBJECT
public:
    explicit TakeLoader(Project *project, QObject *parent = nullptr);
    ~TakeLoader() override;

    /**
     * Call right after applyLoadedProject(project, cache.loaded): remembers the takes' cache
     * files and starts analysing cache.pending in the background.
     */
    void adoptCache(CachedProject cache);
    /** Cancels the work of the previous project and forgets it (the project is replaced). */
    void clear();
    /**
     * The take the user looks at now: reads what it lacks, then applies the memory budget. A
     * take without features gets its cached ones before this returns (the chart has its curves
     * when it first paints); the motion follows, loadingFinished() says when.
     */
    void show(MotionDocument *doc);

    bool isLoading(const MotionDocument *doc) const { return mLoading.contains(doc); }
    bool isAnalysing() const { return mAnalysis.isRunning(); }
    /** Bytes of motion held by the project's takes now. */
    qint64 motionBytes() const;
    /** Blocks until the read of doc (if one runs) finished and was applied (export of a take just shown). */
    void waitForLoad(const MotionDocument *doc);
    /** Blocks until every running read and the analysis finished (tests, benchmarks). */
    void waitForIdle();

    /**
     * While a Hold exists, finished reads and analyses wait to be applied, so that a worker
     * (an export) may read the project's takes and cut lists without them changing.
     */
    class Hold {
    public:
        explicit Hold(TakeLoader *loader) : mLoader(loader) { ++mLoader->mHolds; }
        ~Hold() { --mLoader->mHolds; }
        Hold(const Hold &) = delete;
        Hold &operator=(const Hold &) = delete;
    private:
        TakeLoader *mLoader;
    };

    static int keptTakesSetting();
    static void setKeptTakesSetting(int takes);
    static int motionBudgetMbSetting();
    static void setMotionBudgetMbSetting(int megabytes);

signals:
    void loadingStarted(MotionDocument *doc);
    void loadingFinished(MotionDocument *doc);
    /** Translated, for the status bar. */
    void loadFailed(MotionDocument *doc, const QString &message);
    void analysisProgress(int done, int total);
    void analysisFinished(int cachesWritten);
    /** Untranslated notes for the log (a stale or broken cache being rebuilt). */
    void note(const QString &text);

private:
    struct Loaded {
        bool ok = false;
        TakeData data;      ///< with the take (or, for a missing source, the cached features)
        QString cacheFile;  ///< written when the take had none
        LoadError error;
    };
    void onLoadFinished(const QPointer<MotionDocument> &doc, QFutureWatcher<Loaded> *watcher);
    void finishLoad(MotionDocument *doc, QFutureWatcher<Loaded> *watcher);
    void finishAnalysis();
    void applyBudget(MotionDocument *keep);

    Project *mProject;
    ProjectCacheOptions mOptions;
    QString mCacheDir;
    QString mProjectDir;
    QHash<const MotionDocument *, QString> mCacheFiles;
    QList<QPointer<MotionDocument>> mRecent;  ///< most recently shown first
    QHash<const MotionDocument *, QFutureWatcher<Loaded> *> mLoading;
    std::shared_ptr<std::atomic<bool>> mCancel;
    QFutureWatcher<CachedProject> mAnalysis;
    QList<QPointer<MotionDocument>> mAnalysed; ///< the pending takes being analysed, in order
    int mHolds = 0;
};

} // namespace mocapcut
