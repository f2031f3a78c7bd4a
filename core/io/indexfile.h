// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QDataStream>
#include <QString>

#include <functional>

namespace mocapcut {

/**
 * The envelope of MocapCut's small checksummed index files (the source index, the feature
 * caches' header index): 8 magic bytes, a little-endian QDataStream body (format version,
 * entry count, the entries) and the SHA-256 of everything before it. A reader checks magic,
 * checksum, version and count before the entries; a writer seals the body with its checksum.
 */
namespace indexfile {

/** The most entries an index file may claim: a damaged count is refused before anything is reserved. */
constexpr quint32 kMaxEntries = 1000000;

/** Magic bytes, version and size limit: what tells one index from another. */
struct Format {
    const char *magic; ///< 8 bytes
    quint32 version;
    qint64 maxFileBytes;
    const char *what;  ///< e.g. "source index", for "not a MocapCut source index"
};

/**
 * Reads the index at path into parse(bytes, why): true when the file does not exist (nothing
 * parsed) or parse returned true; false with why set when the path is not a regular file, is
 * larger than maxBytes or cannot be read. The bytes are the file mapped, valid during parse.
 */
bool read(const QString &path, qint64 maxBytes, QString *why, const std::function<bool(const QByteArray &, QString *)> &parse);

/**
 * Checks bytes against the format (magic, checksum, version, count): on success entries gets
 * the entries' bytes (a view into bytes, which must outlive it) and count their number; false
 * with why set otherwise. Read them with a QDataStream set up by prepare().
 */
bool open(const QByteArray &bytes, const Format &format, QByteArray &entries, quint32 &count, QString *why);

/** A stream over entries in the format's byte order and QDataStream version. */
void prepare(QDataStream &stream);

/** A body for format: magic, version, count; write the entries to stream(), then sealed(). */
class Writer {
public:
    Writer(const Format &format, quint32 count);
    QDataStream &stream() { return mStream; }
    /** The bytes with their checksum appended. */
    QByteArray sealed();

private:
    QByteArray mBytes;
    QDataStream mStream;
};

/** Writes bytes to path atomically (QSaveFile), creating its folder. */
bool save(const QString &path, const QByteArray &bytes, QString *why);

/** false with why set to "unreadable entry i" or "trailing bytes" when the entries' stream did not end cleanly after count of them. */
bool finished(const QDataStream &stream, quint32 read, quint32 count, QString *why);

} // namespace indexfile
} // namespace mocapcut
