// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDialog>
#include <QList>
#include <QString>

QT_BEGIN_NAMESPACE
class QAction;
class QTableWidget;
QT_END_NAMESPACE

namespace mocapcut {

/** One row of the shortcut table: what the keys or the mouse do, and where. */
struct ShortcutRow {
    QString keys;
    QString what;
    QString where;
};

/**
 * Help > Keyboard Shortcuts: every window action that has a shortcut, read from the
 * actions themselves (so the table is what the keys really do, in the current
 * language), then the keys and mouse gestures the chart and the 3D view handle directly.
 */
class ShortcutsDialog : public QDialog {
    Q_OBJECT
public:
    ShortcutsDialog(const QList<QAction *> &actions, QWidget *parent = nullptr);

    /** The rows the table shows, in order. */
    const QList<ShortcutRow> &rows() const { return mRows; }

    /** Rows for the actions with a shortcut (text without '&' and the "\tKey" hint). */
    static QList<ShortcutRow> actionRows(const QList<QAction *> &actions);
    /** The chart's and the 3D view's own keys and mouse gestures. */
    static QList<ShortcutRow> gestureRows();

private:
    void fitToContents();

    QList<ShortcutRow> mRows;
    QTableWidget *mTable = nullptr;
};

} // namespace mocapcut
