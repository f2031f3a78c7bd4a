// SPDX-License-Identifier: GPL-3.0-or-later
#include "indexfile.h"

#include "sha256.h"

#include "model/regularfile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

namespace mocapcut::indexfile {

namespace {
constexpr qint64 kMagicBytes = 8;
constexpr qint64 kDigestBytes = 32;

QByteArray digestOf(const char *data, qint64 size)
{
    Sha256 h;
    h.addData(data, size);
    return h.result();
}
} // namespace

bool read(const QString &path, qint64 maxBytes, QString *why, const std::function<bool(const QByteArray &, QString *)> &parse)
{
    QFile f(path);
    if (!f.exists())
        return true;
    if (const QString reason = notRegularFileReason(path); !reason.isEmpty()) {
        if (why)
            *why = reason;
        return false;
    }
    if (!f.open(QIODevice::ReadOnly) || f.size() > maxBytes) {
        if (why)
            *why = f.isOpen() ? QStringLiteral("%1 bytes").arg(f.size()) : f.errorString();
        return false;
    }
    // Mapped, not read: the entries are copied out of it, so the file's bytes need no buffer of their own.
    const qint64 size = f.size();
    if (uchar *mapped = size > 0 ? f.map(0, size) : nullptr) {
        const bool ok = parse(QByteArray::fromRawData(reinterpret_cast<const char *>(mapped), size), why);
        f.unmap(mapped);
        return ok;
    }
    return parse(f.readAll(), why);
}

bool open(const QByteArray &bytes, const Format &format, QByteArray &entries, quint32 &count, QString *why)
{
    auto fail = [&](const QString &reason) {
        if (why)
            *why = reason;
        return false;
    };
    constexpr qint64 kHeadBytes = kMagicBytes + 8; // magic, version, count
    if (bytes.size() < kHeadBytes + kDigestBytes || !bytes.startsWith(QByteArray::fromRawData(format.magic, kMagicBytes)))
        return fail(QStringLiteral("not a MocapCut %1").arg(QLatin1String(format.what)));
    const qint64 body = bytes.size() - kDigestBytes;
    if (digestOf(bytes.constData(), body) != bytes.right(kDigestBytes))
        return fail(QStringLiteral("checksum mismatch"));
    QDataStream head(QByteArray::fromRawData(bytes.constData() + kMagicBytes, 8));
    prepare(head);
    quint32 version = 0;
    head >> version >> count;
    if (version != format.version)
        return fail(QStringLiteral("format version %1, expected %2").arg(version).arg(format.version));
    if (count > kMaxEntries)
        return fail(QStringLiteral("%1 entries").arg(count));
    entries = QByteArray::fromRawData(bytes.constData() + kHeadBytes, body - kHeadBytes);
    return true;
}

void prepare(QDataStream &stream)
{
    stream.setVersion(QDataStream::Qt_6_0);
    stream.setByteOrder(QDataStream::LittleEndian);
}

Writer::Writer(const Format &format, quint32 count) : mBytes(format.magic, kMagicBytes), mStream(&mBytes, QIODevice::WriteOnly | QIODevice::Append)
{
    prepare(mStream);
    mStream << format.version << count;
}

QByteArray Writer::sealed()
{
    mStream.setDevice(nullptr); // flushes: the bytes are complete
    mBytes += digestOf(mBytes.constData(), mBytes.size());
    return mBytes;
}

bool finished(const QDataStream &stream, quint32 read, quint32 count, QString *why)
{
    if (read < count || stream.status() != QDataStream::Ok) {
        if (why)
            *why = QStringLiteral("unreadable entry %1").arg(read);
        return false;
    }
    if (!stream.atEnd()) {
        if (why)
            *why = QStringLiteral("trailing bytes");
        return false;
    }
    return true;
}

bool save(const QString &path, const QByteArray &bytes, QString *why)
{
    const QString dir = QFileInfo(path).absolutePath();
    if (!QDir().mkpath(dir)) {
        if (why)
            *why = QStringLiteral("cannot create the folder %1").arg(dir);
        return false;
    }
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
        if (why)
            *why = QStringLiteral("cannot write %1: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

} // namespace mocapcut::indexfile
