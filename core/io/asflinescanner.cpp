// SPDX-License-Identifier: GPL-3.0-or-later
#include "asflinescanner.h"

#include <QCoreApplication>
#include <QLocale>
#include <algorithm>
#include <charconv>
#include <cmath>

namespace mocapcut {

AsfLineScanner::AsfLineScanner(const char *begin, const char *end, qint64 maxLineBytes)
    : mBegin(begin), mPos(begin), mEnd(end), mMaxLine(std::max<qint64>(maxLineBytes, 1))
{
    if (mEnd - mPos >= 3 && static_cast<unsigned char>(mPos[0]) == 0xEF
        && static_cast<unsigned char>(mPos[1]) == 0xBB && static_cast<unsigned char>(mPos[2]) == 0xBF)
        mPos += 3;
    mBegin = mPos;
}

bool AsfLineScanner::next()
{
    mTokens.clear();
    if (mPos >= mEnd || mProblem != Problem::None)
        return false;
    ++mLine;
    const char *lineStart = mPos;
    const char *p = mPos;
    const char *stop = mEnd - p > mMaxLine ? p + mMaxLine : mEnd;
    // Bytes above '\r' are never a line break or NUL: one compare for almost every byte.
    while (p < stop && (static_cast<unsigned char>(*p) > '\r' || (*p != '\n' && *p != '\r' && *p != '\0')))
        ++p;
    if (p < mEnd && *p == '\0') {
        mProblem = Problem::NulByte;
        mProblemColumn = static_cast<int>(p - lineStart) + 1;
        return false;
    }
    if (p == stop && p < mEnd && *p != '\n' && *p != '\r') {
        mProblem = Problem::LineTooLong;
        return false;
    }
    const char *lineEnd = p;
    if (p < mEnd) {
        if (*p == '\r' && p + 1 < mEnd && p[1] == '\n')
            ++p;
        ++p;
    }
    mPos = p;
    mEndColumn = static_cast<int>(lineEnd - lineStart) + 1;

    const char *q = lineStart;
    while (q < lineEnd) {
        while (q < lineEnd && (*q == ' ' || *q == '\t' || *q == '\f' || *q == '\v'))
            ++q;
        if (q >= lineEnd || *q == '#')
            break;
        const char *t = q;
        while (q < lineEnd && *q != ' ' && *q != '\t' && *q != '\f' && *q != '\v')
            ++q;
        mTokens.push_back({std::string_view(t, static_cast<size_t>(q - t)), static_cast<int>(t - lineStart) + 1});
    }
    return true;
}

bool AsfLineScanner::nextNonEmpty()
{
    while (next())
        if (!mTokens.empty())
            return true;
    return false;
}

bool asfParseDouble(std::string_view text, double &value)
{
    const char *b = text.data();
    const char *e = b + text.size();
    if (b < e && *b == '+')
        ++b;
    if (b == e)
        return false;
    auto [ptr, ec] = std::from_chars(b, e, value);
    return ec == std::errc() && ptr == e && std::isfinite(value);
}

bool asfParseInt(std::string_view text, int &value)
{
    const char *b = text.data();
    const char *e = b + text.size();
    if (b < e && *b == '+')
        ++b;
    if (b == e)
        return false;
    auto [ptr, ec] = std::from_chars(b, e, value);
    return ec == std::errc() && ptr == e;
}

bool asfEqualsNoCase(std::string_view a, std::string_view b)
{
    if (a.size() != b.size())
        return false;
    for (size_t i = 0; i < a.size(); ++i) {
        char x = a[i], y = b[i];
        if (x >= 'A' && x <= 'Z')
            x = static_cast<char>(x - 'A' + 'a');
        if (y >= 'A' && y <= 'Z')
            y = static_cast<char>(y - 'A' + 'a');
        if (x != y)
            return false;
    }
    return true;
}

QString asfProblemMessage(const AsfLineScanner &scanner, bool skeleton)
{
    const QString size = QLocale().formattedDataSize(scanner.maxLineBytes(), scanner.maxLineBytes() % 1024 == 0 ? 0 : 1);
    switch (scanner.problem()) {
    case AsfLineScanner::Problem::LineTooLong:
        return skeleton ? QCoreApplication::translate("AsfAmcReader", "line %1 is longer than %2; this does not look like an ASF skeleton file")
                              .arg(scanner.line()).arg(size)
                        : QCoreApplication::translate("AsfAmcReader", "line %1 is longer than %2; this does not look like an AMC motion file")
                              .arg(scanner.line()).arg(size);
    case AsfLineScanner::Problem::NulByte:
        return skeleton ? QCoreApplication::translate("AsfAmcReader", "line %1 contains a NUL byte (binary data); this does not look like an ASF skeleton file")
                              .arg(scanner.line())
                        : QCoreApplication::translate("AsfAmcReader", "line %1 contains a NUL byte (binary data); this does not look like an AMC motion file")
                              .arg(scanner.line());
    case AsfLineScanner::Problem::None:
        break;
    }
    return QString();
}

QString asfTokenText(std::string_view text)
{
    constexpr size_t kMax = 40;
    if (text.size() > kMax)
        return QString::fromUtf8(text.data(), static_cast<qsizetype>(kMax)) + QStringLiteral("…");
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

} // namespace mocapcut
