// SPDX-License-Identifier: GPL-3.0-or-later
#include "cacheheaderindex.h"

#include "indexfile.h"

#include <QDataStream>
#include <QDateTime>
#include <QFile>
#include <QFileInfo>

#ifdef Q_OS_UNIX
#include <sys/stat.h>
#endif

namespace mocapcut {

namespace {
constexpr char kMagic[8] = {'M', 'C', 'H', 'D', 'R', 'I', 'X', '\n'};
constexpr qint64 kMaxFileBytes = qint64(512) * 1024 * 1024;
const indexfile::Format kFormat{kMagic, 1, static_cast<quint32>(CacheHeaderIndex::kMaxEntries), "cache header index"};

QDataStream &operator<<(QDataStream &s, const CacheFileIdentity &f)
{
    return s << f.size << f.modifiedNs << f.device << f.inode;
}

QDataStream &operator>>(QDataStream &s, CacheFileIdentity &f)
{
    return s >> f.size >> f.modifiedNs >> f.device >> f.inode;
}

QDataStream &operator<<(QDataStream &s, const FeatureCacheHeader &h)
{
    return s << h.sourceSha256 << h.boneMapKey << h.sourcePath << h.sourceSize << h.sourceModifiedMs << h.frameCount
             << h.frameTime << h.featureMessage;
}

QDataStream &operator>>(QDataStream &s, FeatureCacheHeader &h)
{
    return s >> h.sourceSha256 >> h.boneMapKey >> h.sourcePath >> h.sourceSize >> h.sourceModifiedMs >> h.frameCount
             >> h.frameTime >> h.featureMessage;
}
} // namespace

bool cacheFileIdentity(const QString &path, CacheFileIdentity &out)
{
#ifdef Q_OS_UNIX
    struct stat st;
    if (path.isEmpty() || ::stat(QFile::encodeName(path).constData(), &st) != 0 || !S_ISREG(st.st_mode))
        return false;
    out.size = static_cast<qint64>(st.st_size);
    out.modifiedNs = static_cast<qint64>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
    out.device = static_cast<quint64>(st.st_dev);
    out.inode = static_cast<quint64>(st.st_ino);
    return true;
#else
    const QFileInfo info(path);
    if (!info.isFile())
        return false;
    out.size = info.size();
    out.modifiedNs = info.lastModified().toMSecsSinceEpoch() * 1000000;
    out.device = 0;
    out.inode = 0;
    return true;
#endif
}

bool CacheHeaderIndex::load(const QString &path, QString *why)
{
    mEntries.clear();
    mModified = false;
    return indexfile::read(path, kMaxFileBytes, why, [this](const QByteArray &bytes, QString *reason) { return loadBytes(bytes, reason); });
}

bool CacheHeaderIndex::loadBytes(const QByteArray &bytes, QString *why)
{
    mEntries.clear();
    mModified = false;
    auto fail = [&](const QString &reason) {
        mEntries.clear();
        if (why)
            *why = reason;
        return false;
    };
    QByteArray entries;
    quint32 count = 0;
    if (!indexfile::open(bytes, kFormat, entries, count, why))
        return false;
    QDataStream s(entries);
    indexfile::prepare(s);
    mEntries.reserve(static_cast<qsizetype>(count));
    for (quint32 i = 0; i < count; ++i) {
        QString name;
        Entry e;
        s >> name >> e.file >> e.header;
        if (s.status() != QDataStream::Ok || name.isEmpty())
            return fail(QStringLiteral("unreadable entry %1").arg(i));
        mEntries.insert(name, e);
    }
    if (!s.atEnd())
        return fail(QStringLiteral("trailing bytes"));
    return true;
}

QByteArray CacheHeaderIndex::toBytes() const
{
    indexfile::Writer w(kFormat, quint32(mEntries.size()));
    for (auto it = mEntries.cbegin(); it != mEntries.cend(); ++it)
        w.stream() << it.key() << it->file << it->header;
    return w.sealed();
}

bool CacheHeaderIndex::save(const QString &path, QString *why) const
{
    return indexfile::save(path, toBytes(), why);
}

const FeatureCacheHeader *CacheHeaderIndex::lookUp(const QString &fileName, const CacheFileIdentity &identity) const
{
    const auto it = mEntries.constFind(fileName);
    if (it == mEntries.cend() || it->file != identity || identity.size < 0)
        return nullptr;
    return &it->header;
}

void CacheHeaderIndex::record(const QString &fileName, const CacheFileIdentity &identity, const FeatureCacheHeader &header)
{
    Entry &e = mEntries[fileName];
    if (e.file == identity && e.header == header)
        return;
    e = Entry{identity, header};
    mModified = true;
}

void CacheHeaderIndex::forget(const QString &fileName)
{
    if (mEntries.remove(fileName))
        mModified = true;
}

} // namespace mocapcut
