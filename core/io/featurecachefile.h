// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>
#include <QtGlobal>

#include <cstring>
#include <memory>
#include <type_traits>
#include <vector>

class QIODevice;

namespace mocapcut {

/**
 * What a feature-cache file says about itself and the take it was computed from. The key
 * (sourceSha256, boneMapKey) names the content; sourcePath, sourceSize and sourceModifiedMs
 * let a reader trust that the file on disk is still that source without hashing it again.
 */
struct FeatureCacheHeader {
    QByteArray sourceSha256;      ///< hex SHA-256 of the source take
    QByteArray boneMapKey;        ///< hex key of the bone map the features were computed with
    QString sourcePath;           ///< absolute path the source was read from
    qint64 sourceSize = -1;       ///< its size in bytes then
    qint64 sourceModifiedMs = -1; ///< its modification time then (ms since the epoch)
    qint32 frameCount = 0;
    double frameTime = 0.0;
    QString featureMessage;       ///< why there are no features (bone map incomplete); empty when there are

    bool operator==(const FeatureCacheHeader &o) const
    {
        return sourceSha256 == o.sourceSha256 && boneMapKey == o.boneMapKey && sourcePath == o.sourcePath
            && sourceSize == o.sourceSize && sourceModifiedMs == o.sourceModifiedMs && frameCount == o.frameCount
            && frameTime == o.frameTime && featureMessage == o.featureMessage;
    }
};

/**
 * The binary container of a take's feature cache: a fixed prologue (magic, version, size of
 * the header, size of the whole file), the header and a table of sections with the SHA-256
 * of the header, then the sections, each with its own SHA-256 in the table. The numbers are
 * little-endian. A reader checks the magic, the version, the file size and the header's
 * digest when it opens a file, and a section's digest when it reads it, so a truncated,
 * foreign or damaged file is never trusted; it reads only the sections it needs, so listing
 * a thousand takes touches a few hundred bytes of each.
 *
 * The container knows nothing of features: core/project/takecache gives the sections
 * their meaning.
 */
namespace featurecache {

constexpr char kMagic[8] = {'M', 'C', 'F', 'E', 'A', 'T', 'C', '\n'};
/** Bump when the meaning of a section changes: older files are then rebuilt, never misread. */
constexpr quint32 kVersion = 2;
constexpr int kMaxSections = 32;
constexpr qint64 kMaxHeaderBytes = 1 << 20;
constexpr qint64 kMaxSectionBytes = qint64(1) << 31;

/** Raw little-endian bytes of a vector of numbers (this code targets little-endian CPUs). */
template <typename T>
QByteArray pack(const std::vector<T> &values)
{
    static_assert(std::is_arithmetic_v<T>);
    static_assert(Q_BYTE_ORDER == Q_LITTLE_ENDIAN, "the feature cache is little-endian");
    return QByteArray(reinterpret_cast<const char *>(values.data()), static_cast<qsizetype>(values.size() * sizeof(T)));
}

/** The inverse of pack() for size bytes at data; false when they are not a whole number of values. */
template <typename T>
bool unpack(const char *data, qsizetype size, std::vector<T> &values)
{
    static_assert(std::is_arithmetic_v<T>);
    if (size < 0 || size % static_cast<qsizetype>(sizeof(T)) != 0)
        return false;
    values.resize(static_cast<size_t>(size) / sizeof(T));
    if (!values.empty())
        std::memcpy(values.data(), data, static_cast<size_t>(size));
    return true;
}

template <typename T>
bool unpack(const QByteArray &bytes, std::vector<T> &values)
{
    return unpack(bytes.constData(), bytes.size(), values);
}

} // namespace featurecache

/** Collects sections and writes a cache file (atomically, through QSaveFile). */
class FeatureCacheWriter {
public:
    /** Adds (or replaces) section id. */
    void addSection(quint32 id, QByteArray bytes);
    /** The whole file. */
    QByteArray toBytes(const FeatureCacheHeader &header) const;
    /** Writes toBytes() to path through QSaveFile, creating the folder; false with *error. */
    bool writeFile(const QString &path, const FeatureCacheHeader &header, QString *error) const;

private:
    std::vector<std::pair<quint32, QByteArray>> mSections;
};

/**
 * Reads a cache file: open() checks the prologue, the size and the header; section() reads
 * and checks one section. Every failure gives an untranslated reason for the log (a broken
 * cache is rebuilt, never shown to the user as an error).
 */
class FeatureCacheReader {
public:
    FeatureCacheReader();
    ~FeatureCacheReader();
    FeatureCacheReader(const FeatureCacheReader &) = delete;
    FeatureCacheReader &operator=(const FeatureCacheReader &) = delete;

    /** Opens a file (kept open for section()). */
    bool open(const QString &path, QString *why);
    /** Reads from bytes (the fuzz target, tests). */
    bool openBytes(const QByteArray &bytes, QString *why);

    const FeatureCacheHeader &header() const { return mHeader; }
    bool hasSection(quint32 id) const;
    /** Reads section id and checks its digest; false with *why when missing or damaged. */
    bool section(quint32 id, QByteArray &out, QString *why);

private:
    struct Entry {
        quint32 id = 0;
        qint64 offset = 0;
        qint64 size = 0;
        QByteArray digest;
    };
    bool readHeader(QString *why);

    std::unique_ptr<QIODevice> mDevice;
    qint64 mSize = 0;
    FeatureCacheHeader mHeader;
    std::vector<Entry> mEntries;
};

} // namespace mocapcut
