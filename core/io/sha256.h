#pragma once

#include <QByteArray>
#include <QString>
#include <QtGlobal>
#include <cstdint>

namespace mocapcut {

/**
 * Streaming SHA-256 (FIPS 180-4), bit-identical to QCryptographicHash::Sha256.
 * Uses the x86 SHA extensions when the CPU has them (about 2 GB/s per core,
 * several times Qt 6.4's portable code), a portable implementation otherwise.
 * Opening a one-hour take hashes 330 MB for the project's "source changed"
 * check, so the speed shows up directly in the time to open it.
 */
class Sha256 {
public:
    /** Which compression code runs; Portable is for tests of the fallback. */
    enum class Implementation { Best, Portable };
    explicit Sha256(Implementation implementation = Implementation::Best);

    void addData(const char *data, qint64 size);
    void addData(const QByteArray &data) { addData(data.constData(), data.size()); }
    /** The 32-byte digest; the object must not be fed afterwards. */
    QByteArray result();
    /** Lower-case hex digest (what SourceInfo::sha256 stores). */
    QByteArray resultHex() { return result().toHex(); }

    /** Hex SHA-256 of a file, read in chunks; empty with *error set when it cannot be read. */
    static QByteArray hashFile(const QString &path, QString *error = nullptr);
    /** True when the SHA-NI code path is used on this CPU. */
    static bool usesShaExtensions();

private:
    using Compress = void (*)(std::uint32_t state[8], const unsigned char *blocks, size_t count);

    std::uint32_t mState[8];
    unsigned char mBuffer[64];
    int mBuffered = 0;
    quint64 mLength = 0;
    Compress mCompress;
};

} // namespace mocapcut
