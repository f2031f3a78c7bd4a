// SPDX-License-Identifier: GPL-3.0-or-later
#include "exportformatdialog.h"

#include "preferences.h"

#include "io/exportformats.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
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
    for (const ExportFormatInfo &format : exportFormats())
        mFormat->addItem(format.dialogName, format.id);
    mFormat->setCurrentIndex(std::max(0, mFormat->findData(exportFormatInfo(saved.format).id)));
    mLayoutLabel = new QLabel(this);
    mLayout = new QComboBox(this);
    mLayout->setObjectName(QStringLiteral("exportLayout"));
    mLayout->addItem(QString(), false);
    mLayout->addItem(QString(), true);
    mLayout->setCurrentIndex(saved.oneFilePerTake ? 1 : 0);
    // Seam blend: off by default, the frame count kept while it is off.
    const Preferences &prefs = Preferences::instance();
    mSeamBlend = new QCheckBox(this);
    mSeamBlend->setObjectName(QStringLiteral("exportSeamBlend"));
    mSeamBlend->setChecked(prefs.exportSeamBlend());
    mSeamBlendFrames = new QSpinBox(this);
    mSeamBlendFrames->setObjectName(QStringLiteral("exportSeamBlendFrames"));
    mSeamBlendFrames->setRange(1, 240);
    mSeamBlendFrames->setValue(prefs.exportSeamBlendFrames());
    mSeamBlendNote = new QLabel(this);
    mSeamBlendNote->setWordWrap(true);
    mSeamBlendNote->setEnabled(false);  // greyed: an explanation, not a control
    auto *blendRow = new QHBoxLayout;
    blendRow->addWidget(mSeamBlend);
    blendRow->addWidget(mSeamBlendFrames);
    blendRow->addStretch(1);
    auto *form = new QFormLayout;
    form->addRow(mFormatLabel, mFormat);
    form->addRow(mLayoutLabel, mLayout);
    form->addRow(blendRow);
    form->addRow(mSeamBlendNote);
    mLayoutLabel->setVisible(withLayout);
    mLayout->setVisible(withLayout);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(mFormat, &QComboBox::currentIndexChanged, this, &ExportFormatDialog::updateLayoutEnabled);
    connect(mSeamBlend, &QCheckBox::toggled, mSeamBlendFrames, &QWidget::setEnabled);
    connect(mSeamBlendFrames, &QSpinBox::valueChanged, this, &ExportFormatDialog::updateBlendSuffix);
    mSeamBlendFrames->setEnabled(mSeamBlend->isChecked());
    mSubject = new QLabel(this);
    mSubject->setObjectName(QStringLiteral("exportSubject"));
    mSubject->setWordWrap(true);
    mSubject->hide();
    mCuratedOnly = new QCheckBox(this);
    mCuratedOnly->setObjectName(QStringLiteral("exportCuratedOnly"));
    mCuratedOnly->hide();
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(mSubject);
    layout->addWidget(mCuratedOnly);
    layout->addLayout(form);
    layout->addWidget(buttons);
    retranslateUi();
    updateLayoutEnabled();
}

void ExportFormatDialog::accept()
{
    const ExportFormat format = exportFormatById(mFormat->currentData().toString()).value_or(ExportFormat::Bvh);
    const bool oneFile = mWithLayout ? mLayout->currentData().toBool() : Preferences::instance().exportOptions().oneFilePerTake;
    Preferences::instance().setExportFormat(format, oneFile);
    Preferences::instance().setExportSeamBlend(mSeamBlend->isChecked(), mSeamBlendFrames->value());
    QDialog::accept();
}

void ExportFormatDialog::setSubject(const QString &text)
{
    mSubject->setText(text);
    mSubject->setVisible(!text.isEmpty());
}

void ExportFormatDialog::offerCuratedOnly(int curated, int total)
{
    mCurated = curated;
    mCuratedOnly->setVisible(curated > 0 && curated < total);
    retranslateUi();
}

bool ExportFormatDialog::curatedOnly() const
{
    return mCuratedOnly->isVisible() && mCuratedOnly->isChecked();
}

void ExportFormatDialog::updateLayoutEnabled()
{
    // BVH holds one motion per file: the layout choice is for the formats that hold named animations.
    const std::optional<ExportFormat> format = exportFormatById(mFormat->currentData().toString());
    mLayout->setEnabled(format && exportFormatInfo(*format).severalAnimations);
}

void ExportFormatDialog::updateBlendSuffix()
{
    // The unit after the number, singular or plural as the number wants.
    mSeamBlendFrames->setSuffix(tr(" frame(s)", "after the seam blend's frame count", mSeamBlendFrames->value()));
}

void ExportFormatDialog::retranslateUi()
{
    setWindowTitle(tr("Export Format"));
    mFormatLabel->setText(tr("&Format"));
    mFormatLabel->setBuddy(mFormat);
    const std::vector<ExportFormatInfo> formats = exportFormats();
    for (int i = 0; i < mFormat->count() && i < int(formats.size()); ++i)
        mFormat->setItemText(i, formats[size_t(i)].dialogName);
    mLayoutLabel->setText(tr("F&iles"));
    mLayoutLabel->setBuddy(mLayout);
    mLayout->setItemText(0, tr("One file per clip"));
    mLayout->setItemText(1, tr("One file per take, each clip a named animation"));
    mSeamBlend->setText(tr("&Blend loop seams over"));
    mCuratedOnly->setText(tr("&Only the %n curated take(s)", nullptr, mCurated));
    mCuratedOnly->setToolTip(tr("Leave out the takes not curated yet: their cuts and labels are still proposals"));
    updateBlendSuffix();
    mSeamBlendNote->setText(tr("Clips with a loop range (Clip \u25b8 Make Loop\u2026): their last frames are eased into the "
                               "frames before the first, so the file plays seamlessly on repeat. The manifest names the blend."));
}

void ExportFormatDialog::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QDialog::changeEvent(event);
}

} // namespace mocapcut
