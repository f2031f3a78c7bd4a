// SPDX-License-Identifier: GPL-3.0-or-later
#include "preferencesdialog.h"

#include "analysis/detector.h"
#include "buildinfo.h"
#include "project/takecache.h"
#include "project/takeloader.h"
#include "preferences.h"

#include <QApplication>
#include <QCheckBox>
#include <QStyle>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QMessageBox>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

namespace mocapcut {

PreferencesDialog::PreferencesDialog(QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("preferencesDialog"));
    mAutosave = new QSpinBox(this);
    mAutosave->setRange(0, 120);
    mAutosave->setValue(Preferences::instance().autosaveMinutes());
    mAutosaveLabel = new QLabel(this);
    mSnap = new QCheckBox(this);
    mSnap->setChecked(Preferences::instance().snapping());
    mReactionLabel = new QLabel(this);
    mReaction = new QDoubleSpinBox(this);
    mReaction->setObjectName(QStringLiteral("reactionSeconds"));
    mReaction->setRange(0.0, 2.0);
    mReaction->setDecimals(2);
    mReaction->setSingleStep(0.05);
    mReaction->setValue(Preferences::instance().reactionSeconds());
    mMethodLabel = new QLabel(this);
    mMethod = new QComboBox(this);
    mMethod->setObjectName(QStringLiteral("newTakeMethod"));
    mLearn = new QCheckBox(this);
    mLearn->setObjectName(QStringLiteral("learnFromProject"));
    mLearn->setChecked(Preferences::instance().learnFromProject());
    // The explanation wraps under the checkbox (a checkbox's own text never wraps, and in
    // Chinese it ran into the dialog's edge).
    mLearnHint = new QLabel(this);
    mLearnHint->setWordWrap(true);
    mLearnHint->setIndent(mLearn->style()->pixelMetric(QStyle::PM_IndicatorWidth) + mLearn->style()->pixelMetric(QStyle::PM_CheckBoxLabelSpacing));
    mLearnHint->setForegroundRole(QPalette::PlaceholderText);
    mCacheLabel = new QLabel(this);
    mCacheLocation = new QComboBox(this);
    mCacheLocation->setObjectName(QStringLiteral("cacheLocation"));
    mBudgetLabel = new QLabel(this);
    mBudget = new QSpinBox(this);
    mBudget->setObjectName(QStringLiteral("motionBudget"));
    mBudget->setRange(64, 65536);
    mBudget->setSingleStep(256);
    mBudget->setValue(TakeLoader::motionBudgetMbSetting());
    auto *form = new QFormLayout;
    form->addRow(mAutosaveLabel, mAutosave);
    form->addRow(QString(), mSnap);
    form->addRow(mReactionLabel, mReaction);
    form->addRow(mMethodLabel, mMethod);
    form->addRow(QString(), mLearn);
    form->addRow(QString(), mLearnHint);
    form->addRow(mCacheLabel, mCacheLocation);
    form->addRow(mBudgetLabel, mBudget);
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
    mReactionLabel->setText(tr("&Reaction time for M"));
    mReactionLabel->setBuddy(mReaction);
    mReaction->setSuffix(tr(" s"));
    mReaction->setToolTip(tr("M while playing puts a cut this long before the moment you press it"));
    mMethodLabel->setText(tr("&Detector for new takes"));
    mMethodLabel->setBuddy(mMethod);
    mMethod->setToolTip(tr("Proposes the cuts of a take you open; a project keeps the detector it was saved with"));
    // Names are translated: rebuild the list, keeping the selection.
    const QString selected = mMethod->count() > 0 ? mMethod->currentData().toString() : Preferences::instance().newTakeMethod();
    mMethod->clear();
    for (const Detector *d : Detector::all())
        mMethod->addItem(d->displayName(), d->id());
    mMethod->setCurrentIndex(std::max(0, mMethod->findData(selected)));
    mLearn->setText(tr("&Learn from curated takes"));
    mLearnHint->setText(tr("New takes of a project arrive cut and labelled."));
    mLearn->setToolTip(tr("In a project with a curated take (confirmed cuts and labelled clips), a take you add gets the cuts "
                          "and suggested labels learned from it, and curating a take renews the proposals of the others"));
    mCacheLabel->setText(tr("&Feature cache"));
    mCacheLabel->setBuddy(mCacheLocation);
    const int location = mCacheLocation->count() > 0 ? mCacheLocation->currentIndex()
                                                      : (cacheLocationSetting() == CacheLocation::UserCache ? 1 : 0);
    mCacheLocation->clear();
    mCacheLocation->addItem(tr("Next to the project file"));
    mCacheLocation->addItem(tr("In my cache folder"));
    mCacheLocation->setCurrentIndex(location);
    mCacheLocation->setToolTip(tr("Where the bone angles of every take are kept, so that a large project opens, lists and searches "
                                  "without reading its takes. Takes without a cache are analysed once, in the background."));
    mBudgetLabel->setText(tr("&Motion kept in memory"));
    mBudgetLabel->setBuddy(mBudget);
    mBudget->setSuffix(tr(" MB"));
    mBudget->setToolTip(tr("The motion of the takes you looked at last stays in memory up to this much; "
                           "older ones are read again when you show them"));
}

void PreferencesDialog::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QDialog::changeEvent(event);
}

void PreferencesDialog::accept()
{
    Preferences &preferences = Preferences::instance();
    preferences.setNewTakeMethod(mMethod->currentData().toString());
    preferences.setLearnFromProject(mLearn->isChecked());
    preferences.setAutosaveMinutes(mAutosave->value());
    preferences.setSnapping(mSnap->isChecked());
    preferences.setReactionSeconds(mReaction->value());
    setCacheLocationSetting(mCacheLocation->currentIndex() == 1 ? CacheLocation::UserCache : CacheLocation::BesideProject);
    TakeLoader::setMotionBudgetMbSetting(mBudget->value());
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
