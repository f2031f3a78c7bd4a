// SPDX-License-Identifier: GPL-3.0-or-later
#include "flatjson.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace mocapcut {

namespace {

constexpr int kMaxDepth = 64;
/** Objects with more members are refused (the duplicate check is quadratic; project objects have about ten). */
constexpr std::uint32_t kMaxMembers = 64;

bool isDigit(char c) { return c >= '0' && c <= '9'; }

int hexValue(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

/**
 * Length of the well-formed UTF-8 sequence at p (2 to 4 bytes; the caller handles ASCII), or 0:
 * overlong forms, surrogates, code points above U+10FFFF and noncharacters are refused.
 */
int utf8Length(const unsigned char *p, const unsigned char *end)
{
    const unsigned char c = p[0];
    auto cont = [&](int i, unsigned char lo = 0x80, unsigned char hi = 0xBF) {
        return p + i < end && p[i] >= lo && p[i] <= hi;
    };
    char32_t cp = 0;
    int n = 0;
    if (c >= 0xC2 && c <= 0xDF) {
        if (!cont(1))
            return 0;
        cp = char32_t(c & 0x1F) << 6 | (p[1] & 0x3F);
        n = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
        const unsigned char lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
        if (!cont(1, lo, hi) || !cont(2))
            return 0;
        cp = char32_t(c & 0x0F) << 12 | char32_t(p[1] & 0x3F) << 6 | (p[2] & 0x3F);
        n = 3;
    } else if (c >= 0xF0 && c <= 0xF4) {
        const unsigned char lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
        if (!cont(1, lo, hi) || !cont(2) || !cont(3))
            return 0;
        cp = char32_t(c & 0x07) << 18 | char32_t(p[1] & 0x3F) << 12 | char32_t(p[2] & 0x3F) << 6 | (p[3] & 0x3F);
        n = 4;
    } else {
        return 0;
    }
    if ((cp >= 0xFDD0 && cp <= 0xFDEF) || (cp & 0xFFFE) == 0xFFFE)
        return 0;
    return n;
}

} // namespace

// --- values ------------------------------------------------------------------

QJsonValue::Type FlatJsonValue::type() const
{
    return mTree ? mTree->mNodes[mNode].type : QJsonValue::Undefined;
}

bool FlatJsonValue::toBool() const
{
    return isBool() && mTree->mNodes[mNode].number != 0.0;
}

double FlatJsonValue::toDouble() const
{
    return isDouble() ? mTree->mNodes[mNode].number : 0.0;
}

QString FlatJsonValue::toString() const
{
    if (!isString())
        return {};
    const FlatJsonTree::Node &n = mTree->mNodes[mNode];
    QString out;
    FlatJsonTree::decode(mTree->mBase + n.first, n.count, n.escaped, out);
    return out;
}

int FlatJsonValue::size() const
{
    const QJsonValue::Type t = type();
    return t == QJsonValue::Array || t == QJsonValue::Object ? int(mTree->mNodes[mNode].count) : 0;
}

FlatJsonValue FlatJsonValue::operator[](int i) const
{
    if (!isArray() || i < 0 || i >= size())
        return {};
    return FlatJsonValue(mTree, mTree->mChildren[mTree->mNodes[mNode].first + std::uint32_t(i)]);
}

FlatJsonValue FlatJsonValue::valueOfUtf8(const char *key, qsizetype size) const
{
    if (!isObject())
        return {};
    const FlatJsonTree::Node &o = mTree->mNodes[mNode];
    for (std::uint32_t m = 0; m < o.count; ++m) {
        const std::uint32_t k = mTree->mChildren[o.first + 2 * m];
        const FlatJsonTree::Node &kn = mTree->mNodes[k];
        bool same = false;
        if (!kn.escaped) {
            same = qsizetype(kn.count) == size && std::memcmp(mTree->mBase + kn.first, key, size_t(size)) == 0;
        } else {
            QString decoded;
            FlatJsonTree::decode(mTree->mBase + kn.first, kn.count, true, decoded);
            same = decoded == QString::fromUtf8(key, size);
        }
        if (same)
            return FlatJsonValue(mTree, mTree->mChildren[o.first + 2 * m + 1]);
    }
    return {};
}

FlatJsonValue FlatJsonValue::value(QLatin1String key) const
{
    for (char c : key)
        if (static_cast<unsigned char>(c) >= 0x80)
            return value(QString(key));
    return valueOfUtf8(key.data(), key.size());
}

FlatJsonValue FlatJsonValue::value(const QString &key) const
{
    const QByteArray utf8 = key.toUtf8();
    return valueOfUtf8(utf8.constData(), utf8.size());
}

// --- parsing -----------------------------------------------------------------

const char *FlatJsonTree::skipSpace(const char *pos, const char *end)
{
    while (pos < end && (*pos == ' ' || *pos == '\n' || *pos == '\r' || *pos == '\t'))
        ++pos;
    return pos;
}

bool FlatJsonTree::parse(const char *&pos, const char *end)
{
    mNodes.clear();
    mChildren.clear();
    mStack.clear();
    mBase = pos;
    std::uint32_t root = 0;
    return parseValue(pos, end, 0, root);
}

bool FlatJsonTree::parseString(const char *&pos, const char *end, QString &out)
{
    FlatJsonTree scratch;
    scratch.mBase = pos;
    std::uint32_t node = 0;
    scratch.mNodes.emplace_back();
    if (!scratch.scanString(pos, end, node))
        return false;
    const Node &n = scratch.mNodes[0];
    return decode(scratch.mBase + n.first, n.count, n.escaped, out);
}

bool FlatJsonTree::scanString(const char *&pos, const char *end, std::uint32_t &node)
{
    // pos is at the opening quote; the node exists already.
    const char *p = pos + 1;
    bool escaped = false;
    const char *start = p;
    while (true) {
        if (p >= end)
            return false;
        const unsigned char c = static_cast<unsigned char>(*p);
        if (c == '"')
            break;
        if (c < 0x20)
            return false;
        if (c == '\\') {
            escaped = true;
            if (p + 1 >= end)
                return false;
            const char e = p[1];
            if (e == 'u') {
                if (end - p < 6)
                    return false;
                for (int i = 2; i < 6; ++i)
                    if (hexValue(p[i]) < 0)
                        return false;
                p += 6; // surrogates are checked when decoded (decode() refuses a lone one)
            } else if (e == '"' || e == '\\' || e == '/' || e == 'b' || e == 'f' || e == 'n' || e == 'r' || e == 't') {
                p += 2;
            } else {
                return false;
            }
        } else if (c < 0x80) {
            ++p;
        } else {
            const int n = utf8Length(reinterpret_cast<const unsigned char *>(p), reinterpret_cast<const unsigned char *>(end));
            if (n == 0)
                return false;
            p += n;
        }
    }
    Node &n = mNodes[node];
    n.type = QJsonValue::String;
    n.escaped = escaped;
    n.first = std::uint32_t(start - mBase);
    n.count = std::uint32_t(p - start);
    pos = p + 1;
    if (escaped) {
        // Lone surrogates are refused now, so that a tree that parsed reads without failing.
        QString check;
        if (!decode(start, n.count, true, check))
            return false;
    }
    return true;
}

bool FlatJsonTree::decode(const char *text, qsizetype size, bool escaped, QString &out)
{
    if (!escaped) {
        out = QString::fromUtf8(text, size);
        return true;
    }
    out.clear();
    out.reserve(size);
    const char *p = text, *end = text + size;
    while (p < end) {
        const char *run = p;
        while (p < end && *p != '\\')
            ++p;
        if (p > run)
            out += QString::fromUtf8(run, p - run);
        if (p >= end)
            break;
        const char e = p[1];
        if (e != 'u') {
            const char c = e == 'b' ? '\b' : e == 'f' ? '\f' : e == 'n' ? '\n' : e == 'r' ? '\r' : e == 't' ? '\t' : e;
            out += QLatin1Char(c);
            p += 2;
            continue;
        }
        auto hex4 = [](const char *h) {
            return char16_t(hexValue(h[0]) << 12 | hexValue(h[1]) << 8 | hexValue(h[2]) << 4 | hexValue(h[3]));
        };
        const char16_t u = hex4(p + 2);
        p += 6;
        if (QChar::isLowSurrogate(u))
            return false;
        if (QChar::isHighSurrogate(u)) {
            if (end - p < 6 || p[0] != '\\' || p[1] != 'u')
                return false;
            const char16_t low = hex4(p + 2);
            if (!QChar::isLowSurrogate(low))
                return false;
            out += QChar(u);
            out += QChar(low);
            p += 6;
            continue;
        }
        out += QChar(u);
    }
    return true;
}

bool FlatJsonTree::parseNumber(const char *&pos, const char *end, std::uint32_t &node)
{
    // The grammar exactly (QJsonDocument is more lenient; what it alone accepts is read by it).
    const char *p = pos;
    if (p < end && *p == '-')
        ++p;
    if (p >= end || !isDigit(*p))
        return false;
    if (*p == '0')
        ++p;
    else
        while (p < end && isDigit(*p))
            ++p;
    bool integral = true;
    if (p < end && *p == '.') {
        integral = false;
        ++p;
        if (p >= end || !isDigit(*p))
            return false;
        while (p < end && isDigit(*p))
            ++p;
    }
    if (p < end && (*p == 'e' || *p == 'E')) {
        integral = false;
        ++p;
        if (p < end && (*p == '+' || *p == '-'))
            ++p;
        if (p >= end || !isDigit(*p))
            return false;
        while (p < end && isDigit(*p))
            ++p;
    }
    double value = 0.0;
    bool done = false;
    if (integral) {
        // As QJsonDocument: an integer that fits 64 bits is kept as one (so -0 is 0).
        long long n = 0;
        const auto r = std::from_chars(pos, p, n);
        if (r.ec == std::errc() && r.ptr == p) {
            value = double(n);
            done = true;
        }
    }
    if (!done) {
        const auto r = std::from_chars(pos, p, value);
        if (r.ec != std::errc() || r.ptr != p || !std::isfinite(value))
            return false;
    }
    Node &n = mNodes[node];
    n.type = QJsonValue::Double;
    n.number = value;
    pos = p;
    return true;
}

bool FlatJsonTree::parseValue(const char *&pos, const char *end, int depth, std::uint32_t &node)
{
    pos = skipSpace(pos, end);
    if (pos >= end || depth > kMaxDepth)
        return false;
    node = std::uint32_t(mNodes.size());
    mNodes.emplace_back();
    const char c = *pos;
    if (c == '"')
        return scanString(pos, end, node);
    if (c == '-' || isDigit(c))
        return parseNumber(pos, end, node);
    auto literal = [&](const char *word, size_t size, QJsonValue::Type type, double value) {
        if (size_t(end - pos) < size || std::memcmp(pos, word, size) != 0)
            return false;
        pos += size;
        mNodes[node].type = type;
        mNodes[node].number = value;
        return true;
    };
    if (c == 't')
        return literal("true", 4, QJsonValue::Bool, 1.0);
    if (c == 'f')
        return literal("false", 5, QJsonValue::Bool, 0.0);
    if (c == 'n')
        return literal("null", 4, QJsonValue::Null, 0.0);
    if (c != '{' && c != '[')
        return false;

    const bool object = c == '{';
    const char close = object ? '}' : ']';
    const size_t stackBase = mStack.size();
    ++pos;
    pos = skipSpace(pos, end);
    if (pos < end && *pos == close) {
        ++pos;
    } else {
        while (true) {
            pos = skipSpace(pos, end);
            if (object) {
                if (pos >= end || *pos != '"')
                    return false;
                const std::uint32_t key = std::uint32_t(mNodes.size());
                mNodes.emplace_back();
                std::uint32_t k = key;
                if (!scanString(pos, end, k))
                    return false;
                mStack.push_back(key);
                pos = skipSpace(pos, end);
                if (pos >= end || *pos != ':')
                    return false;
                ++pos;
            }
            std::uint32_t child = 0;
            if (!parseValue(pos, end, depth + 1, child))
                return false;
            mStack.push_back(child);
            pos = skipSpace(pos, end);
            if (pos >= end)
                return false;
            if (*pos == ',') {
                ++pos;
                continue;
            }
            if (*pos != close)
                return false;
            ++pos;
            break;
        }
    }
    const size_t children = mStack.size() - stackBase;
    Node &n = mNodes[node];
    n.type = object ? QJsonValue::Object : QJsonValue::Array;
    n.first = std::uint32_t(mChildren.size());
    n.count = std::uint32_t(object ? children / 2 : children);
    if (object) {
        if (n.count > kMaxMembers)
            return false;
        // A duplicate key (or an escaped one, which could be a duplicate in disguise) is refused:
        // which of two equal keys QJsonDocument keeps is its business.
        for (size_t a = stackBase; a < mStack.size(); a += 2) {
            const Node &ka = mNodes[mStack[a]];
            if (ka.escaped)
                return false;
            for (size_t b = stackBase; b < a; b += 2) {
                const Node &kb = mNodes[mStack[b]];
                if (ka.count == kb.count && std::memcmp(mBase + ka.first, mBase + kb.first, ka.count) == 0)
                    return false;
            }
        }
    }
    mChildren.insert(mChildren.end(), mStack.begin() + std::ptrdiff_t(stackBase), mStack.end());
    mStack.resize(stackBase);
    return true;
}

} // namespace mocapcut
