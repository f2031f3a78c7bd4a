// SPDX-License-Identifier: GPL-3.0-or-later
#include "sourceindex.h"

#include "indexfile.h"

#include <QDataStream>

namespace mocapcut {

namespace {
constexpr char kMagic[8] = {'M', 'C', 'S', 'R', 'C', 'I', 'X', '\n'};
constexpr qint64 kMaxFileBytes = qint64(256) * 1024 * 1024;
const indexfile::Format kFormat{kMagic, 1, static_cast<quint32>(SourceIndex::kMaxEntries), "source index"};
} // namespace

bool SourceIndex::load(const QString &path, QString *why)
{
    mEntries.clear();
    mModified = false;
    return indexfile::read(path, kMaxFileBytes, why, [this](const QByteArray &bytes, QString *reason) { return loadBytes(bytes, reason); });
}

bool SourceIndex::loadBytes(const QByteArray &bytes, QString *why)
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
        QString path;
        Entry e;
        s >> path >> e.size >> e.modifiedMs >> e.sha256;
        if (s.status() != QDataStream::Ok)
            return fail(QStringLiteral("unreadable entry %1").arg(i));
        mEntries.insert(path, e);
    }
    if (!s.atEnd())
        return fail(QStringLiteral("trailing bytes"));
    return true;
}

QByteArray SourceIndex::toBytes() const
{
    indexfile::Writer w(kFormat, quint32(mEntries.size()));
    for (auto it = mEntries.cbegin(); it != mEntries.cend(); ++it)
        w.stream() << it.key() << it->size << it->modifiedMs << it->sha256;
    return w.sealed();
}

bool SourceIndex::save(const QString &path, QString *why) const
{
    return indexfile::save(path, toBytes(), why);
}

QByteArray SourceIndex::lookUp(const QString &absolutePath, qint64 size, qint64 modifiedMs) const
{
    const auto it = mEntries.constFind(absolutePath);
    if (it == mEntries.cend() || it->size != size || it->modifiedMs != modifiedMs || size < 0)
        return {};
    return it->sha256;
}

void SourceIndex::record(const QString &absolutePath, qint64 size, qint64 modifiedMs, const QByteArray &sha256)
{
    Entry &e = mEntries[absolutePath];
    if (e.size == size && e.modifiedMs == modifiedMs && e.sha256 == sha256)
        return;
    e = Entry{size, modifiedMs, sha256};
    mModified = true;
}

} // namespace mocapcut
