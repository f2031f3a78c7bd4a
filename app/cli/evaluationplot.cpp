#include "evaluationplot.h"

#include "bitmapfont.h"

#include <QCoreApplication>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <map>

namespace mocapcut::cli {

namespace {

/** Draws ASCII text with the bitmap font; (x, y) is the top-left corner of the first cell. */
class BitmapText {
public:
    void draw(QPainter &p, double x, double y, const QString &text, const QColor &color, double scale = 1.0)
    {
        const QByteArray latin = text.toLatin1();
        for (char ch : latin) {
            const int code = static_cast<unsigned char>(ch);
            if (code >= bitmapfont::kFirst && code <= bitmapfont::kLast && code != ' ')
                p.drawImage(QRectF(x, y, bitmapfont::kCellWidth * scale, bitmapfont::kCellHeight * scale), glyph(code, color));
            x += bitmapfont::kCellWidth * scale;
        }
    }
    static double width(const QString &text, double scale = 1.0) { return text.size() * bitmapfont::kCellWidth * scale; }

private:
    const QImage &glyph(int code, const QColor &color)
    {
        const quint64 key = (quint64(color.rgba()) << 8) | quint64(code);
        auto it = mCache.find(key);
        if (it != mCache.end())
            return it->second;
        QImage img(bitmapfont::kCellWidth, bitmapfont::kCellHeight, QImage::Format_ARGB32);
        const char *data = bitmapfont::kGlyphs[code - bitmapfont::kFirst];
        for (int y = 0; y < bitmapfont::kCellHeight; ++y)
            for (int x = 0; x < bitmapfont::kCellWidth; ++x) {
                const char c = data[y * bitmapfont::kCellWidth + x];
                const int v = c <= '9' ? c - '0' : c - 'a' + 10;
                img.setPixel(x, y, qRgba(color.red(), color.green(), color.blue(), v * 17));
            }
        return mCache.emplace(key, img).first->second;
    }
    std::map<quint64, QImage> mCache;
};

} // namespace

QImage renderEvaluationPlot(const QString &title, const std::vector<float> &signal, double frameTime,
                            const std::vector<int> &truth, double toleranceSeconds, const std::vector<PlotRow> &rows,
                            int width)
{
    const int left = 150, right = 30, top = 56, signalHeight = 220, rowHeight = 54, axisHeight = 56;
    const int height = top + signalHeight + rowHeight * static_cast<int>(rows.size()) + axisHeight + 30;
    QImage image(width, height, QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    BitmapText text;

    const int frames = std::max<int>(1, static_cast<int>(signal.size()));
    const double duration = frames * frameTime;
    const double plotW = width - left - right;
    auto xOf = [&](double seconds) { return left + plotW * seconds / std::max(duration, 1e-9); };
    const int chartBottom = top + signalHeight + rowHeight * static_cast<int>(rows.size());

    text.draw(p, left, 12, title, Qt::black, 1.6);

    // Tolerance bands and true cuts over the whole chart.
    for (int cut : truth) {
        const double t = cut * frameTime;
        p.fillRect(QRectF(xOf(t - toleranceSeconds), top, xOf(t + toleranceSeconds) - xOf(t - toleranceSeconds), chartBottom - top),
                   QColor(0, 0, 0, 22));
    }
    QPen truthPen(QColor(20, 20, 20), 1.6, Qt::DashLine);
    p.setPen(truthPen);
    for (int cut : truth)
        p.drawLine(QPointF(xOf(cut * frameTime), top), QPointF(xOf(cut * frameTime), chartBottom));

    // Signal panel.
    p.setPen(QPen(QColor(190, 190, 190), 1));
    p.drawRect(QRectF(left, top, plotW, signalHeight));
    if (!signal.empty()) {
        const auto [lo, hi] = std::minmax_element(signal.begin(), signal.end());
        const double vmin = *lo, vmax = std::max(*hi, *lo + 1e-6f);
        // One min/max pair per pixel column keeps the path small for long takes.
        QPainterPath path;
        const int columns = static_cast<int>(plotW);
        for (int c = 0; c < columns; ++c) {
            const int f0 = static_cast<int>(std::floor(double(c) / columns * frames));
            const int f1 = std::max(f0 + 1, static_cast<int>(std::floor(double(c + 1) / columns * frames)));
            float mn = signal[static_cast<size_t>(f0)], mx = mn;
            for (int f = f0; f < std::min(f1, frames); ++f) {
                mn = std::min(mn, signal[static_cast<size_t>(f)]);
                mx = std::max(mx, signal[static_cast<size_t>(f)]);
            }
            auto yOf = [&](double v) { return top + 8 + (signalHeight - 16) * (1.0 - (v - vmin) / (vmax - vmin)); };
            if (c == 0)
                path.moveTo(left + c, yOf(mn));
            path.lineTo(left + c, yOf(mn));
            path.lineTo(left + c, yOf(mx));
        }
        p.setPen(QPen(QColor(40, 90, 160), 1.4));
        p.drawPath(path);
    }
    text.draw(p, 10, top + 8, QStringLiteral("filtered Q"), QColor(40, 90, 160));
    text.draw(p, 10, top + 26, QStringLiteral("(rad)"), QColor(120, 120, 120));

    // One row of candidate ticks per detector.
    for (size_t r = 0; r < rows.size(); ++r) {
        const PlotRow &row = rows[r];
        const double y0 = top + signalHeight + rowHeight * static_cast<double>(r);
        p.setPen(QPen(QColor(220, 220, 220), 1));
        p.drawLine(QPointF(left, y0 + rowHeight), QPointF(left + plotW, y0 + rowHeight));
        text.draw(p, 10, y0 + 8, row.label, row.color.darker(130), 1.2);
        text.draw(p, 10, y0 + 30, row.stats, QColor(90, 90, 90));
        for (size_t k = 0; k < row.frames.size(); ++k) {
            const double x = xOf(row.frames[k] * frameTime);
            const bool hit = k < row.matched.size() && row.matched[k];
            p.setPen(QPen(row.color.darker(120), 2.0));
            p.drawLine(QPointF(x, y0 + 6), QPointF(x, y0 + rowHeight - 22));
            const QRectF marker(x - 5, y0 + rowHeight - 19, 10, 10);
            if (hit) {
                p.setBrush(row.color);
                p.drawEllipse(marker);
            } else {
                p.setBrush(Qt::white);
                p.drawEllipse(marker);
            }
            p.setBrush(Qt::NoBrush);
        }
    }

    // Time axis.
    p.setPen(QPen(QColor(60, 60, 60), 1));
    p.drawLine(QPointF(left, chartBottom), QPointF(left + plotW, chartBottom));
    const double stepSeconds = duration > 120 ? 20 : duration > 60 ? 10 : duration > 20 ? 5 : duration > 8 ? 2 : 1;
    for (double t = 0; t <= duration + 1e-9; t += stepSeconds) {
        const double x = xOf(t);
        p.drawLine(QPointF(x, chartBottom), QPointF(x, chartBottom + 6));
        const QString label = QString::number(t, 'f', 0);
        text.draw(p, x - BitmapText::width(label) / 2, chartBottom + 8, label, QColor(60, 60, 60));
    }
    const QString axis = QStringLiteral("time (s)");
    text.draw(p, left + plotW / 2 - BitmapText::width(axis) / 2, chartBottom + 26, axis, QColor(60, 60, 60));
    const QString legend = QStringLiteral("dashed: true cuts, grey band: +-%1 s;  filled dot: candidate matched, hollow: extra")
                               .arg(toleranceSeconds, 0, 'g', 3);
    text.draw(p, left, height - 22, legend, QColor(90, 90, 90));
    p.end();
    return image;
}

} // namespace mocapcut::cli
