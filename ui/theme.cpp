// SPDX-License-Identifier: GPL-3.0-or-later
#include "theme.h"

#include <QApplication>
#include <QPainter>
#include <QPalette>
#include <QProxyStyle>
#include <QStyleFactory>
#include <QStyleOption>

namespace mocapcut {

namespace {

/**
 * Fusion outlines check boxes with the window colour darkened, which on a dark palette is
 * about 1.1:1 against the background: an unchecked box disappears. This redraws the outline
 * in a colour with at least 3:1 (WCAG 2.1 §1.4.11) against the window and base colours;
 * QCommonStyle draws item-view check boxes through the same primitive.
 */
class EditorStyle : public QProxyStyle {
public:
    EditorStyle()
        : QProxyStyle(QStyleFactory::create(QStringLiteral("Fusion")))
    {
    }

    void drawPrimitive(PrimitiveElement element, const QStyleOption *option, QPainter *painter,
                       const QWidget *widget) const override
    {
        if (element == PE_IndicatorItemViewItemCheck && (option->state & State_Selected)) {
            // Fusion fills the box with the base colour: on a selected row a dark box in the
            // blue highlight reads as ticked. In the selection colours the empty box is an
            // outline on the highlight and the tick is drawn in the highlighted-text colour.
            if (const auto *item = qstyleoption_cast<const QStyleOptionViewItem *>(option)) {
                QStyleOptionViewItem selected(*item);
                // The group QCommonStyle paints the row's highlight in.
                const QPalette::ColorGroup group = !(option->state & State_Enabled) ? QPalette::Disabled
                                                   : !(option->state & State_Active) ? QPalette::Inactive
                                                                                     : QPalette::Normal;
                selected.palette.setColor(QPalette::Base, option->palette.color(group, QPalette::Highlight));
                selected.palette.setColor(QPalette::Text, option->palette.color(group, QPalette::HighlightedText));
                selected.palette.setColor(QPalette::WindowText, option->palette.color(group, QPalette::HighlightedText));
                QProxyStyle::drawPrimitive(element, &selected, painter, widget);
                return;
            }
        }
        QProxyStyle::drawPrimitive(element, option, painter, widget);
        if (element != PE_IndicatorCheckBox)
            return;
        painter->save();
        painter->setRenderHint(QPainter::Antialiasing, false);
        painter->setBrush(Qt::NoBrush);
        const bool enabled = option->state & State_Enabled;
        QColor border = enabled ? indicatorBorderColor() : option->palette.color(QPalette::Disabled, QPalette::WindowText);
        if (enabled && (option->state & State_Selected))
            border = option->palette.color(QPalette::HighlightedText);
        painter->setPen(border);
        painter->drawRect(option->rect.adjusted(0, 0, -1, -1));
        painter->restore();
    }
};

} // namespace

QColor indicatorBorderColor()
{
    return QColor(0x8a, 0x90, 0x99);
}

void applyEditorTheme(QApplication &app)
{
    app.setStyle(new EditorStyle);
    QPalette p;
    const QColor window(0x2b, 0x2d, 0x31);
    const QColor base(0x1f, 0x21, 0x24);
    const QColor text(0xdc, 0xdf, 0xe4);
    const QColor disabled(0x7a, 0x7f, 0x87);
    const QColor accent(0x3d, 0x8e, 0xd8);
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, QColor(0x26, 0x28, 0x2c));
    p.setColor(QPalette::ToolTipBase, QColor(0x16, 0x17, 0x1a));
    p.setColor(QPalette::ToolTipText, text);
    p.setColor(QPalette::PlaceholderText, disabled);
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, QColor(0x35, 0x38, 0x3d));
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::BrightText, QColor(0xff, 0x5a, 0x5a));
    p.setColor(QPalette::Link, accent.lighter(130));
    p.setColor(QPalette::Highlight, accent);
    p.setColor(QPalette::HighlightedText, Qt::white);
    p.setColor(QPalette::Light, QColor(0x45, 0x48, 0x4e));
    p.setColor(QPalette::Midlight, QColor(0x3a, 0x3d, 0x42));
    p.setColor(QPalette::Mid, QColor(0x24, 0x26, 0x29));
    p.setColor(QPalette::Dark, QColor(0x1a, 0x1b, 0x1e));
    p.setColor(QPalette::Shadow, QColor(0x10, 0x10, 0x12));
    for (auto role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
        p.setColor(QPalette::Disabled, role, disabled);
    p.setColor(QPalette::Disabled, QPalette::Highlight, QColor(0x44, 0x47, 0x4d));
    app.setPalette(p);
    app.setStyleSheet(QStringLiteral(
        "QDockWidget { titlebar-close-icon: none; }"
        "QDockWidget::title { background: #232528; padding: 5px 8px; border-bottom: 1px solid #1a1b1e; }"
        "QMainWindow::separator { background: #1a1b1e; width: 3px; height: 3px; }"
        "QMainWindow::separator:hover { background: #3d8ed8; }"
        "QHeaderView::section { background: #2f3236; color: #b9bec6; border: none;"
        " border-right: 1px solid #232528; border-bottom: 1px solid #232528; padding: 3px 6px; }"
        "QTableView, QTreeView, QUndoView { border: none; gridline-color: #2f3236; }"
        "QToolBar { border: none; spacing: 2px; padding: 2px; }"
        "QStatusBar { background: #232528; color: #b9bec6; }"
        "QStatusBar QLabel { padding: 0 8px; }"
        "QToolTip { border: 1px solid #44474d; padding: 4px; }"));
}

} // namespace mocapcut
