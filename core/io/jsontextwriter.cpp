// SPDX-License-Identifier: GPL-3.0-or-later
#include "jsontextwriter.h"

#include <QLocale>

#include <cmath>

namespace mocapcut {

namespace {
char hexDigit(uint v)
{
    return static_cast<char>(v < 10 ? '0' + v : 'a' + v - 10);
}

constexpr qsizetype kFlushBytes = 64 * 1024;

/** Latin-1 text that needs no escape and is the same in UTF-8 (the keys of our listings). */
bool isPlainAscii(QLatin1String s)
{
    for (const char c : s)
        if (static_cast<uchar>(c) < 0x20 || static_cast<uchar>(c) >= 0x80 || c == '"' || c == '\\')
            return false;
    return true;
}

void appendUnicodeEscape(QByteArray &out, char16_t u)
{
    out += "\\u";
    out += hexDigit((u >> 12) & 0xf);
    out += hexDigit((u >> 8) & 0xf);
    out += hexDigit((u >> 4) & 0xf);
    out += hexDigit(u & 0xf);
}
} // namespace

JsonTextWriter::JsonTextWriter(Sink sink)
    : mSink(std::move(sink))
{
    if (mSink)
        mOut.reserve(kFlushBytes + 4096);
}

void JsonTextWriter::maybeFlush()
{
    if (mSink && mOut.size() >= kFlushBytes)
        flush();
}

void JsonTextWriter::flush()
{
    if (!mSink || mOut.isEmpty())
        return;
    mSink(mOut);
    mOut.resize(0); // keeps the capacity: the same pages serve the next 64 KB
}

void JsonTextWriter::appendEscaped(QByteArray &out, QStringView s)
{
    const char16_t *p = s.utf16();
    const char16_t *const end = p + s.size();
    while (p != end) {
        const char16_t u = *p++;
        if (u < 0x80) {
            if (u >= 0x20 && u != '"' && u != '\\') {
                out += static_cast<char>(u);
                continue;
            }
            switch (u) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case 0x8: out += "\\b"; break;
            case 0xc: out += "\\f"; break;
            case 0xa: out += "\\n"; break;
            case 0xd: out += "\\r"; break;
            case 0x9: out += "\\t"; break;
            default: appendUnicodeEscape(out, u); break;
            }
        } else if (u < 0x800) {
            out += static_cast<char>(0xc0 | (u >> 6));
            out += static_cast<char>(0x80 | (u & 0x3f));
        } else if (u < 0xd800 || u > 0xdfff) {
            out += static_cast<char>(0xe0 | (u >> 12));
            out += static_cast<char>(0x80 | ((u >> 6) & 0x3f));
            out += static_cast<char>(0x80 | (u & 0x3f));
        } else if (u <= 0xdbff && p != end && *p >= 0xdc00 && *p <= 0xdfff) {
            const char32_t c = 0x10000 + ((char32_t(u) - 0xd800) << 10) + (char32_t(*p++) - 0xdc00);
            out += static_cast<char>(0xf0 | (c >> 18));
            out += static_cast<char>(0x80 | ((c >> 12) & 0x3f));
            out += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
            out += static_cast<char>(0x80 | (c & 0x3f));
        } else {
            // A lone surrogate is not UTF-8: Qt writes it as an escape.
            appendUnicodeEscape(out, u);
        }
    }
}

void JsonTextWriter::beforeValue()
{
    if (mStack.empty())
        return;
    Level &level = mStack.back();
    Q_ASSERT(level.object == mHaveKey);
    if (mHaveKey) {
        mHaveKey = false; // key() wrote the separator, the indent and the key
        return;
    }
    if (level.items++ > 0)
        mOut += ",\n";
    mOut.append(4 * static_cast<qsizetype>(mStack.size()), ' ');
}

void JsonTextWriter::keyPrefix()
{
    Level &level = mStack.back();
    if (level.items++ > 0)
        mOut += ",\n";
    mOut.append(4 * static_cast<qsizetype>(mStack.size()), ' ');
    mOut += '"';
}

void JsonTextWriter::key(QStringView name)
{
    Q_ASSERT(!mStack.empty() && mStack.back().object && !mHaveKey);
#ifndef QT_NO_DEBUG
    Level &level = mStack.back();
    Q_ASSERT_X(level.items == 0 || level.lastKey < name, "JsonTextWriter::key", "keys must come in QJsonObject's (sorted) order");
    level.lastKey = name.toString();
#endif
    keyPrefix();
    appendEscaped(mOut, name);
    mOut += "\": ";
    mHaveKey = true;
}

void JsonTextWriter::key(QLatin1String name)
{
    if (!isPlainAscii(name)) {
        key(QStringView(QString(name)));
        return;
    }
    Q_ASSERT(!mStack.empty() && mStack.back().object && !mHaveKey);
#ifndef QT_NO_DEBUG
    Level &level = mStack.back();
    Q_ASSERT_X(level.items == 0 || level.lastKey < name, "JsonTextWriter::key", "keys must come in QJsonObject's (sorted) order");
    level.lastKey = QString(name);
#endif
    keyPrefix();
    mOut.append(name.data(), name.size());
    mOut += "\": ";
    mHaveKey = true;
}

void JsonTextWriter::open(char bracket)
{
    beforeValue();
    mOut += bracket;
    mOut += '\n';
    Level level;
    level.object = bracket == '{';
    mStack.push_back(level);
}

void JsonTextWriter::close(char bracket)
{
    Q_ASSERT(!mStack.empty() && !mHaveKey);
    if (mStack.back().items > 0)
        mOut += '\n';
    mStack.pop_back();
    mOut.append(4 * static_cast<qsizetype>(mStack.size()), ' ');
    mOut += bracket;
    if (mStack.empty())
        mOut += '\n';
    maybeFlush();
}

void JsonTextWriter::beginObject() { open('{'); }
void JsonTextWriter::endObject() { close('}'); }
void JsonTextWriter::beginArray() { open('['); }
void JsonTextWriter::endArray() { close(']'); }

void JsonTextWriter::value(const QString &text)
{
    beforeValue();
    mOut += '"';
    appendEscaped(mOut, text);
    mOut += '"';
}

void JsonTextWriter::value(QLatin1String text)
{
    if (!isPlainAscii(text)) {
        value(QString(text));
        return;
    }
    beforeValue();
    mOut += '"';
    mOut.append(text.data(), text.size());
    mOut += '"';
}

void JsonTextWriter::value(bool b)
{
    beforeValue();
    mOut += b ? "true" : "false";
}

void JsonTextWriter::value(qint64 n)
{
    beforeValue();
    mOut += QByteArray::number(n);
}

void JsonTextWriter::value(double d)
{
    beforeValue();
    if (std::isfinite(d))
        mOut += QByteArray::number(d, 'g', QLocale::FloatingPointShortest);
    else
        mOut += "null";
}

void JsonTextWriter::null()
{
    beforeValue();
    mOut += "null";
}

} // namespace mocapcut
