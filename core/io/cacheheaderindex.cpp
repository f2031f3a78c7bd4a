// SPDX-License-Identifier: GPL-3.0-or-later
#include "cacheheaderindex.h"

#include <QDataStream>

namespace mocapcut {

const indexfile::Format CacheHeaderIndexCodec::format{"MCHDRIX\n", 1, qint64(512) * 1024 * 1024, "cache header index"};

void CacheHeaderIndexCodec::write(QDataStream &s, const Entry &e)
{
    const FileIdentity &f = e.file;
    const FeatureCacheHeader &h = e.header;
    s << f.size << f.modifiedNs << f.device << f.inode;
    s << h.sourceSha256 << h.boneMapKey << h.sourcePath << h.sourceSize << h.sourceModifiedMs << h.frameCount << h.frameTime
      << h.featureMessage;
}

void CacheHeaderIndexCodec::read(QDataStream &s, Entry &e)
{
    FileIdentity &f = e.file;
    FeatureCacheHeader &h = e.header;
    s >> f.size >> f.modifiedNs >> f.device >> f.inode;
    s >> h.sourceSha256 >> h.boneMapKey >> h.sourcePath >> h.sourceSize >> h.sourceModifiedMs >> h.frameCount >> h.frameTime
      >> h.featureMessage;
}

const FeatureCacheHeader *CacheHeaderIndex::lookUp(const QString &fileName, const FileIdentity &identity) const
{
    const auto it = mEntries.constFind(fileName);
    if (it == mEntries.cend() || it->file != identity || identity.size < 0)
        return nullptr;
    return &it->header;
}

void CacheHeaderIndex::record(const QString &fileName, const FileIdentity &identity, const FeatureCacheHeader &header)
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
