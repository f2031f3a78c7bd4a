// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QFileDialog>

QT_BEGIN_NAMESPACE
class QPushButton;
QT_END_NAMESPACE

namespace mocapcut {

/**
 * Asks for the folder to export into. Unlike QFileDialog::getExistingDirectory it accepts the
 * name of a folder that does not exist yet (typed into the name field) and creates it, so a
 * user can export into a fresh folder in one step. Always Qt's own dialog: a native one would
 * not let this class see the typed name.
 */
class ExportFolderDialog : public QFileDialog {
    Q_OBJECT
public:
    ExportFolderDialog(QWidget *parent, const QString &caption, const QString &startDir);

    /** The chosen (and existing) folder after exec() returned Accepted. */
    QString folder() const;
    /** The "Export Here" button (enabled for a new folder's name too). */
    QPushButton *acceptButton() const;

public slots:
    void accept() override;
};

} // namespace mocapcut
