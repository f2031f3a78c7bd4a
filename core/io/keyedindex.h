// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/indexfile.h"

#include <QByteArray>
#include <QDataStream>
#include <QHash>
#include <QString>

#include <algorithm>
#include <vector>

namespace mocapcut::indexfile {

/**
 * An index file of entries by key (an absolute path, a file name): what both indexes do
 * alike, reading, writing and knowing whether anything changed since. Codec is what one
 * index adds: `Entry`, `static const Format format`, and
 * `static void write(QDataStream &, const Entry &)` / `static void read(QDataStream &, Entry &)`.
 * An entry with an empty key is unreadable, as is a stream that fails or does not end with
 * the last entry; the index is then empty. The entries are written sorted by key, so the same
 * entries give the same bytes whatever order they were recorded in.
 */
template <typename Codec>
class KeyedIndex {
public:
    using Entry = typename Codec::Entry;
    static constexpr int kMaxEntries = int(indexfile::kMaxEntries);

    /** Reads path; false with *why when it is there but cannot be used (the index is then empty). A missing file is an empty index. */
    bool load(const QString &path, QString *why = nullptr)
    {
        clear();
        return read(path, Codec::format.maxFileBytes, why, [this](const QByteArray &bytes, QString *reason) { return loadBytes(bytes, reason); });
    }

    /** The same from bytes (tests, the fuzz corpus). */
    bool loadBytes(const QByteArray &bytes, QString *why = nullptr)
    {
        clear();
        QByteArray entries;
        quint32 count = 0;
        if (!open(bytes, Codec::format, entries, count, why))
            return false;
        QDataStream s(entries);
        prepare(s);
        mEntries.reserve(static_cast<qsizetype>(count));
        quint32 entryCount = 0;
        for (; entryCount < count; ++entryCount) {
            QString key;
            Entry e;
            s >> key;
            Codec::read(s, e);
            if (s.status() != QDataStream::Ok || key.isEmpty())
                break;
            mEntries.insert(key, e);
        }
        if (!finished(s, entryCount, count, why)) {
            mEntries.clear();
            return false;
        }
        return true;
    }

    /** Writes the index through QSaveFile, creating the folder; false with *why. */
    bool save(const QString &path, QString *why = nullptr) const { return indexfile::save(path, toBytes(), why); }

    QByteArray toBytes() const
    {
        std::vector<typename QHash<QString, Entry>::const_iterator> byKey;
        byKey.reserve(mEntries.size());
        for (auto it = mEntries.cbegin(); it != mEntries.cend(); ++it)
            byKey.push_back(it);
        std::sort(byKey.begin(), byKey.end(), [](const auto &a, const auto &b) { return a.key() < b.key(); });
        Writer w(Codec::format, quint32(byKey.size()));
        for (const auto &it : byKey) {
            w.stream() << it.key();
            Codec::write(w.stream(), it.value());
        }
        return w.sealed();
    }

    int size() const { return static_cast<int>(mEntries.size()); }
    /** Entries recorded or dropped since load(). */
    bool isModified() const { return mModified; }

protected:
    void clear()
    {
        mEntries.clear();
        mModified = false;
    }

    QHash<QString, Entry> mEntries;
    bool mModified = false;
};

} // namespace mocapcut::indexfile
