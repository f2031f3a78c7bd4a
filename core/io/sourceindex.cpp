// SPDX-License-Identifier: GPL-3.0-or-later
#include "sourceindex.h"

#include <QDataStream>

namespace mocapcut {

const indexfile::Format SourceIndexCodec::format{"MCSRCIX\n", 1, qint64(256) * 1024 * 1024, "source index"};

void SourceIndexCodec::write(QDataStream &s, const Entry &e)
{
    s << e.size << e.modifiedMs << e.sha256;
}

void SourceIndexCodec::read(QDataStream &s, Entry &e)
{
    s >> e.size >> e.modifiedMs >> e.sha256;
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
