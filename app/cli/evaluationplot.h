// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>
#include <QImage>
#include <QString>
#include <vector>

namespace mocapcut::cli {

/** One row of the evaluation chart: a detector's candidates and its scores. */
struct PlotRow {
    QString label;            ///< detector id
    QString stats;            ///< e.g. "P 1.00  R 0.93  F1 0.96"
    std::vector<int> frames;  ///< candidate frames
    std::vector<bool> matched;///< per frame: matched a true cut at the chart's tolerance
    QColor color;
};

/**
 * Paints the chart of one take: the filtered Q signal on top, the true cuts as
 * dashed lines with their +-tolerance band across the whole chart, and one row of
 * candidate ticks per detector (filled = matched, hollow = extra). Painted with
 * QPainter into a QImage with the system fonts (translated labels, CJK included).
 * Text needs a QGuiApplication: mocapcut-cli creates one on the offscreen
 * platform when the command line asks for a plot (see main.cpp).
 */
QImage renderEvaluationPlot(const QString &title, const std::vector<float> &signal, double frameTime,
                            const std::vector<int> &truth, double toleranceSeconds, const std::vector<PlotRow> &rows,
                            int width = 1600);

} // namespace mocapcut::cli
