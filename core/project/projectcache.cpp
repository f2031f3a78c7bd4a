// SPDX-License-Identifier: GPL-3.0-or-later
#include "projectcache.h"

#include "io/cacheheaderindex.h"
#include "io/filestamp.h"
#include "io/projectreader.h"
#include "io/sha256.h"
#include "io/sourceindex.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QMutex>
#include <QThread>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentMap>
#include <QtConcurrent/QtConcurrentRun>

#include <numeric>

namespace mocapcut {

namespace {

void note(const ProjectCacheOptions &options, const QString &text)
{
    if (options.log)
        options.log(text);
}

} // namespace

SourceFile locateSource(const QString &projectDir, const TakeData &recorded)
{
    QString candidates[2];
    int count = 0;
    if (!recorded.source.relativePath.isEmpty())
        candidates[count++] = QDir::cleanPath(QDir(projectDir).absoluteFilePath(recorded.source.relativePath));
    if (!recorded.source.absolutePath.isEmpty() && (count == 0 || candidates[0] != recorded.source.absolutePath))
        candidates[count++] = recorded.source.absolutePath;
    for (int i = 0; i < count; ++i) {
        FileStamp stamp;
        if (regularFileStamp(candidates[i], stamp))
            return SourceFile{candidates[i], stamp.size, stamp.modifiedMs};
    }
    return {};
}

QString existingSourceOf(const QString &projectDir, const TakeData &recorded)
{
    return locateSource(projectDir, recorded).path;
}

QString sourceIndexPath(const QString &cacheDir)
{
    return QDir(cacheDir).filePath(QStringLiteral("sources.index"));
}

QString headerIndexPath(const QString &cacheDir)
{
    return QDir(cacheDir).filePath(QStringLiteral("headers.index"));
}

namespace {

QString missingMessage(const TakeData &recorded)
{
    return missingSourceMessage(recorded.source.absolutePath);
}

/** What a header look-up found out for the header index: the file's identity when its header was read from the file itself. */
struct HeaderRead {
    bool fromFile = false; ///< read from the file (then worth recording), not found in the index
    bool missing = false;  ///< no file there (its entry, if any, can go)
    FileIdentity identity;
};

/**
 * The header of a cache file, or false with the reason in *noteText (a file that is not
 * there is not worth a note): from the header index while the file is the one indexed,
 * else from the file. Safe on any thread (the index is only read).
 */
bool header(const CacheHeaderIndex &index, const QString &file, const QByteArray &sha, const QByteArray &key, CachedTake &out,
            QString *noteText, HeaderRead &read)
{
    read = HeaderRead();
    FileIdentity before;
    if (!regularFileIdentity(file, before)) {
        read.missing = true;
        return false; // most takes' caches are there; a missing one is rebuilt without a note
    }
    const QString name = QFileInfo(file).fileName();
    if (const FeatureCacheHeader *h = index.lookUp(name, before); h && h->sourceSha256 == sha && h->boneMapKey == key) {
        out = CachedTake();
        out.header = *h;
        return true;
    }
    QString why;
    if (!readTakeCache(file, sha, key, CacheHeaderOnly, out, &why)) {
        *noteText = QStringLiteral("feature cache %1: %2; it will be rebuilt").arg(QDir::toNativeSeparators(file), why);
        return false;
    }
    // Recorded only when the file was not replaced while it was read.
    FileIdentity after;
    read.fromFile = regularFileIdentity(file, after) && after == before;
    read.identity = before;
    return true;
}

bool header(CachedProject &p, CacheHeaderIndex &index, const QString &file, const QByteArray &sha, const QByteArray &key,
            CachedTake &out)
{
    QString text;
    HeaderRead read;
    const bool ok = header(index, file, sha, key, out, &text, read);
    if (!text.isEmpty())
        note(p.options, text);
    if (ok && read.fromFile) {
        index.record(QFileInfo(file).fileName(), read.identity, out.header);
        ++p.headersRead;
    } else if (read.missing) {
        index.forget(QFileInfo(file).fileName());
    }
    return ok;
}

/** The cache folder's header index; empty (with the reason in *noteText) when it cannot be used. Safe on any thread. */
CacheHeaderIndex loadHeaderIndex(const QString &cacheDir, QString *noteText)
{
    CacheHeaderIndex index;
    QString why;
    const QString path = headerIndexPath(cacheDir);
    if (!index.load(path, &why))
        *noteText = QStringLiteral("cache header index %1: %2; it will be rebuilt").arg(QDir::toNativeSeparators(path), why);
    return index;
}

CacheHeaderIndex loadHeaderIndex(const QString &cacheDir, const ProjectCacheOptions &options)
{
    QString text;
    CacheHeaderIndex index = loadHeaderIndex(cacheDir, &text);
    if (!text.isEmpty())
        note(options, text);
    return index;
}

void saveHeaderIndex(const CacheHeaderIndex &index, const QString &cacheDir, const ProjectCacheOptions &options)
{
    if (!index.isModified())
        return;
    QString why;
    if (!index.save(headerIndexPath(cacheDir), &why))
        note(options, QStringLiteral("cache header index: %1").arg(why));
}

/** What openCachedProject() learns of a take without deciding anything: its source now and its recorded cache's header. */
struct Probe {
    SourceFile source;
    QString recordedFile;    ///< the cache of the recorded hash (empty when there is none to try)
    bool recordedGood = false;
    CachedTake cached;       ///< its header
    HeaderRead read;         ///< for the header index
    QString note;
};

bool stampMatches(const FeatureCacheHeader &h, const SourceFile &source)
{
    return source.size == h.sourceSize && source.modifiedMs == h.sourceModifiedMs
        && (h.sourcePath == source.path || QFileInfo(h.sourcePath) == QFileInfo(source.path));
}

/**
 * The cache folder's source index, read on the first look-up: only a source whose stamp differs
 * from its cache's needs it, and most opens have none. Saved at the end when it learnt a hash.
 */
class LazySourceIndex {
public:
    LazySourceIndex(const QString &cacheDir, const ProjectCacheOptions &options)
        : mPath(sourceIndexPath(cacheDir)), mOptions(options)
    {
    }

    SourceIndex &index()
    {
        if (!mRead) {
            QString why;
            if (!mIndex.load(mPath, &why))
                note(mOptions, QStringLiteral("source index %1: %2; it will be rebuilt").arg(QDir::toNativeSeparators(mPath), why));
            mRead = true;
        }
        return mIndex;
    }

    void saveIfModified()
    {
        QString why;
        if (mIndex.isModified() && !mIndex.save(mPath, &why))
            note(mOptions, QStringLiteral("source index: %1").arg(why));
    }

private:
    SourceIndex mIndex;
    bool mRead = false;
    QString mPath;
    const ProjectCacheOptions &mOptions;
};

/**
 * Reads the project file into out (its path, cache folder and the reader's notes) and the cache
 * folder's header index into headers: the index does not depend on the project file, so it is
 * read on another core while the project file parses.
 */
bool readProjectAndHeaderIndex(const QString &path, CachedProject &out, CacheHeaderIndex &headers, LoadError &error)
{
    LoadedProject &loaded = out.loaded;
    loaded.path = QFileInfo(path).absoluteFilePath();
    out.cacheDir = featureCacheDir(loaded.path, out.options.location);
    QString headerIndexNote;
    QFuture<CacheHeaderIndex> headerIndex =
        QtConcurrent::run([dir = out.cacheDir, &headerIndexNote] { return loadHeaderIndex(dir, &headerIndexNote); });
    if (!ProjectReader::readFile(loaded.path, loaded.data, error)) {
        headerIndex.waitForFinished();
        return false;
    }
    loaded.warnings << loaded.data.notes;
    headers = headerIndex.result();
    if (!headerIndexNote.isEmpty())
        note(out.options, headerIndexNote);
    return true;
}

/**
 * Stats every take's source and looks up its recorded cache's header, on both cores: the
 * headers come from the one index file while their files are the ones indexed (a stat each
 * instead of opening and reading 10,000 small files). Decides nothing and changes nothing.
 */
std::vector<Probe> probeTakes(const CachedProject &out, const CacheHeaderIndex &headers)
{
    const std::vector<TakeData> &takes = out.loaded.data.takes;
    const QString dir = QFileInfo(out.loaded.path).absolutePath();
    std::vector<Probe> probes(takes.size());
    std::vector<size_t> indices(takes.size());
    std::iota(indices.begin(), indices.end(), size_t(0));
    QtConcurrent::blockingMap(indices, [&](size_t i) {
        const TakeData &recorded = takes[i];
        Probe &probe = probes[i];
        probe.source = locateSource(dir, recorded);
        if (out.options.rebuild || recorded.source.sha256.isEmpty())
            return;
        probe.recordedFile = cacheFilePath(out.cacheDir, recorded.source.sha256, cacheKeyOf(recorded));
        probe.recordedGood = header(headers, probe.recordedFile, recorded.source.sha256, cacheKeyOf(recorded), probe.cached,
                                    &probe.note, probe.read);
    });
    return probes;
}

/** Back on the caller's thread: a probe's note goes to the log, what it read of the recorded cache to the header index. */
void recordProbe(CachedProject &out, CacheHeaderIndex &headers, const Probe &probe)
{
    if (!probe.note.isEmpty())
        note(out.options, probe.note);
    if (probe.recordedGood && probe.read.fromFile) {
        headers.record(QFileInfo(probe.recordedFile).fileName(), probe.read.identity, probe.cached.header);
        ++out.headersRead;
    } else if (probe.read.missing) {
        headers.forget(QFileInfo(probe.recordedFile).fileName()); // the cache folder was cleaned: the index follows
    }
}

/** The SHA-256 of source as it is now: from the source index when an earlier open hashed it, else hashed (and recorded). */
QByteArray currentHashOf(const SourceFile &source, LazySourceIndex &sources, CachedProject &out)
{
    QByteArray sha = sources.index().lookUp(source.path, source.size, source.modifiedMs);
    if (sha.isEmpty()) {
        // Far cheaper than parsing: docs/PERFORMANCE.md, "Measurements behind the code".
        sha = sha256OfFile(source.path);
        ++out.hashedSources;
        if (!sha.isEmpty())
            sources.index().record(source.path, source.size, source.modifiedMs, sha);
    }
    return sha;
}

/** The cache a take reads its features from (file empty: none usable) and the hash it is of. */
struct CacheChoice {
    QString file;
    QByteArray sha;
};

/**
 * Which cache take recorded uses: the recorded one while its source is missing or unchanged by
 * its stamp; else, for a source touched, copied or changed since, the cache of the hash of what
 * it is now (its header read into probe.cached, and the new stamp recorded in it).
 */
CacheChoice chooseCache(CachedProject &out, CacheHeaderIndex &headers, LazySourceIndex &sources, const TakeData &recorded,
                        Probe &probe)
{
    const SourceFile &source = probe.source;
    CachedTake &cached = probe.cached;
    if (probe.recordedGood && (!source.exists() || stampMatches(cached.header, source)))
        return {probe.recordedFile, recorded.source.sha256};
    CacheChoice choice;
    if (out.options.rebuild || !source.exists())
        return choice;
    choice.sha = currentHashOf(source, sources, out);
    if (choice.sha.isEmpty())
        return choice;
    const QByteArray key = cacheKeyOf(recorded);
    const QString f = cacheFilePath(out.cacheDir, choice.sha, key);
    // The recorded file was looked at already: its verdict stands.
    if (f == probe.recordedFile ? probe.recordedGood : header(out, headers, f, choice.sha, key, cached)) {
        QString why;
        if (!stampMatches(cached.header, source) && !restampTakeCache(f, source.path, &why))
            note(out.options, QStringLiteral("feature cache %1: cannot record the new time of %2: %3").arg(f, source.path, why));
        choice.file = f;
    }
    return choice;
}

/**
 * Take index as the cache choice leaves it: its source state, frame time and feature message
 * from the cache's header; pending when its source is there but no cache is usable.
 */
void applyCacheChoice(CachedProject &out, size_t index, const Probe &probe, const CacheChoice &choice)
{
    LoadedProject &loaded = out.loaded;
    TakeData &recorded = loaded.data.takes[index];
    const SourceFile &source = probe.source;
    const FeatureCacheHeader &header = probe.cached.header;
    if (!choice.file.isEmpty() && source.exists()) {
        TakeData d = takeWithSource(recorded, source.path, choice.sha, header.frameCount);
        d.frameTime = header.frameTime;
        d.featureMessage = header.featureMessage;
        if (d.source.state == SourceState::Changed)
            loaded.warnings << d.source.stateMessage;
        recorded = std::move(d);
    } else if (!source.exists()) {
        recorded.source.state = SourceState::Missing;
        recorded.source.stateMessage = missingMessage(recorded);
        loaded.warnings << recorded.source.stateMessage;
        if (!choice.file.isEmpty()) {
            recorded.frameTime = header.frameTime;
            recorded.featureMessage = header.featureMessage;
        }
    } else {
        out.pending.push_back(static_cast<int>(index));
    }
    recorded.featureCacheFile = choice.file;
    out.cacheFiles << choice.file;
}

} // namespace

bool openCachedProject(const QString &path, const ProjectCacheOptions &options, CachedProject &out, LoadError &error)
{
    out = CachedProject();
    out.options = options;
    CacheHeaderIndex headers;
    if (!readProjectAndHeaderIndex(path, out, headers, error))
        return false;
    // Look at every take on both cores, then decide take by take on this thread.
    std::vector<Probe> probes = probeTakes(out, headers);
    LazySourceIndex sources(out.cacheDir, out.options);
    out.cacheFiles.reserve(static_cast<qsizetype>(probes.size()));
    for (size_t i = 0; i < probes.size(); ++i) {
        Probe &probe = probes[i];
        recordProbe(out, headers, probe);
        const CacheChoice choice = chooseCache(out, headers, sources, out.loaded.data.takes[i], probe);
        applyCacheChoice(out, i, probe, choice);
    }
    sources.saveIfModified();
    saveHeaderIndex(headers, out.cacheDir, options);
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
        HeaderRead read; ///< the written file's header, for the header index
        CachedTake writtenHeader;
    };
    std::vector<Result> results(project.pending.size());
    std::vector<size_t> order(project.pending.size());
    std::iota(order.begin(), order.end(), size_t(0));
    QMutex progressMutex;
    int done = 0;
    const int total = static_cast<int>(order.size());
    QtConcurrent::blockingMap(&pool, order, [&](size_t slot) {
        if (cancel && cancel->load())
            return;
        Result &r = results[slot];
        const TakeData &recorded = project.loaded.data.takes[static_cast<size_t>(project.pending[slot])];
        const QString source = existingSourceOf(dir, recorded);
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
            } else {
                QString unused;
                header(CacheHeaderIndex(), r.file, fresh.source.sha256, cacheKeyOf(fresh), r.writtenHeader, &unused, r.read);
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
    CacheHeaderIndex headers = loadHeaderIndex(project.cacheDir, project.options);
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
        if (r.written && r.read.fromFile)
            headers.record(QFileInfo(r.file).fileName(), r.read.identity, r.writtenHeader.header);
        r.data.featureCacheFile = r.file;
        project.loaded.data.takes[static_cast<size_t>(index)] = std::move(r.data);
        project.cacheFiles[index] = r.file;
    }
    project.pending = std::move(still);
    saveHeaderIndex(headers, project.cacheDir, project.options);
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
