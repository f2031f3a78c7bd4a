// SPDX-License-Identifier: GPL-3.0-or-later
#include "clippalette.h"

#include <QHash>

#include <array>

namespace mocapcut {

quint32 labelHash(const QString &label)
{
    // FNV-1a over the case-folded UTF-8: the same on every machine, Qt version and run
    // (qHash() may differ between CPUs and builds), so a label keeps its colour.
    quint32 h = 2166136261u;
    for (const char byte : label.trimmed().toCaseFolded().toUtf8()) {
        h ^= static_cast<quint8>(byte);
        h *= 16777619u;
    }
    return h;
}

QColor clipColor(const QString &label, int clipIndex)
{
    if (label.trimmed().isEmpty())
        return clipIndex % 2 == 0 ? QColor(0x3a, 0x40, 0x4a) : QColor(0x31, 0x36, 0x3e);
    // Muted hues that stay readable under light text on a dark plot.
    static const std::array<QColor, 10> hues = {
        QColor(0x2f, 0x5d, 0x7c), QColor(0x6b, 0x4f, 0x1d), QColor(0x2e, 0x6a, 0x4f),
        QColor(0x6e, 0x33, 0x4a), QColor(0x4b, 0x45, 0x7a), QColor(0x2c, 0x66, 0x6a),
        QColor(0x70, 0x45, 0x2c), QColor(0x4f, 0x62, 0x2a), QColor(0x5e, 0x3a, 0x6e),
        QColor(0x3c, 0x52, 0x70)};
    // Each label seen in this run claims a hue: its hash's, or the next one no other label has,
    // so up to ten labels never share a colour (Twist and KneeRaise hash to the same hue). A
    // project's labels come in the same order every time it opens, so they keep their colours.
    static QHash<QString, size_t> claimed;
    static std::array<bool, hues.size()> taken{};
    const QString key = label.trimmed().toCaseFolded();
    auto it = claimed.constFind(key);
    if (it == claimed.constEnd()) {
        const size_t preferred = labelHash(key) % hues.size();
        size_t hue = preferred;
        for (size_t step = 0; step < hues.size() && taken[hue]; ++step)
            hue = (hue + 1) % hues.size();
        if (taken[hue])
            hue = preferred; // more than ten labels: colours repeat
        taken[hue] = true;
        it = claimed.insert(key, hue);
    }
    return hues[*it];
}

} // namespace mocapcut
