#include "bvhtokenizer.h"

#include <QStringDecoder>

namespace mocapcut::bvh {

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
