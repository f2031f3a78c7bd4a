// SPDX-License-Identifier: GPL-3.0-or-later
#include "textcolumns.h"

#include <QList>
#include <QStringView>
#include <cstdlib>

namespace mocapcut::cli {

namespace {

// The East Asian Wide (W) and Fullwidth (F) blocks of Unicode's EastAsianWidth.txt that
// matter for the CLI's languages: Hangul Jamo, CJK radicals to Yi, Hangul syllables,
// CJK compatibility, vertical and fullwidth forms, and the supplementary ideograph planes.
// (glibc's wcwidth() would do this too, but only under a UTF-8 LC_CTYPE, which the CLI
// cannot rely on: it must line up the same under LANG=C --lang zh_CN.)
bool isWide(char32_t c)
{
    return (c >= 0x1100 && c <= 0x115F) || (c >= 0x2E80 && c <= 0x303E) || (c >= 0x3041 && c <= 0x33FF)
        || (c >= 0x3400 && c <= 0x4DBF) || (c >= 0x4E00 && c <= 0x9FFF) || (c >= 0xA000 && c <= 0xA4CF)
        || (c >= 0xAC00 && c <= 0xD7A3) || (c >= 0xF900 && c <= 0xFAFF) || (c >= 0xFE30 && c <= 0xFE4F)
        || (c >= 0xFF00 && c <= 0xFF60) || (c >= 0xFFE0 && c <= 0xFFE6) || (c >= 0x20000 && c <= 0x3FFFD);
}

} // namespace

int displayWidth(const QString &text)
{
    int width = 0;
    for (const char32_t c : QStringView(text).toUcs4()) {
        const QChar::Category category = QChar::category(c);
        if (category == QChar::Mark_NonSpacing || category == QChar::Mark_Enclosing || category == QChar::Other_Format)
            continue;
        width += isWide(c) ? 2 : 1;
    }
    return width;
}

QString padToWidth(const QString &text, int fieldWidth)
{
    const int missing = std::abs(fieldWidth) - displayWidth(text);
    if (missing <= 0)
        return text;
    const QString fill(missing, QLatin1Char(' '));
    return fieldWidth < 0 ? text + fill : fill + text;
}

} // namespace mocapcut::cli
