// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QtGlobal>
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>

namespace mocapcut {
struct LoadError;
struct ReadLimits;
} // namespace mocapcut

namespace mocapcut::bvh {

/** 1-based line and column of a byte in BVH text (columns count UTF-8 characters). */
struct TextPosition {
    int line = 1;
    int column = 1;
};

/**
 * Where pos lies in the text starting at begin. CR, LF and CRLF each end one
 * line, so mixed endings give the numbers an editor shows. Only called when an
 * error is reported, which keeps line counting out of the hot loops.
 */
TextPosition locate(const char *begin, const char *end, const char *pos);

/** The token at pos for messages: up to the next whitespace, shortened, control bytes as \xNN. */
QString excerpt(const char *pos, const char *end);

/** Bytes as a QString: UTF-8 when valid, otherwise Latin-1 (old exporters). */
QString decodeName(std::string_view bytes);

/**
 * Cheap checks before parsing, so that a huge file of garbage is refused at once
 * instead of being walked byte by byte by a tokenizer loop (every such loop stops
 * at whitespace, so bounded lines bound them all):
 * - every line of the text before the first motion row (the HIERARCHY and the
 *   MOTION header, at most limits.maxHeaderBytes in all) is at most
 *   limits.maxLineBytes long; when the first word is not HIERARCHY only line 1 is
 *   checked, which the header parser then refuses;
 * - the last line is at most limits.maxLineBytes long and, for a motion part large
 *   enough to be parsed in parallel (which first counts every line), the last 4 KiB
 *   hold no NUL byte (a zero-filled tail: an interrupted copy or download).
 * Returns false with error filled (file = displayName); costs O(header + 1 MiB).
 */
bool checkText(const char *begin, const char *end, const QString &displayName, const ReadLimits &limits,
               LoadError &error);

/** Case-insensitive ASCII comparison (BVH keywords come in any letter case). */
bool equalsNoCase(std::string_view a, std::string_view b);

constexpr bool isBlank(char c) { return c == ' ' || c == '\t'; }
constexpr bool isLineBreak(char c) { return c == '\n' || c == '\r'; }
constexpr bool isSpace(char c) { return isBlank(c) || isLineBreak(c) || c == '\f' || c == '\v'; }

/** Outcome of scanning one number. */
enum class NumberStatus { Ok, NotANumber, NonFinite, OutOfRange };

/**
 * Scans a locale-independent decimal number at p (which must be < end) and
 * advances p past it. The number must be followed by whitespace or the end of
 * the text, so "1.5abc" and "0,5" are NotANumber rather than 1.5 and 0. A
 * leading '+' is accepted; NaN and infinities are rejected. Values too small
 * for the type become 0 (or a denormal), values too large are OutOfRange.
 * Inline because it is the MOTION hot path.
 */
template <typename T>
inline NumberStatus scanNumber(const char *&p, const char *end, T &value)
{
    const char *s = p;
    if (*s == '+' && s + 1 < end && (s[1] == '.' || (s[1] >= '0' && s[1] <= '9')))
        ++s;
    if constexpr (sizeof(T) == sizeof(float)) {
        // Fast path for what BVH rows are made of ("-12.3456"): at most 7 significant
        // digits and 10 decimals. Then the digits and the power of ten are exact floats
        // and one IEEE division rounds correctly, giving exactly what from_chars gives
        // (Clinger's fast path); anything else falls through to from_chars.
        static constexpr float powers[] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f, 1e10f};
        const char *q = s;
        const bool negative = q < end && *q == '-';
        q += negative ? 1 : 0;
        quint32 mantissa = 0;
        int significant = 0;
        int decimals = 0;
        int digits = 0;
        for (; q < end && *q >= '0' && *q <= '9'; ++q, ++digits) {
            mantissa = mantissa * 10 + quint32(*q - '0');
            significant += mantissa != 0 ? 1 : 0;
        }
        if (q < end && *q == '.')
            for (++q; q < end && *q >= '0' && *q <= '9'; ++q, ++digits, ++decimals) {
                mantissa = mantissa * 10 + quint32(*q - '0');
                significant += mantissa != 0 ? 1 : 0;
            }
        if (digits > 0 && significant <= 7 && decimals <= 10 && (q >= end || isSpace(*q))) {
            const float v = static_cast<float>(mantissa) / powers[decimals];
            value = negative ? -v : v;
            p = q;
            return NumberStatus::Ok;
        }
    }
    std::from_chars_result r = std::from_chars(s, end, value);
    if (Q_UNLIKELY(r.ec != std::errc())) {
        if (r.ec != std::errc::result_out_of_range)
            return NumberStatus::NotANumber;
        // Underflow is harmless (a tiny value), overflow is not: tell them apart
        // by the sign of the decimal exponent.
        bool negativeExponent = false;
        for (const char *q = s; q < r.ptr; ++q)
            if ((*q == 'e' || *q == 'E') && q + 1 < r.ptr && q[1] == '-')
                negativeExponent = true;
        if (!negativeExponent)
            return NumberStatus::OutOfRange;
        value = T(0);
        if constexpr (sizeof(T) < sizeof(double)) {
            double wide = 0.0; // keeps a denormal float instead of flushing it to 0
            if (std::from_chars(s, r.ptr, wide).ec == std::errc())
                value = static_cast<T>(wide);
        }
    }
    if (r.ptr < end && !isSpace(*r.ptr))
        return NumberStatus::NotANumber;
    if (Q_UNLIKELY(!std::isfinite(value)))
        return NumberStatus::NonFinite;
    p = r.ptr;
    return NumberStatus::Ok;
}

/**
 * Pointer-based scanner for the HIERARCHY part of a BVH file. Words are runs
 * of non-whitespace that also stop at '{' and '}', which are words of their own,
 * so "JOINT Spine {" and "}}" tokenize as expected. Positions are plain pointers;
 * locate() turns one into line and column when a message needs it.
 */
class BvhTokenizer {
public:
    BvhTokenizer(const char *begin, const char *end) : mBegin(begin), mPos(begin), mEnd(end) {}

    const char *begin() const { return mBegin; }
    const char *end() const { return mEnd; }
    const char *pos() const { return mPos; }
    void setPos(const char *p) { mPos = p; }
    bool atEnd() const { return mPos >= mEnd; }
    /** At a line break or the end of the text. */
    bool atLineEnd() const { return mPos >= mEnd || isLineBreak(*mPos); }

    /** Skips spaces, tabs and line breaks. */
    void skipWhitespace()
    {
        while (mPos < mEnd && isSpace(*mPos))
            ++mPos;
    }
    /** Skips spaces and tabs, staying on the current line. */
    void skipBlanks()
    {
        while (mPos < mEnd && isBlank(*mPos))
            ++mPos;
    }
    /** The next word without consuming it (after skipWhitespace()); empty at the end. */
    std::string_view peekWord() const;
    /** Consumes and returns the next word (skips whitespace first). */
    std::string_view readWord();
    /**
     * Returns the rest of the current line up to a '{' (not consumed) or the line
     * break, without surrounding blanks. Used for names, which may contain spaces.
     */
    std::string_view readName();

private:
    const char *mBegin;
    const char *mPos;
    const char *mEnd;
};

} // namespace mocapcut::bvh
