// SPDX-License-Identifier: GPL-3.0-or-later
#include "takeloader.h"

#include "document/project.h"

#include "analysis/detector.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

namespace mocapcut {

namespace {
constexpr char kKeptKey[] = "cache/keptTakes";
constexpr char kBudgetKey[] = "cache/motionBudgetMB";

qint64 motionBytesOf(const MotionDocument *doc)
{
    return static_cast<qint64>(doc->motion().data().size() * sizeof(float));
}

/**
 * The chart of a take from its feature cache: the bone angles, Q and what the take's detector
 * makes of them (the candidates' signal). False with *why when the cache has no features.
 */
bool cachedChart(const TakeData &recorded, const QString &cacheFile, std::shared_ptr<const FeatureSignal> &features,
                 std::shared_ptr<const DetectionOutput> &detection, QString *why)
{
    CachedTake cached;
    if (!readTakeCache(cacheFile, recorded.source.sha256, cacheKeyOf(recorded), CacheFeatures, cached, why) || !cached.features)
        return false;
    features = cached.features;
    if (const Detector *d = Detector::find(recorded.params.method))
        detection = std::make_shared<const DetectionOutput>(d->detect(*features, recorded.params));
    return true;
}
} // namespace

TakeLoader::TakeLoader(Project *project, QObject *parent)
    : QObject(parent), mProject(project), mCancel(std::make_shared<std::atomic<bool>>(false))
{
    connect(&mAnalysis, &QFutureWatcher<CachedProject>::finished, this, &TakeLoader::finishAnalysis);
}

TakeLoader::~TakeLoader()
{
    clear();
}

int TakeLoader::keptTakesSetting() { return std::max(0, QSettings().value(QLatin1String(kKeptKey), 3).toInt()); }
void TakeLoader::setKeptTakesSetting(int takes) { QSettings().setValue(QLatin1String(kKeptKey), std::max(0, takes)); }
int TakeLoader::motionBudgetMbSetting() { return std::max(0, QSettings().value(QLatin1String(kBudgetKey), 1024).toInt()); }
void TakeLoader::setMotionBudgetMbSetting(int megabytes) { QSettings().setValue(QLatin1String(kBudgetKey), std::max(0, megabytes)); }

void TakeLoader::clear()
{
    // Work of the previous project stops (a read in progress checks the flag) and is dropped.
    mCancel->store(true);
    for (QFutureWatcher<Loaded> *w : std::as_const(mLoading)) {
        w->disconnect(this);
        w->waitForFinished();
        delete w;
    }
    mLoading.clear();
    mAnalysis.waitForFinished();
    mCancel = std::make_shared<std::atomic<bool>>(false);
    mCacheFiles.clear();
    mRecent.clear();
    mAnalysed.clear();
}

void TakeLoader::adoptCache(CachedProject cache)
{
    clear();
    mOptions = cache.options;
    mOptions.log = {};
    mCacheDir = cache.cacheDir;
    mProjectDir = QFileInfo(cache.loaded.path).absolutePath();
    for (int i = 0; i < mProject->takeCount() && i < cache.cacheFiles.size(); ++i)
        mCacheFiles.insert(mProject->take(i), cache.cacheFiles[i]);
    if (cache.pending.empty())
        return;
    for (int i : cache.pending)
        mAnalysed << QPointer<MotionDocument>(mProject->take(i));
    const std::shared_ptr<std::atomic<bool>> cancel = mCancel;
    QPointer<TakeLoader> self(this);
    cache.options.log = {};
    mAnalysis.setFuture(QtConcurrent::run([cache = std::move(cache), cancel, self]() mutable {
        analyseCachedTakes(cache, [self](int done, int total, const QString &) {
            QMetaObject::invokeMethod(self, [self, done, total] {
                if (self)
                    emit self->analysisProgress(done, total);
            }, Qt::QueuedConnection);
        }, cancel.get());
        return cache;
    }));
}

void TakeLoader::finishAnalysis()
{
    if (mHolds > 0) {
        QTimer::singleShot(100, this, &TakeLoader::finishAnalysis);
        return;
    }
    // Nothing to apply after clear() (the project was replaced) or a cancelled run.
    if (mAnalysed.isEmpty() || mAnalysis.future().resultCount() == 0)
        return;
    CachedProject done = mAnalysis.result();
    int written = 0;
    // done.loaded.data.takes[i] is the analysed value of project take i (when it is still that take).
    for (const QPointer<MotionDocument> &doc : std::as_const(mAnalysed)) {
        if (!doc)
            continue;
        const int i = mProject->indexOf(doc);
        if (i < 0 || i >= static_cast<int>(done.loaded.data.takes.size()) || done.cacheFiles.value(i).isEmpty())
            continue;
        ++written;
        mCacheFiles.insert(doc, done.cacheFiles[i]);
        // A take the user has not touched gets its analysed source state and frame time; one
        // being read or edited keeps what it has (its own read gives the same).
        if (!doc->isMotionLoaded() && !doc->isModified() && !mLoading.contains(doc))
            doc->adopt(std::move(done.loaded.data.takes[static_cast<size_t>(i)]));
    }
    mAnalysed.clear();
    emit analysisFinished(written);
}

void TakeLoader::show(MotionDocument *doc)
{
    if (!doc || mProject->indexOf(doc) < 0)
        return;
    mRecent.removeAll(QPointer<MotionDocument>(doc));
    mRecent.prepend(QPointer<MotionDocument>(doc));
    applyBudget(doc);
    const QString source = existingSourceOf(mProjectDir, doc->data());
    const QString cacheFile = mCacheFiles.value(doc);
    const bool needsMotion = !doc->isMotionLoaded() && !source.isEmpty() && doc->sourceState() != SourceState::Missing;
    const bool needsCachedFeatures = source.isEmpty() && !doc->features() && !cacheFile.isEmpty();
    if (mLoading.contains(doc) || (!needsMotion && !needsCachedFeatures))
        return;
    if (needsMotion && !doc->features() && !cacheFile.isEmpty() && mHolds == 0) {
        // The chart at once, from the cache (a few hundred KB, a millisecond or two), while the
        // motion is read: the take is not blank for the half second that takes.
        std::shared_ptr<const FeatureSignal> features;
        std::shared_ptr<const DetectionOutput> detection;
        QString why;
        if (cachedChart(doc->data(), cacheFile, features, detection, &why))
            doc->attachFeatures(std::move(features), std::move(detection));
        else
            emit note(QStringLiteral("feature cache %1: %2; the chart waits for the motion").arg(cacheFile, why));
    }
    const TakeData recorded = doc->data(); // no motion: a cheap copy
    const QString dir = mCacheDir;
    const std::shared_ptr<std::atomic<bool>> cancel = mCancel;
    auto *watcher = new QFutureWatcher<Loaded>(this);
    mLoading.insert(doc, watcher);
    QPointer<MotionDocument> guard(doc);
    connect(watcher, &QFutureWatcher<Loaded>::finished, this, [this, guard, watcher] { onLoadFinished(guard, watcher); });
    emit loadingStarted(doc);
    watcher->setFuture(QtConcurrent::run([recorded, source, cacheFile, dir, cancel]() {
        Loaded out;
        if (source.isEmpty()) {
            // A missing source: the chart from the cache (features and the detector's output).
            out.data = recorded;
            out.ok = cachedChart(recorded, cacheFile, out.data.features, out.data.detection, &out.error.message);
            return out;
        }
        const ProgressCallback keepGoing = [cancel](qint64, qint64) { return !cancel->load(); };
        if (!loadSource(source, recorded, out.data, out.error, keepGoing))
            return out;
        out.ok = true;
        if (cacheFile.isEmpty() && !dir.isEmpty()) {
            // Analysed once: a take without a cache gets one now.
            const QString file = cacheFilePath(dir, out.data.source.sha256, cacheKeyOf(out.data));
            if (writeTakeCache(file, out.data, nullptr))
                out.cacheFile = file;
        }
        return out;
    }));
}

void TakeLoader::onLoadFinished(const QPointer<MotionDocument> &doc, QFutureWatcher<Loaded> *watcher)
{
    const QPointer<QFutureWatcher<Loaded>> alive(watcher);
    if (mHolds > 0) {
        // An export reads the takes right now: apply this read afterwards (unless clear() dropped it).
        QTimer::singleShot(100, this, [this, doc, alive] {
            if (alive)
                onLoadFinished(doc, alive);
        });
        return;
    }
    for (auto it = mLoading.begin(); it != mLoading.end();) {
        if (it.value() == watcher)
            it = mLoading.erase(it);
        else
            ++it;
    }
    if (doc)
        finishLoad(doc, watcher);
    watcher->deleteLater();
}

void TakeLoader::finishLoad(MotionDocument *doc, QFutureWatcher<Loaded> *watcher)
{
    if (mProject->indexOf(doc) < 0 || watcher->future().resultCount() == 0)
        return;
    Loaded loaded = watcher->result();
    if (!loaded.ok) {
        if (!loaded.error.cancelled) {
            const QString message = QCoreApplication::translate("TakeLoader", "Cannot read %1: %2")
                                        .arg(doc->name(), loaded.error.message.isEmpty() ? loaded.error.toString() : loaded.error.message);
            emit loadFailed(doc, message);
        }
        return;
    }
    if (!loaded.cacheFile.isEmpty())
        mCacheFiles.insert(doc, loaded.cacheFile);
    TakeData &d = loaded.data;
    if (d.take.motion.frameCount() > 0 && (d.source.state == SourceState::Changed || d.cuts.frameCount() != doc->frameCount())) {
        // The file changed since the project was opened: as Locate does (cuts kept, clamped).
        doc->applyRelocation(std::move(d));
    } else {
        doc->attachContent(std::move(d.take), std::move(d.features), std::move(d.detection), d.featureMessage);
    }
    emit loadingFinished(doc);
    applyBudget(mRecent.isEmpty() ? doc : mRecent.first().data());
}

void TakeLoader::applyBudget(MotionDocument *keep)
{
    mRecent.removeAll(QPointer<MotionDocument>());
    const int kept = keptTakesSetting();
    const qint64 budget = static_cast<qint64>(motionBudgetMbSetting()) * 1024 * 1024;
    qint64 bytes = keep ? motionBytesOf(keep) : 0;
    int count = 0;
    // The shown take always stays; the others, most recent first, while they fit.
    for (const QPointer<MotionDocument> &doc : std::as_const(mRecent)) {
        if (doc == keep || !doc->isMotionLoaded())
            continue;
        const qint64 b = motionBytesOf(doc);
        if (count < kept && bytes + b <= budget) {
            ++count;
            bytes += b;
        } else {
            doc->releaseMotion();
        }
    }
}

qint64 TakeLoader::motionBytes() const
{
    qint64 bytes = 0;
    for (const MotionDocument *doc : mProject->takes())
        bytes += motionBytesOf(doc);
    return bytes;
}

void TakeLoader::waitForLoad(const MotionDocument *doc)
{
    // Held (an export runs): the read would not be applied, so do not wait for it.
    while (mHolds == 0 && mLoading.contains(doc)) {
        mLoading.value(doc)->waitForFinished();
        QCoreApplication::processEvents(); // deliver finished() so the result is applied
    }
}

void TakeLoader::waitForIdle()
{
    while (mHolds == 0 && (!mLoading.isEmpty() || mAnalysis.isRunning())) {
        for (QFutureWatcher<Loaded> *w : std::as_const(mLoading))
            w->waitForFinished();
        mAnalysis.waitForFinished();
        QCoreApplication::processEvents(); // deliver finished() so the results are applied
    }
    QCoreApplication::processEvents();
}

} // namespace mocapcut
