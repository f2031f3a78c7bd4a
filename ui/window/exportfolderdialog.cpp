// SPDX-License-Identifier: GPL-3.0-or-later
#include "exportfolderdialog.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>

namespace mocapcut {

ExportFolderDialog::ExportFolderDialog(QWidget *parent, const QString &caption, const QString &startDir)
    : QFileDialog(parent, caption, startDir)
{
    setObjectName(QStringLiteral("exportFolderDialog"));
    setOption(QFileDialog::DontUseNativeDialog);
    setOption(QFileDialog::ShowDirsOnly);
    setFileMode(QFileDialog::Directory);
    setAcceptMode(QFileDialog::AcceptOpen);
    setLabelText(QFileDialog::Accept, tr("&Export Here"));
    setLabelText(QFileDialog::FileName, tr("Folder:"));
    // QFileDialog disables its accept button while the typed name is not an existing folder;
    // here a new name is fine (accept() creates it). Connected after the dialog's own slots,
    // so this runs after each of its updates.
    if (auto *name = findChild<QLineEdit *>(QStringLiteral("fileNameEdit"))) {
        auto enable = [this, name] {
            if (QPushButton *button = acceptButton(); button && !name->text().trimmed().isEmpty())
                button->setEnabled(true);
        };
        connect(name, &QLineEdit::textChanged, this, enable);
        connect(this, &QFileDialog::currentChanged, this, enable);
        connect(this, &QFileDialog::directoryEntered, this, enable);
    }
}

QPushButton *ExportFolderDialog::acceptButton() const
{
    const auto *box = findChild<QDialogButtonBox *>(QStringLiteral("buttonBox"));
    return box ? box->button(QDialogButtonBox::Open) : nullptr;
}

QString ExportFolderDialog::folder() const
{
    const QStringList files = selectedFiles();
    return files.isEmpty() ? QString() : QDir::cleanPath(files.first());
}

void ExportFolderDialog::accept()
{
    // QFileDialog refuses a folder that does not exist ("Directory not found"); create it instead.
    const QString typed = findChild<QLineEdit *>(QStringLiteral("fileNameEdit")) ? findChild<QLineEdit *>(QStringLiteral("fileNameEdit"))->text().trimmed()
                                                                                   : QString();
    if (!typed.isEmpty()) {
        const QString path = QDir::cleanPath(QDir(directory()).absoluteFilePath(QDir::fromNativeSeparators(typed)));
        if (!QFileInfo::exists(path)) {
            if (!QDir().mkpath(path)) {
                QMessageBox::warning(this, windowTitle(), tr("Cannot create the folder %1.").arg(QDir::toNativeSeparators(path)));
                return;
            }
        }
    }
    QFileDialog::accept();
}

} // namespace mocapcut
