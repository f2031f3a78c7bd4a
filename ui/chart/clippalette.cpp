#include "clippalette.h"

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
    return hues[labelHash(label) % hues.size()];
}

} // namespace mocapcut
