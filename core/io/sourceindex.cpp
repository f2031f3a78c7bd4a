// SPDX-License-Identifier: GPL-3.0-or-later
#include "sourceindex.h"

#include "sha256.h"

#include "model/regularfile.h"

#include <QDataStream>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

namespace mocapcut {

namespace {
constexpr char kMagic[8] = {'M', 'C', 'S', 'R', 'C', 'I', 'X', '\n'};
constexpr quint32 kVersion = 1;
constexpr qint64 kDigestBytes = 32;
constexpr qint64 kMaxFileBytes = qint64(256) * 1024 * 1024;

QByteArray digestOf(const char *data, qint64 size)
{
    Sha256 h;
    h.addData(data, size);
    return h.result();
}
} // namespace

bool SourceIndex::load(const QString &path, QString *why)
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
    return loadBytes(f.readAll(), why);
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
    const qint64 fixed = sizeof kMagic + 4;
    if (bytes.size() < fixed + kDigestBytes || !bytes.startsWith(QByteArray::fromRawData(kMagic, sizeof kMagic)))
        return fail(QStringLiteral("not a MocapCut source index"));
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
    QByteArray out(kMagic, sizeof kMagic);
    {
        QDataStream s(&out, QIODevice::WriteOnly | QIODevice::Append);
        s.setVersion(QDataStream::Qt_6_0);
        s.setByteOrder(QDataStream::LittleEndian);
        s << kVersion << quint32(mEntries.size());
        for (auto it = mEntries.cbegin(); it != mEntries.cend(); ++it)
            s << it.key() << it->size << it->modifiedMs << it->sha256;
    }
    out += digestOf(out.constData(), out.size());
    return out;
}

bool SourceIndex::save(const QString &path, QString *why) const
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
