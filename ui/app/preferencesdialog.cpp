#include "preferencesdialog.h"

#include "buildinfo.h"


#include <QApplication>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QMessageBox>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

namespace mocapcut {

namespace {
const char *const kAutosaveKey = "autosave/intervalMinutes";
const char *const kSnapKey = "chart/snapToExtrema";
} // namespace

PreferencesDialog::PreferencesDialog(QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("preferencesDialog"));
    mAutosave = new QSpinBox(this);
    mAutosave->setRange(0, 120);
    mAutosave->setValue(autosaveMinutes());
    mAutosaveLabel = new QLabel(this);
    mSnap = new QCheckBox(this);
    mSnap->setChecked(snapping());
    auto *form = new QFormLayout;
    form->addRow(mAutosaveLabel, mAutosave);
    form->addRow(QString(), mSnap);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
    retranslateUi();
}

void PreferencesDialog::retranslateUi()
{
    setWindowTitle(tr("Preferences"));
    mAutosaveLabel->setText(tr("&Autosave every"));
    mAutosaveLabel->setBuddy(mAutosave);
    mAutosave->setSuffix(tr(" min"));
    mAutosave->setSpecialValueText(tr("off"));
    mAutosave->setToolTip(tr("Autosave writes a separate recovery file; your project file is never overwritten"));
    mSnap->setText(tr("&Snap dragged cuts to extrema of the filtered signal"));
}

void PreferencesDialog::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QDialog::changeEvent(event);
}

int PreferencesDialog::autosaveMinutes()
{
    return QSettings().value(QLatin1String(kAutosaveKey), 2).toInt();
}

bool PreferencesDialog::snapping()
{
    return QSettings().value(QLatin1String(kSnapKey), true).toBool();
}

void PreferencesDialog::setSnapping(bool on)
{
    QSettings().setValue(QLatin1String(kSnapKey), on);
}

void PreferencesDialog::accept()
{
    QSettings().setValue(QLatin1String(kAutosaveKey), mAutosave->value());
    setSnapping(mSnap->isChecked());
    QDialog::accept();
}

void showAboutDialog(QWidget *parent)
{
    const QString text =
        PreferencesDialog::tr(
            "<h3>MocapCut %1</h3>"
            "<p>Build %4 (%5), compiled with %6.</p>"
            "<p>Interactive segmentation of motion-capture takes, after Xiao, Zhuang &amp; Wu, "
            "<i>Feature Visualization and Interactive Segmentation of 3D Human Motion</i>, "
            "Journal of Software 19(8), 2008.</p>"
            "<p>Built with Qt %2 (running on Qt %3), used under the GNU LGPL v3; Qt Charts under the GNU GPL v3; "
            "Eigen under the MPL 2.0.</p>"
            "<p>The data used in this project was obtained from mocap.cs.cmu.edu. "
            "The database was created with funding from NSF EIA-0196217.</p>")
            .arg(QStringLiteral(MOCAPCUT_VERSION), QStringLiteral(QT_VERSION_STR), QString::fromLatin1(qVersion()),
                 BuildInfo::commit(), BuildInfo::buildType(), BuildInfo::compiler());
    QMessageBox::about(parent, PreferencesDialog::tr("About MocapCut"), text);
}

} // namespace mocapcut
