#include "sha256.h"

#include <QFile>
#include <cstring>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define MOCAPCUT_SHA_NI 1
#include <cpuid.h>
#include <immintrin.h>
#endif

namespace mocapcut {

namespace {

alignas(16) constexpr std::uint32_t kRound[64] = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2,
};

inline std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

void compressPortable(std::uint32_t state[8], const unsigned char *blocks, size_t count)
{
    for (; count > 0; --count, blocks += 64) {
        std::uint32_t w[64];
        for (int i = 0; i < 16; ++i)
            w[i] = std::uint32_t(blocks[4 * i]) << 24 | std::uint32_t(blocks[4 * i + 1]) << 16
                 | std::uint32_t(blocks[4 * i + 2]) << 8 | std::uint32_t(blocks[4 * i + 3]);
        for (int i = 16; i < 64; ++i) {
            const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
            const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
            w[i] = w[i - 16] + s0 + w[i - 7] + s1;
        }
        std::uint32_t a = state[0], b = state[1], c = state[2], d = state[3];
        std::uint32_t e = state[4], f = state[5], g = state[6], h = state[7];
        for (int i = 0; i < 64; ++i) {
            const std::uint32_t t1 = h + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + kRound[i] + w[i];
            const std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
            h = g;
            g = f;
            f = e;
            e = d + t1;
            d = c;
            c = b;
            b = a;
            a = t1 + t2;
        }
        state[0] += a;
        state[1] += b;
        state[2] += c;
        state[3] += d;
        state[4] += e;
        state[5] += f;
        state[6] += g;
        state[7] += h;
    }
}

#ifdef MOCAPCUT_SHA_NI
/**
 * Four rounds with the SHA-NI instructions, then the message schedule step
 * (Intel's "Intel SHA Extensions" white paper, 2013): next gets its final words
 * from cur and prev (msg2), prev its first half (msg1) for three groups later.
 */
[[gnu::target("sha,sse4.1"), gnu::always_inline]] inline void shaQuad(__m128i &abef, __m128i &cdgh, const __m128i &cur,
                                                                    __m128i &prev, __m128i &next, const std::uint32_t *k,
                                                                    bool scheduleNext, bool schedulePrev)
{
    __m128i msg = _mm_add_epi32(cur, _mm_load_si128(reinterpret_cast<const __m128i *>(k)));
    cdgh = _mm_sha256rnds2_epu32(cdgh, abef, msg);
    if (scheduleNext)
        next = _mm_sha256msg2_epu32(_mm_add_epi32(next, _mm_alignr_epi8(cur, prev, 4)), cur);
    msg = _mm_shuffle_epi32(msg, 0x0E);
    abef = _mm_sha256rnds2_epu32(abef, cdgh, msg);
    if (schedulePrev)
        prev = _mm_sha256msg1_epu32(prev, cur);
}

[[gnu::target("sha,sse4.1")]] void compressShaNi(std::uint32_t state[8], const unsigned char *blocks, size_t count)
{
    const __m128i byteSwap = _mm_set_epi64x(0x0c0d0e0f08090a0bULL, 0x0405060700010203ULL);
    __m128i tmp = _mm_shuffle_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i *>(state)), 0xB1);  // CDAB
    __m128i cdgh = _mm_shuffle_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i *>(state + 4)), 0x1B); // EFGH
    __m128i abef = _mm_alignr_epi8(tmp, cdgh, 8);
    cdgh = _mm_blend_epi16(cdgh, tmp, 0xF0);
    for (; count > 0; --count, blocks += 64) {
        const __m128i abefSaved = abef;
        const __m128i cdghSaved = cdgh;
        __m128i w[4];
        for (int i = 0; i < 4; ++i)
            w[i] = _mm_shuffle_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i *>(blocks + 16 * i)), byteSwap);
#pragma GCC unroll 16
        for (int i = 0; i < 16; ++i)
            shaQuad(abef, cdgh, w[i & 3], w[(i + 3) & 3], w[(i + 1) & 3], kRound + 4 * i, i >= 3 && i <= 14,
                    i >= 1 && i <= 12);
        abef = _mm_add_epi32(abef, abefSaved);
        cdgh = _mm_add_epi32(cdgh, cdghSaved);
    }
    tmp = _mm_shuffle_epi32(abef, 0x1B);   // FEBA
    cdgh = _mm_shuffle_epi32(cdgh, 0xB1);  // DCHG
    _mm_storeu_si128(reinterpret_cast<__m128i *>(state), _mm_blend_epi16(tmp, cdgh, 0xF0)); // DCBA
    _mm_storeu_si128(reinterpret_cast<__m128i *>(state + 4), _mm_alignr_epi8(cdgh, tmp, 8)); // HGFE
}

bool cpuHasShaNi()
{
    unsigned a = 0, b = 0, c = 0, d = 0;
    if (!__get_cpuid(1, &a, &b, &c, &d))
        return false;
    const bool sse41 = (c & bit_SSE4_1) != 0 && (c & bit_SSSE3) != 0;
    if (!sse41 || !__get_cpuid_count(7, 0, &a, &b, &c, &d))
        return false;
    return (b & (1u << 29)) != 0; // CPUID.(EAX=7,ECX=0):EBX.SHA[bit 29]
}
#endif

bool shaNiAvailable()
{
#ifdef MOCAPCUT_SHA_NI
    static const bool available = cpuHasShaNi();
    return available;
#else
    return false;
#endif
}

} // namespace

Sha256::Sha256(Implementation implementation)
    : mState{0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19}
    , mBuffer{}
#ifdef MOCAPCUT_SHA_NI
    , mCompress(implementation == Implementation::Best && shaNiAvailable() ? compressShaNi : compressPortable)
#else
    , mCompress((void(implementation), compressPortable))
#endif
{
}

bool Sha256::usesShaExtensions() { return shaNiAvailable(); }

void Sha256::addData(const char *data, qint64 size)
{
    if (size <= 0)
        return;
    const auto *p = reinterpret_cast<const unsigned char *>(data);
    mLength += quint64(size);
    if (mBuffered > 0) {
        const qint64 take = std::min<qint64>(64 - mBuffered, size);
        std::memcpy(mBuffer + mBuffered, p, size_t(take));
        mBuffered += int(take);
        p += take;
        size -= take;
        if (mBuffered < 64)
            return;
        mCompress(mState, mBuffer, 1);
        mBuffered = 0;
    }
    const qint64 blocks = size / 64;
    if (blocks > 0) {
        mCompress(mState, p, size_t(blocks));
        p += blocks * 64;
        size -= blocks * 64;
    }
    if (size > 0) {
        std::memcpy(mBuffer, p, size_t(size));
        mBuffered = int(size);
    }
}

QByteArray Sha256::result()
{
    const quint64 bits = mLength * 8;
    unsigned char pad[72] = {0x80};
    const int padLength = (mBuffered < 56 ? 56 : 120) - mBuffered;
    for (int i = 0; i < 8; ++i)
        pad[padLength + i] = static_cast<unsigned char>(bits >> (56 - 8 * i));
    addData(reinterpret_cast<const char *>(pad), padLength + 8);
    QByteArray digest(32, Qt::Uninitialized);
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 4; ++j)
            digest[4 * i + j] = static_cast<char>(mState[i] >> (24 - 8 * j));
    return digest;
}

QByteArray Sha256::hashFile(const QString &path, QString *error)
{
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

} // namespace mocapcut
