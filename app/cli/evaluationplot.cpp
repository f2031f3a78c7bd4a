// SPDX-License-Identifier: GPL-3.0-or-later
#include "evaluationplot.h"

#include <QCoreApplication>
#include <QFont>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace mocapcut::cli {

namespace {

/** Text with its top-left corner at (x, y), in the system sans font (CJK falls back to Noto). */
class PlotText {
public:
    explicit PlotText(QPainter &painter) : mPainter(painter) {}

    void draw(double x, double y, const QString &text, const QColor &color, double pointSize = 10.0, bool bold = false)
    {
        mPainter.setFont(font(pointSize, bold));
        mPainter.setPen(color);
        mPainter.drawText(QPointF(x, y + QFontMetricsF(mPainter.font()).ascent()), text);
    }
    static double width(const QString &text, double pointSize = 10.0, bool bold = false)
    {
        return QFontMetricsF(font(pointSize, bold)).horizontalAdvance(text);
    }

private:
    static QFont font(double pointSize, bool bold)
    {
        QFont f(QStringLiteral("DejaVu Sans"));
        f.setStyleHint(QFont::SansSerif);
        f.setPointSizeF(pointSize);
        f.setBold(bold);
        return f;
    }
    QPainter &mPainter;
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
    PlotText text(p);

    const int frames = std::max<int>(1, static_cast<int>(signal.size()));
    const double duration = frames * frameTime;
    const double plotW = width - left - right;
    auto xOf = [&](double seconds) { return left + plotW * seconds / std::max(duration, 1e-9); };
    const int chartBottom = top + signalHeight + rowHeight * static_cast<int>(rows.size());

    text.draw(left, 10, title, Qt::black, 15.0, true);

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
            const size_t f0 = static_cast<size_t>(std::floor(double(c) / columns * frames));
            const size_t f1 = std::max(f0 + 1, static_cast<size_t>(std::floor(double(c + 1) / columns * frames)));
            float mn = signal[f0], mx = mn;
            for (size_t f = f0; f < std::min(f1, signal.size()); ++f) {
                mn = std::min(mn, signal[f]);
                mx = std::max(mx, signal[f]);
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
    text.draw(10, top + 6, QCoreApplication::translate("EvaluationPlot", "filtered Q"), QColor(40, 90, 160), 11.0);
    text.draw(10, top + 26, QCoreApplication::translate("EvaluationPlot", "(rad)"), QColor(120, 120, 120));

    // One row of candidate ticks per detector.
    for (size_t r = 0; r < rows.size(); ++r) {
        const PlotRow &row = rows[r];
        const double y0 = top + signalHeight + rowHeight * static_cast<double>(r);
        p.setPen(QPen(QColor(220, 220, 220), 1));
        p.drawLine(QPointF(left, y0 + rowHeight), QPointF(left + plotW, y0 + rowHeight));
        text.draw(10, y0 + 6, row.label, row.color.darker(130), 11.0, true);
        text.draw(10, y0 + 28, row.stats, QColor(90, 90, 90), 9.0);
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
        text.draw(x - PlotText::width(label) / 2, chartBottom + 8, label, QColor(60, 60, 60));
    }
    const QString axis = QCoreApplication::translate("EvaluationPlot", "time (s)");
    text.draw(left + plotW / 2 - PlotText::width(axis) / 2, chartBottom + 26, axis, QColor(60, 60, 60));
    const QString legend = QCoreApplication::translate("EvaluationPlot", "dashed: true cuts, grey band: \u00b1%1 s;  filled dot: candidate matched, hollow: extra")
                               .arg(toleranceSeconds, 0, 'g', 3);
    text.draw(left, height - 24, legend, QColor(90, 90, 90));
    p.end();
    return image;
}

} // namespace mocapcut::cli
