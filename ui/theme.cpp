#include "theme.h"

#include <QApplication>
#include <QPalette>
#include <QStyleFactory>

namespace mocapcut {

void applyEditorTheme(QApplication &app)
{
    app.setStyle(QStyleFactory::create(QStringLiteral("Fusion")));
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
