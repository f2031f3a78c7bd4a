// SPDX-License-Identifier: GPL-3.0-or-later
#include "featurecachefile.h"

#include "sha256.h"

#include "model/regularfile.h"

#include <QBuffer>
#include <QDataStream>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <algorithm>
#include <cstring>

namespace mocapcut {

namespace {

constexpr qint64 kPrologueBytes = 8 + 4 + 4 + 8;
constexpr qint64 kDigestBytes = 32;
constexpr qint64 kFirstReadBytes = 2048;

QByteArray digestOf(const QByteArray &bytes)
{
    Sha256 h;
    h.addData(bytes);
    return h.result();
}

QByteArray headerBlock(const FeatureCacheHeader &h, const std::vector<std::pair<quint32, QByteArray>> &sections, qint64 firstOffset)
{
    QByteArray block;
    QDataStream s(&block, QIODevice::WriteOnly);
    s.setVersion(QDataStream::Qt_6_0);
    s.setByteOrder(QDataStream::LittleEndian);
    s << h.sourceSha256 << h.boneMapKey << h.sourcePath << h.sourceSize << h.sourceModifiedMs << h.frameCount
      << h.frameTime << h.featureMessage << quint32(sections.size());
    qint64 offset = firstOffset;
    for (const auto &[id, bytes] : sections) {
        s << id << offset << qint64(bytes.size()) << digestOf(bytes);
        offset += bytes.size();
    }
    return block;
}

} // namespace

void FeatureCacheWriter::addSection(quint32 id, QByteArray bytes)
{
    for (auto &[existing, data] : mSections)
        if (existing == id) {
            data = std::move(bytes);
            return;
        }
    mSections.emplace_back(id, std::move(bytes));
}

QByteArray FeatureCacheWriter::toBytes(const FeatureCacheHeader &header) const
{
    // The table's offsets depend on the header's size, which does not depend on the offsets
    // (fixed-width numbers): size a first block, then write the real one.
    const qint64 probe = headerBlock(header, mSections, 0).size();
    const QByteArray block = headerBlock(header, mSections, kPrologueBytes + probe + kDigestBytes);
    qint64 total = kPrologueBytes + block.size() + kDigestBytes;
    for (const auto &section : mSections)
        total += section.second.size();
    QByteArray out;
    out.reserve(total);
    out.append(featurecache::kMagic, sizeof featurecache::kMagic);
    {
        QByteArray prologue;
        QDataStream s(&prologue, QIODevice::WriteOnly);
        s.setByteOrder(QDataStream::LittleEndian);
        s << featurecache::kVersion << quint32(block.size()) << quint64(total);
        out.append(prologue);
    }
    out.append(block);
    out.append(digestOf(block));
    for (const auto &section : mSections)
        out.append(section.second);
    return out;
}

bool FeatureCacheWriter::writeFile(const QString &path, const FeatureCacheHeader &header, QString *error) const
{
    const QString dir = QFileInfo(path).absolutePath();
    if (!QDir().mkpath(dir)) {
        if (error)
            *error = QStringLiteral("cannot create the folder %1").arg(dir);
        return false;
    }
    QSaveFile file(path);
    const QByteArray bytes = toBytes(header);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        if (error)
            *error = QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

FeatureCacheReader::FeatureCacheReader() = default;
FeatureCacheReader::~FeatureCacheReader() = default;

bool FeatureCacheReader::open(const QString &path, QString *why)
{
    if (const QString reason = notRegularFileReason(path); !reason.isEmpty()) {
        if (why)
            *why = reason;
        return false;
    }
    auto file = std::make_unique<QFile>(path);
    // Unbuffered: the header comes in one read() and a section straight into its buffer;
    // QFile's own 16 KB buffer would be allocated and filled for every one of a thousand files.
    if (!file->open(QIODevice::ReadOnly | QIODevice::Unbuffered)) {
        if (why)
            *why = file->errorString();
        return false;
    }
    mDevice = std::move(file);
    return readHeader(why);
}

bool FeatureCacheReader::openBytes(const QByteArray &bytes, QString *why)
{
    auto buffer = std::make_unique<QBuffer>();
    buffer->setData(bytes);
    buffer->open(QIODevice::ReadOnly);
    mDevice = std::move(buffer);
    return readHeader(why);
}

bool FeatureCacheReader::readHeader(QString *why)
{
    auto fail = [why](const QString &reason) {
        if (why)
            *why = reason;
        return false;
    };
    mEntries.clear();
    mHeader = FeatureCacheHeader();
    mSize = mDevice->size();
    // One read, into this stack buffer, for the prologue and nearly always the whole header
    // (a few hundred bytes); no allocation unless the header is larger.
    char first[kFirstReadBytes];
    const qint64 got = mDevice->read(first, std::min<qint64>(mSize, kFirstReadBytes));
    if (got < kPrologueBytes)
        return fail(QStringLiteral("truncated (%1 bytes)").arg(mSize));
    if (std::memcmp(first, featurecache::kMagic, sizeof featurecache::kMagic) != 0)
        return fail(QStringLiteral("not a MocapCut feature cache"));
    quint32 version = 0, headerBytes = 0;
    quint64 total = 0;
    {
        QDataStream s(QByteArray::fromRawData(first + sizeof featurecache::kMagic, kPrologueBytes - sizeof featurecache::kMagic));
        s.setByteOrder(QDataStream::LittleEndian);
        s >> version >> headerBytes >> total;
    }
    if (version != featurecache::kVersion)
        return fail(QStringLiteral("format version %1, expected %2").arg(version).arg(featurecache::kVersion));
    if (static_cast<qint64>(total) != mSize)
        return fail(QStringLiteral("size %1 bytes, the header says %2 (truncated or appended to)").arg(mSize).arg(total));
    if (headerBytes > featurecache::kMaxHeaderBytes || kPrologueBytes + headerBytes + kDigestBytes > mSize)
        return fail(QStringLiteral("header size %1 does not fit the file").arg(headerBytes));
    const qint64 needed = kPrologueBytes + headerBytes + kDigestBytes;
    QByteArray larger;
    const char *head = first;
    if (got < needed) {
        larger = QByteArray(first, got) + mDevice->read(needed - got);
        if (larger.size() < needed)
            return fail(QStringLiteral("truncated header"));
        head = larger.constData();
    }
    const QByteArray block = QByteArray::fromRawData(head + kPrologueBytes, headerBytes);
    const QByteArray digest = QByteArray::fromRawData(head + kPrologueBytes + headerBytes, kDigestBytes);
    if (digestOf(block) != digest)
        return fail(QStringLiteral("header checksum mismatch"));
    QDataStream s(block);
    s.setVersion(QDataStream::Qt_6_0);
    s.setByteOrder(QDataStream::LittleEndian);
    FeatureCacheHeader h;
    quint32 count = 0;
    s >> h.sourceSha256 >> h.boneMapKey >> h.sourcePath >> h.sourceSize >> h.sourceModifiedMs >> h.frameCount >> h.frameTime
        >> h.featureMessage >> count;
    if (s.status() != QDataStream::Ok)
        return fail(QStringLiteral("unreadable header"));
    if (count > featurecache::kMaxSections)
        return fail(QStringLiteral("%1 sections").arg(count));
    if (h.frameCount < 0 || !(h.frameTime >= 0.0) || h.frameTime > 10.0)
        return fail(QStringLiteral("implausible frame count or frame time"));
    const qint64 dataStart = kPrologueBytes + headerBytes + kDigestBytes;
    for (quint32 i = 0; i < count; ++i) {
        Entry e;
        s >> e.id >> e.offset >> e.size >> e.digest;
        if (s.status() != QDataStream::Ok)
            return fail(QStringLiteral("unreadable section table"));
        if (e.offset < dataStart || e.size < 0 || e.size > featurecache::kMaxSectionBytes || e.offset > mSize - e.size
            || e.digest.size() != kDigestBytes)
            return fail(QStringLiteral("section %1 lies outside the file").arg(e.id));
        mEntries.push_back(std::move(e));
    }
    if (!s.atEnd())
        return fail(QStringLiteral("trailing bytes in the header"));
    mHeader = std::move(h);
    return true;
}

bool FeatureCacheReader::hasSection(quint32 id) const
{
    return std::any_of(mEntries.begin(), mEntries.end(), [id](const Entry &e) { return e.id == id; });
}

bool FeatureCacheReader::section(quint32 id, QByteArray &out, QString *why)
{
    const auto it = std::find_if(mEntries.begin(), mEntries.end(), [id](const Entry &e) { return e.id == id; });
    if (it == mEntries.end() || !mDevice) {
        if (why)
            *why = QStringLiteral("no section %1").arg(id);
        return false;
    }
    if (!mDevice->seek(it->offset) || (out = mDevice->read(it->size)).size() != it->size) {
        if (why)
            *why = QStringLiteral("section %1 cannot be read").arg(id);
        return false;
    }
    if (digestOf(out) != it->digest) {
        if (why)
            *why = QStringLiteral("section %1 checksum mismatch").arg(id);
        out.clear();
        return false;
    }
    return true;
}

} // namespace mocapcut
