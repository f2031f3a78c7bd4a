// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/keyedindex.h"

#include <QByteArray>
#include <QString>
#include <QtGlobal>

namespace mocapcut {

/** What the source index holds per path, and how it is written. */
struct SourceIndexCodec {
    struct Entry {
        qint64 size = -1;
        qint64 modifiedMs = -1;
        QByteArray sha256; ///< hex
    };
    static const indexfile::Format format;
    static void write(QDataStream &s, const Entry &e);
    static void read(QDataStream &s, Entry &e);
};

/**
 * What each source take was when it was last hashed: its size, modification time and
 * SHA-256, by absolute path. A project records the hash its takes had when it was saved;
 * once a take's file changes, the cache of the new content can only be found through its
 * new hash, and without this record every open would hash the file again (seconds for a
 * long take) until the project is saved. One small file per cache folder (sources.index),
 * read only when a source's stamp differs from its cache's.
 *
 * The file is a hint, never trusted blindly: a magic, a version and a SHA-256 of the whole
 * content are checked, a damaged or foreign file reads as empty, and an entry is used only
 * when size and time both still match. Saving replaces it atomically (QSaveFile); two
 * processes saving at once lose one's new entries, which costs a hash next time, no more.
 */
class SourceIndex : public indexfile::KeyedIndex<SourceIndexCodec> {
public:
    /** The hash recorded for the file at absolutePath when its size and time are still these; empty otherwise. */
    QByteArray lookUp(const QString &absolutePath, qint64 size, qint64 modifiedMs) const;
    void record(const QString &absolutePath, qint64 size, qint64 modifiedMs, const QByteArray &sha256);
};

} // namespace mocapcut
