#include "exportformatdialog.h"

#include "preferences.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace mocapcut {

ExportFormatDialog::ExportFormatDialog(bool withLayout, QWidget *parent)
    : QDialog(parent), mWithLayout(withLayout)
{
    setObjectName(QStringLiteral("exportFormatDialog"));
    const ExportOptions saved = Preferences::instance().exportOptions();
    mFormatLabel = new QLabel(this);
    mFormat = new QComboBox(this);
    mFormat->setObjectName(QStringLiteral("exportFormat"));
    mFormat->addItem(QString(), QStringLiteral("bvh"));
    mFormat->addItem(QString(), QStringLiteral("glb"));
    mFormat->setCurrentIndex(saved.format == ExportFormat::Glb ? 1 : 0);
    mLayoutLabel = new QLabel(this);
    mLayout = new QComboBox(this);
    mLayout->setObjectName(QStringLiteral("exportLayout"));
    mLayout->addItem(QString(), false);
    mLayout->addItem(QString(), true);
    mLayout->setCurrentIndex(saved.oneFilePerTake ? 1 : 0);
    auto *form = new QFormLayout;
    form->addRow(mFormatLabel, mFormat);
    form->addRow(mLayoutLabel, mLayout);
    mLayoutLabel->setVisible(withLayout);
    mLayout->setVisible(withLayout);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(mFormat, &QComboBox::currentIndexChanged, this, &ExportFormatDialog::updateLayoutEnabled);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
    retranslateUi();
    updateLayoutEnabled();
}

void ExportFormatDialog::accept()
{
    const ExportFormat format = mFormat->currentData().toString() == QLatin1String("glb") ? ExportFormat::Glb : ExportFormat::Bvh;
    const bool oneFile = mWithLayout ? mLayout->currentData().toBool() : Preferences::instance().exportOptions().oneFilePerTake;
    Preferences::instance().setExportFormat(format, oneFile);
    QDialog::accept();
}

void ExportFormatDialog::updateLayoutEnabled()
{
    // BVH holds one motion per file: the layout choice is glTF's.
    mLayout->setEnabled(mFormat->currentData().toString() == QLatin1String("glb"));
}

void ExportFormatDialog::retranslateUi()
{
    setWindowTitle(tr("Export Format"));
    mFormatLabel->setText(tr("&Format"));
    mFormatLabel->setBuddy(mFormat);
    mFormat->setItemText(0, tr("BVH (.bvh)"));
    mFormat->setItemText(1, tr("glTF 2.0 binary (.glb)"));
    mLayoutLabel->setText(tr("F&iles"));
    mLayoutLabel->setBuddy(mLayout);
    mLayout->setItemText(0, tr("One file per clip"));
    mLayout->setItemText(1, tr("One file per take, each clip a named animation"));
}

void ExportFormatDialog::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QDialog::changeEvent(event);
}

} // namespace mocapcut
