// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>
#include <QtGlobal>

#include <memory>

struct evp_md_ctx_st;

namespace mocapcut {

/**
 * Streaming SHA-256 through OpenSSL's libcrypto (EVP), which uses the x86 SHA
 * extensions where the CPU has them: several times faster than Qt 6.4's portable
 * QCryptographicHash (docs/PERFORMANCE.md). Opening a one-hour take hashes 330 MB for
 * the project's "source changed" check, so the speed shows up directly in the time to
 * open it. Bit-identical to QCryptographicHash::Sha256.
 */
class Sha256 {
public:
    Sha256();
    ~Sha256();
    Sha256(const Sha256 &) = delete;
    Sha256 &operator=(const Sha256 &) = delete;

    void addData(const char *data, qint64 size);
    void addData(const QByteArray &data) { addData(data.constData(), data.size()); }
    /** The 32-byte digest; the object must not be fed afterwards. */
    QByteArray result();
    /** Lower-case hex digest (what SourceInfo::sha256 stores). */
    QByteArray resultHex() { return result().toHex(); }

    /** Hex SHA-256 of a file, read in chunks; empty with *error set when it cannot be read. */
    static QByteArray hashFile(const QString &path, QString *error = nullptr);

private:
    struct ContextDeleter {
        void operator()(evp_md_ctx_st *context) const;
    };
    std::unique_ptr<evp_md_ctx_st, ContextDeleter> mContext;
};

/** Hex SHA-256 of a file (Sha256::hashFile), empty (and *error set) when it cannot be read. */
QByteArray sha256OfFile(const QString &path, QString *error = nullptr);

} // namespace mocapcut
