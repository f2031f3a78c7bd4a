// SPDX-License-Identifier: GPL-3.0-or-later
#include "shortcutsdialog.h"

#include "keynames.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QKeySequence>
#include <QRegularExpression>
#include <QScreen>
#include <QScrollBar>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace mocapcut {

ShortcutsDialog::ShortcutsDialog(const QList<QAction *> &actions, QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("shortcutsDialog"));
    setWindowTitle(tr("Keyboard Shortcuts"));
    mRows = actionRows(actions) + gestureRows();
    mTable = new QTableWidget(int(mRows.size()), 3, this);
    mTable->setObjectName(QStringLiteral("shortcutsTable"));
    mTable->setHorizontalHeaderLabels({tr("Keys"), tr("What it does"), tr("Where")});
    mTable->verticalHeader()->hide();
    mTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    mTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    for (int r = 0; r < mRows.size(); ++r) {
        mTable->setItem(r, 0, new QTableWidgetItem(mRows[r].keys));
        mTable->setItem(r, 1, new QTableWidgetItem(mRows[r].what));
        mTable->setItem(r, 2, new QTableWidgetItem(mRows[r].where));
    }
    mTable->resizeColumnsToContents();
    mTable->horizontalHeader()->setStretchLastSection(true);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(mTable);
    layout->addWidget(buttons);
    fitToContents();
}

void ShortcutsDialog::fitToContents()
{
    // As wide as the longest row (no sideways scrolling), as tall as the rows, within the screen;
    // on a screen too narrow for that the descriptions wrap instead.
    const QMargins margins = layout()->contentsMargins();
    const int frame = 2 * mTable->frameWidth();
    const int wanted = mTable->horizontalHeader()->length() + mTable->verticalScrollBar()->sizeHint().width() + frame
        + margins.left() + margins.right();
    const int rows = mTable->verticalHeader()->length() + mTable->horizontalHeader()->height() + frame;
    const int buttons = layout()->itemAt(1)->sizeHint().height() + layout()->spacing();
    const QRect screen = (parentWidget() ? parentWidget()->screen() : this->screen())->availableGeometry();
    const int width = std::min(wanted, screen.width() * 9 / 10);
    const int height = std::min(rows + buttons + margins.top() + margins.bottom(), screen.height() * 8 / 10);
    if (width < wanted) {
        mTable->setWordWrap(true);
        mTable->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
        mTable->horizontalHeader()->setStretchLastSection(false);
        mTable->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    }
    resize(width, height);
}

QList<ShortcutRow> ShortcutsDialog::actionRows(const QList<QAction *> &actions)
{
    QList<ShortcutRow> rows;
    for (const QAction *a : actions) {
        if (a->shortcuts().isEmpty() || a->isSeparator())
            continue;
        QStringList keys;
        for (const QKeySequence &k : a->shortcuts()) {
            // X11's Undo and Redo bindings include F14 (the Sun keyboard's Undo key): no keyboard today has it.
            const int key = k[0].key();
            if (key >= Qt::Key_F13 && key <= Qt::Key_F35)
                continue;
            keys << keyName(k);
        }
        if (keys.isEmpty())
            continue;
        // Menu texts carry mnemonics (and may carry a "\tKey" hint);
        // Undo and Redo name the command they would undo, which is not what the key does.
        const QVariant name = a->property("shortcutName");
        QString text = (name.isValid() ? name.toString() : a->text()).section(QLatin1Char('\t'), 0, 0);
        text.remove(QRegularExpression(QStringLiteral("\\(&[^)]\\)"))); // "编辑(&E)"
        text.remove(QRegularExpression(QStringLiteral("&(?!&)")));
        text.remove(QStringLiteral("\u2026"));
        rows.append({keys.join(QStringLiteral(", ")), text.trimmed(), tr("Window")});
    }
    return rows;
}

QList<ShortcutRow> ShortcutsDialog::gestureRows()
{
    const QString chart = tr("Signal chart");
    const QString view = tr("3D view");
    const QString review = tr("Reviewing proposals");
    return {
        {tr("Click"), tr("Select the cut under the mouse, or move the playhead"), chart},
        {tr("Drag a cut"), tr("Move it (snaps to extrema of the filtered signal; Shift: no snapping)"), chart},
        {tr("Double-click"), tr("Insert a cut"), chart},
        {tr("Shift+drag"), tr("Select a frame range"), chart},
        {tr("Drag the background"), tr("Pan"), chart},
        {tr("Wheel"), tr("Zoom around the mouse"), chart},
        {tr("Shift+Wheel"), tr("Pan"), chart},
        {keyName(Qt::Key_Escape), tr("Cancel a drag (the cut goes back), or clear the selection"), chart},
        {keyNames({Qt::Key_Plus, Qt::Key_Minus}), tr("Zoom in, out around the playhead"), chart},
        {QStringLiteral("F"), tr("Show the whole take"), chart},
        {tr("Drag"), tr("Orbit"), view},
        {tr("Shift+drag, middle drag"), tr("Pan"), view},
        {tr("Wheel"), tr("Zoom"), view},
        {QStringLiteral("F"), tr("Frame the skeleton"), view},
        {QStringLiteral("A"), tr("Accept the proposal (confirm the cut, accept the label) and go on"), review},
        {QStringLiteral("R"), tr("Reject the proposal (delete the cut, dismiss the label) and go on"), review},
        {keyNames({Qt::Key_Left, Qt::Key_Right}), tr("Nudge the cut by a frame"), review},
        {keyNames({Qt::SHIFT | Qt::Key_Left, Qt::SHIFT | Qt::Key_Right}), tr("Nudge the cut by 10 frames"), review},
        {QStringLiteral("N"), tr("Go on to the next proposal without deciding"), review},
        {QStringLiteral("Shift+N"), tr("Go back to the previous proposal"), review},
        {keyName(Qt::Key_Escape), tr("End the review"), review},
    };
}

} // namespace mocapcut
