// SPDX-License-Identifier: GPL-3.0-or-later
#include "sha256.h"

#include "model/regularfile.h"

#include <QFile>

#include <openssl/evp.h>
#include <openssl/opensslv.h>

namespace mocapcut {

void Sha256::ContextDeleter::operator()(evp_md_ctx_st *context) const
{
    EVP_MD_CTX_free(context);
}

namespace {
/**
 * SHA-256 fetched from the provider once. With EVP_sha256() every EVP_DigestInit_ex() looks
 * the implementation up again (a lock and a table lookup), which for the few hundred bytes of
 * a cache header cost more than the hashing; opening a library hashes a thousand of them.
 */
const EVP_MD *sha256Method()
{
#if OPENSSL_VERSION_MAJOR >= 3
    static const EVP_MD *const method = [] {
        const EVP_MD *fetched = EVP_MD_fetch(nullptr, "SHA256", nullptr);
        return fetched ? fetched : EVP_sha256();
    }();
    return method;
#else
    return EVP_sha256();
#endif
}
} // namespace

Sha256::Sha256()
    : mContext(EVP_MD_CTX_new())
{
    // Allocation failure of a few hundred bytes is not recoverable anywhere else either.
    if (!mContext || EVP_DigestInit_ex(mContext.get(), sha256Method(), nullptr) != 1)
        qFatal("OpenSSL could not set up SHA-256");
}

Sha256::~Sha256() = default;

void Sha256::addData(const char *data, qint64 size)
{
    if (size > 0)
        EVP_DigestUpdate(mContext.get(), data, static_cast<size_t>(size));
}

QByteArray Sha256::result()
{
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int length = 0;
    EVP_DigestFinal_ex(mContext.get(), digest, &length);
    return QByteArray(reinterpret_cast<const char *>(digest), static_cast<int>(length));
}

QByteArray Sha256::hashFile(const QString &path, QString *error)
{
    if (const QString why = notRegularFileReason(path); !why.isEmpty()) {
        if (error)
            *error = why;
        return {};
    }
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        if (error)
            *error = f.errorString();
        return {};
    }
    Sha256 hash;
    QByteArray chunk(1 << 20, Qt::Uninitialized);
    for (;;) {
        const qint64 n = f.read(chunk.data(), chunk.size());
        if (n < 0) {
            if (error)
                *error = f.errorString();
            return {};
        }
        if (n == 0)
            break;
        hash.addData(chunk.constData(), n);
    }
    return hash.resultHex();
}

QByteArray sha256OfFile(const QString &path, QString *error)
{
    return Sha256::hashFile(path, error);
}

} // namespace mocapcut
