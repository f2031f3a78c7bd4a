#include "projectcache.h"

#include "io/projectreader.h"
#include "io/sha256.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QMutex>
#include <QThread>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentMap>

#include <numeric>

namespace mocapcut {

namespace {

void note(const ProjectCacheOptions &options, const QString &text)
{
    if (options.log)
        options.log(text);
}

} // namespace

QString existingSourceOf(const QString &projectDir, const TakeData &recorded)
{
    QStringList candidates;
    if (!recorded.source.relativePath.isEmpty())
        candidates << QDir::cleanPath(QDir(projectDir).absoluteFilePath(recorded.source.relativePath));
    if (!recorded.source.absolutePath.isEmpty() && !candidates.contains(recorded.source.absolutePath))
        candidates << recorded.source.absolutePath;
    for (const QString &p : std::as_const(candidates))
        if (QFileInfo(p).isFile())
            return p;
    return {};
}

namespace {

QString existingSource(const QString &projectDir, const TakeData &recorded)
{
    return existingSourceOf(projectDir, recorded);
}

QString missingMessage(const TakeData &recorded)
{
    return QCoreApplication::translate("ProjectLoader", "%1 was not found; its cuts are kept. Use Locate\u2026 to point to the file.")
        .arg(QDir::toNativeSeparators(recorded.source.absolutePath));
}

/** The header of a cache file, or false with the reason noted (a file that is not there is not worth a note). */
bool header(const CachedProject &p, const QString &file, const QByteArray &sha, const QByteArray &key, CachedTake &out)
{
    if (!QFileInfo::exists(file))
        return false;
    QString why;
    if (readTakeCache(file, sha, key, CacheHeaderOnly, out, &why))
        return true;
    note(p.options, QStringLiteral("feature cache %1: %2; it will be rebuilt").arg(QDir::toNativeSeparators(file), why));
    return false;
}

bool stampMatches(const FeatureCacheHeader &h, const QString &source)
{
    qint64 size = -1, modified = -1;
    return sourceStamp(source, size, modified) && QFileInfo(h.sourcePath) == QFileInfo(source) && size == h.sourceSize
        && modified == h.sourceModifiedMs;
}

} // namespace

bool openCachedProject(const QString &path, const ProjectCacheOptions &options, CachedProject &out, LoadError &error)
{
    out = CachedProject();
    out.options = options;
    LoadedProject &loaded = out.loaded;
    loaded.path = QFileInfo(path).absoluteFilePath();
    if (!ProjectReader::readFile(loaded.path, loaded.data, error))
        return false;
    out.cacheDir = featureCacheDir(loaded.path, options.location);
    const QString dir = QFileInfo(loaded.path).absolutePath();
    const int count = static_cast<int>(loaded.data.takes.size());
    for (int i = 0; i < count; ++i) {
        TakeData &recorded = loaded.data.takes[static_cast<size_t>(i)];
        const QString source = existingSource(dir, recorded);
        const QByteArray key = cacheKeyOf(recorded);
        CachedTake cached;
        QString file;
        QByteArray sha;
        QString tried;      // the file looked at first, and whether its header was good
        bool triedGood = false;
        if (!options.rebuild && !recorded.source.sha256.isEmpty()) {
            const QString f = cacheFilePath(out.cacheDir, recorded.source.sha256, key);
            tried = f;
            triedGood = header(out, f, recorded.source.sha256, key, cached);
            if (triedGood) {
                if (source.isEmpty() || stampMatches(cached.header, source)) {
                    file = f;
                    sha = recorded.source.sha256;
                }
            }
        }
        if (!options.rebuild && file.isEmpty() && !source.isEmpty()) {
            // Touched, copied or changed: hashing is ~100x cheaper than parsing.
            sha = sha256OfFile(source);
            const QString f = sha.isEmpty() ? QString() : cacheFilePath(out.cacheDir, sha, key);
            if (!f.isEmpty() && (f == tried ? triedGood : header(out, f, sha, key, cached))) {
                QString why;
                if (!restampTakeCache(f, source, &why))
                    note(options, QStringLiteral("feature cache %1: cannot record the new time of %2: %3").arg(f, source, why));
                file = f;
            }
        }
        if (!file.isEmpty() && !source.isEmpty()) {
            TakeData d = takeWithSource(recorded, source, sha, cached.header.frameCount);
            d.frameTime = cached.header.frameTime;
            d.featureMessage = cached.header.featureMessage;
            if (d.source.state == SourceState::Changed)
                loaded.warnings << d.source.stateMessage;
            recorded = std::move(d);
        } else if (source.isEmpty()) {
            recorded.source.state = SourceState::Missing;
            recorded.source.stateMessage = missingMessage(recorded);
            loaded.warnings << recorded.source.stateMessage;
            if (!file.isEmpty()) {
                recorded.frameTime = cached.header.frameTime;
                recorded.featureMessage = cached.header.featureMessage;
            }
        } else {
            out.pending.push_back(i);
        }
        recorded.featureCacheFile = file;
        out.cacheFiles << file;
    }
    return true;
}

int analyseCachedTakes(CachedProject &project, const CacheProgress &progress, const std::atomic<bool> *cancel)
{
    if (project.pending.empty())
        return 0;
    QThreadPool pool;
    pool.setMaxThreadCount(project.options.jobs > 0 ? project.options.jobs : std::max(1, QThread::idealThreadCount()));
    const QString dir = QFileInfo(project.loaded.path).absolutePath();
    struct Result {
        bool done = false;
        bool written = false;
        TakeData data;
        QString file;
        QString warning;
        QString note;
    };
    std::vector<Result> results(project.pending.size());
    std::vector<int> order(project.pending.size());
    std::iota(order.begin(), order.end(), 0);
    QMutex progressMutex;
    int done = 0;
    const int total = static_cast<int>(order.size());
    QtConcurrent::blockingMap(&pool, order, [&](int slot) {
        if (cancel && cancel->load())
            return;
        Result &r = results[static_cast<size_t>(slot)];
        const TakeData &recorded = project.loaded.data.takes[static_cast<size_t>(project.pending[static_cast<size_t>(slot)])];
        const QString source = existingSource(dir, recorded);
        TakeData fresh;
        LoadError e;
        const ProgressCallback keepGoing = [cancel](qint64, qint64) { return !(cancel && cancel->load()); };
        if (loadSource(source, recorded, fresh, e, keepGoing)) {
            r.file = cacheFilePath(project.cacheDir, fresh.source.sha256, cacheKeyOf(fresh));
            QString why;
            r.written = writeTakeCache(r.file, fresh, &why);
            if (!r.written) {
                r.note = QStringLiteral("cannot write the feature cache of %1: %2").arg(source, why);
                r.file.clear();
            }
            if (fresh.source.state == SourceState::Changed)
                r.warning = fresh.source.stateMessage;
            // The cache holds what the library needs; the motion is read again when the take is shown.
            fresh.take = Take();
            fresh.features.reset();
            fresh.detection.reset();
            r.data = std::move(fresh);
            r.done = true;
        } else if (!e.cancelled) {
            r.data = recorded;
            r.data.source.state = SourceState::Missing;
            r.data.source.stateMessage = QCoreApplication::translate("ProjectLoader", "%1 cannot be read: %2")
                                             .arg(QDir::toNativeSeparators(recorded.source.absolutePath), e.toString());
            r.warning = r.data.source.stateMessage;
            r.done = true;
        }
        if (r.done && progress) {
            QMutexLocker lock(&progressMutex);
            progress(++done, total, recorded.name);
        }
    });
    int written = 0;
    std::vector<int> still;
    for (size_t s = 0; s < results.size(); ++s) {
        Result &r = results[s];
        const int index = project.pending[s];
        if (!r.done) {
            still.push_back(index);
            continue;
        }
        if (!r.note.isEmpty())
            note(project.options, r.note);
        if (!r.warning.isEmpty())
            project.loaded.warnings << r.warning;
        written += r.written ? 1 : 0;
        r.data.featureCacheFile = r.file;
        project.loaded.data.takes[static_cast<size_t>(index)] = std::move(r.data);
        project.cacheFiles[index] = r.file;
    }
    project.pending = std::move(still);
    return written;
}

bool loadCachedProject(const QString &path, const ProjectCacheOptions &options, CachedProject &out, LoadError &error,
                       const CacheProgress &progress)
{
    if (!openCachedProject(path, options, out, error))
        return false;
    analyseCachedTakes(out, progress);
    return true;
}

bool peekCachedParts(const CachedProject &project, int index, int parts, CachedTake &out)
{
    const QString file = project.cacheFiles.value(index);
    if (file.isEmpty())
        return false;
    const TakeData &t = project.loaded.data.takes[static_cast<size_t>(index)];
    return readTakeCache(file, t.source.sha256, cacheKeyOf(t), parts, out, nullptr);
}

bool readCachedParts(CachedProject &project, int index, int parts, CachedTake &out)
{
    const QString file = project.cacheFiles.value(index);
    if (file.isEmpty())
        return false;
    const TakeData &t = project.loaded.data.takes[static_cast<size_t>(index)];
    QString why;
    if (readTakeCache(file, t.source.sha256, cacheKeyOf(t), parts, out, &why))
        return true;
    note(project.options, QStringLiteral("feature cache %1: %2; it will be rebuilt").arg(QDir::toNativeSeparators(file), why));
    project.cacheFiles[index].clear();
    project.loaded.data.takes[static_cast<size_t>(index)].featureCacheFile.clear();
    if (t.source.state != SourceState::Missing)
        project.pending.push_back(index);
    return false;
}

} // namespace mocapcut
