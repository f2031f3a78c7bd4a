// SPDX-License-Identifier: GPL-3.0-or-later
#include "bvhtokenizer.h"

#include "bvhmotionparser.h"
#include "model/loaderror.h"
#include "takereader.h"

#include <QCoreApplication>
#include <QLocale>
#include <QStringDecoder>
#include <algorithm>
#include <cstring>

namespace mocapcut::bvh {

namespace {

/** A limit for messages, e.g. "1 MiB". */
QString sizeText(qint64 bytes)
{
    return QLocale().formattedDataSize(bytes, bytes % 1024 == 0 ? 0 : 1);
}

} // namespace

bool checkText(const char *begin, const char *end, const QString &displayName, const ReadLimits &limits,
               LoadError &error)
{
    auto fail = [&](int line, const QString &message) {
        error.file = displayName;
        error.line = line;
        error.column = 0;
        error.message = message;
        return false;
    };
    const char *p = begin;
    if (end - p >= 3 && static_cast<unsigned char>(p[0]) == 0xEF && static_cast<unsigned char>(p[1]) == 0xBB
        && static_cast<unsigned char>(p[2]) == 0xBF)
        p += 3;
    else if (end - p >= 2
             && ((static_cast<unsigned char>(p[0]) == 0xFF && static_cast<unsigned char>(p[1]) == 0xFE)
                 || (static_cast<unsigned char>(p[0]) == 0xFE && static_cast<unsigned char>(p[1]) == 0xFF)))
        return true; // UTF-16: the header parser refuses it at byte 0, naming the encoding
    const qint64 maxLine = std::max<qint64>(limits.maxLineBytes, 1);
    const char *const headerEnd = end - p > limits.maxHeaderBytes ? p + std::max<qint64>(limits.maxHeaderBytes, 0) : end;
    int line = 1;
    int afterMotion = -1; // non-blank lines since the MOTION line; -1 before it
    bool first = true;
    while (p < end && afterMotion < 2) {
        if (p >= headerEnd)
            return fail(line, QCoreApplication::translate("BvhReader", "the first %1 of the file hold no complete MOTION header; this does not look like a BVH file")
                                  .arg(sizeText(limits.maxHeaderBytes)));
        const char *lineStart = p;
        const char *stop = end - p > maxLine ? p + maxLine : end;
        while (p < stop && !isLineBreak(*p))
            ++p;
        if (p == stop && p < end && !isLineBreak(*p))
            return fail(line, QCoreApplication::translate("BvhReader", "line %1 is longer than %2; this does not look like a BVH file")
                                  .arg(line).arg(sizeText(maxLine)));
        const char *w = lineStart;
        while (w < p && isSpace(*w))
            ++w;
        if (w < p) {
            const char *wordEnd = w;
            while (wordEnd < p && !isSpace(*wordEnd) && *wordEnd != '{' && *wordEnd != '}')
                ++wordEnd;
            const std::string_view word(w, static_cast<size_t>(wordEnd - w));
            if (first) {
                first = false;
                if (!equalsNoCase(word, "HIERARCHY"))
                    return true; // the header parser refuses this word, which lies on a checked line
            } else if (afterMotion >= 0) {
                ++afterMotion; // "Frames:" and "Frame Time:"
            } else if (equalsNoCase(word, "MOTION")) {
                afterMotion = 0;
            }
        }
        if (p < end) {
            const char c = *p++;
            if (c == '\r' && p < end && *p == '\n')
                ++p;
        }
        ++line;
    }
    if (p >= end)
        return true;

    // The motion rows [p, end): only their far end is looked at, so this stays cheap.
    if (end - p >= BvhMotionParser::parallelThreshold) {
        // The parallel row parser counts every line before it parses one, so a zero-filled
        // tail would cost a walk over the whole file; smaller files reach it row by row.
        constexpr qint64 kTail = 4096;
        const char *tail = end - kTail;
        if (const void *nul = std::memchr(tail, 0, static_cast<size_t>(kTail)))
            return fail(0, QCoreApplication::translate("BvhReader", "the file ends in binary data (a NUL byte at byte %1 of %2); it is damaged or incomplete")
                               .arg(static_cast<const char *>(nul) - begin + 1)
                               .arg(end - begin));
    }
    // A row is never longer than a line may be.
    const char *floor = end - p > maxLine ? end - maxLine : p;
    const char *q = end;
    while (q > floor && isSpace(q[-1]))
        --q;
    while (q > floor && !isLineBreak(q[-1]))
        --q;
    if (q == floor && floor > p && !isLineBreak(floor[-1]))
        return fail(0, QCoreApplication::translate("BvhReader", "the last line of the file is longer than %1; the file is damaged or not a BVH file")
                           .arg(sizeText(maxLine)));
    return true;
}

TextPosition locate(const char *begin, const char *end, const char *pos)
{
    TextPosition where;
    const char *lineStart = begin;
    for (const char *p = begin; p < pos; ++p) {
        // The CR of a CRLF does not end the line; its LF does.
        if (*p == '\n' || (*p == '\r' && !(p + 1 < end && p[1] == '\n'))) {
            ++where.line;
            lineStart = p + 1;
        }
    }
    int column = 1;
    for (const char *p = lineStart; p < pos; ++p)
        if ((static_cast<unsigned char>(*p) & 0xC0) != 0x80) // count UTF-8 lead bytes only
            ++column;
    where.column = column;
    return where;
}

QString excerpt(const char *pos, const char *end)
{
    constexpr int maxChars = 24;
    const char *p = pos;
    while (p < end && !isSpace(*p) && p - pos < maxChars * 4)
        ++p;
    QString text;
    bool shortened = false;
    const QString decoded = decodeName(std::string_view(pos, static_cast<size_t>(p - pos)));
    for (QChar c : decoded) {
        if (text.size() >= maxChars) {
            shortened = true;
            break;
        }
        if (c.unicode() < 0x20 || c.unicode() == 0x7f)
            text += QStringLiteral("\\x%1").arg(c.unicode(), 2, 16, QLatin1Char('0'));
        else
            text += c;
    }
    if (shortened || (p < end && !isSpace(*p)))
        text += QChar(0x2026); // …
    return text;
}

QString decodeName(std::string_view bytes)
{
    QStringDecoder decoder(QStringDecoder::Utf8, QStringDecoder::Flag::Stateless);
    QString text = decoder.decode(QByteArrayView(bytes.data(), static_cast<qsizetype>(bytes.size())));
    if (decoder.hasError())
        return QString::fromLatin1(bytes.data(), static_cast<qsizetype>(bytes.size()));
    return text;
}

bool equalsNoCase(std::string_view a, std::string_view b)
{
    if (a.size() != b.size())
        return false;
    for (size_t i = 0; i < a.size(); ++i) {
        char x = a[i];
        char y = b[i];
        if (x >= 'A' && x <= 'Z')
            x = static_cast<char>(x - 'A' + 'a');
        if (y >= 'A' && y <= 'Z')
            y = static_cast<char>(y - 'A' + 'a');
        if (x != y)
            return false;
    }
    return true;
}

std::string_view BvhTokenizer::peekWord() const
{
    const char *p = mPos;
    while (p < mEnd && isSpace(*p))
        ++p;
    if (p >= mEnd)
        return {};
    const char *start = p;
    if (*p == '{' || *p == '}')
        return std::string_view(start, 1);
    while (p < mEnd && !isSpace(*p) && *p != '{' && *p != '}')
        ++p;
    return std::string_view(start, static_cast<size_t>(p - start));
}

std::string_view BvhTokenizer::readWord()
{
    skipWhitespace();
    std::string_view word = peekWord();
    mPos += word.size();
    return word;
}

std::string_view BvhTokenizer::readName()
{
    skipBlanks();
    const char *start = mPos;
    while (mPos < mEnd && !isLineBreak(*mPos) && *mPos != '{')
        ++mPos;
    const char *stop = mPos;
    while (stop > start && isSpace(stop[-1]))
        --stop;
    return std::string_view(start, static_cast<size_t>(stop - start));
}

} // namespace mocapcut::bvh
