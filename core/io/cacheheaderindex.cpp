// SPDX-License-Identifier: GPL-3.0-or-later
#include "cacheheaderindex.h"

#include "sha256.h"

#include "model/regularfile.h"

#include <QDataStream>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#ifdef Q_OS_UNIX
#include <sys/stat.h>
#endif

namespace mocapcut {

namespace {
constexpr char kMagic[8] = {'M', 'C', 'H', 'D', 'R', 'I', 'X', '\n'};
constexpr quint32 kVersion = 1;
constexpr qint64 kDigestBytes = 32;
constexpr qint64 kMaxFileBytes = qint64(512) * 1024 * 1024;

QByteArray digestOf(const char *data, qint64 size)
{
    Sha256 h;
    h.addData(data, size);
    return h.result();
}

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
    QFile f(path);
    if (!f.exists())
        return true;
    if (const QString reason = notRegularFileReason(path); !reason.isEmpty()) {
        if (why)
            *why = reason;
        return false;
    }
    if (!f.open(QIODevice::ReadOnly) || f.size() > kMaxFileBytes) {
        if (why)
            *why = f.isOpen() ? QStringLiteral("%1 bytes").arg(f.size()) : f.errorString();
        return false;
    }
    // Mapped, not read: the entries are copied out of it, so the file's bytes need no buffer of their own.
    const qint64 size = f.size();
    if (uchar *mapped = size > 0 ? f.map(0, size) : nullptr) {
        const bool ok = loadBytes(QByteArray::fromRawData(reinterpret_cast<const char *>(mapped), size), why);
        f.unmap(mapped);
        return ok;
    }
    return loadBytes(f.readAll(), why);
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
    const qint64 fixed = sizeof kMagic + 8;
    if (bytes.size() < fixed + kDigestBytes || !bytes.startsWith(QByteArray::fromRawData(kMagic, sizeof kMagic)))
        return fail(QStringLiteral("not a MocapCut cache header index"));
    const qint64 body = bytes.size() - kDigestBytes;
    if (digestOf(bytes.constData(), body) != bytes.right(kDigestBytes))
        return fail(QStringLiteral("checksum mismatch"));
    QDataStream s(QByteArray::fromRawData(bytes.constData() + sizeof kMagic, body - qint64(sizeof kMagic)));
    s.setVersion(QDataStream::Qt_6_0);
    s.setByteOrder(QDataStream::LittleEndian);
    quint32 version = 0, count = 0;
    s >> version >> count;
    if (version != kVersion)
        return fail(QStringLiteral("format version %1, expected %2").arg(version).arg(kVersion));
    if (count > static_cast<quint32>(kMaxEntries))
        return fail(QStringLiteral("%1 entries").arg(count));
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
    QByteArray out(kMagic, sizeof kMagic);
    {
        QDataStream s(&out, QIODevice::WriteOnly | QIODevice::Append);
        s.setVersion(QDataStream::Qt_6_0);
        s.setByteOrder(QDataStream::LittleEndian);
        s << kVersion << quint32(mEntries.size());
        for (auto it = mEntries.cbegin(); it != mEntries.cend(); ++it)
            s << it.key() << it->file << it->header;
    }
    out += digestOf(out.constData(), out.size());
    return out;
}

bool CacheHeaderIndex::save(const QString &path, QString *why) const
{
    const QString dir = QFileInfo(path).absolutePath();
    if (!QDir().mkpath(dir)) {
        if (why)
            *why = QStringLiteral("cannot create the folder %1").arg(dir);
        return false;
    }
    QSaveFile f(path);
    const QByteArray bytes = toBytes();
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
        if (why)
            *why = QStringLiteral("cannot write %1: %2").arg(path, f.errorString());
        return false;
    }
    return true;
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
