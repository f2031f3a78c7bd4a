// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDialog>

QT_BEGIN_NAMESPACE
class QCheckBox;
class QDoubleSpinBox;
class QComboBox;
class QSpinBox;
class QLabel;
QT_END_NAMESPACE

namespace mocapcut {

/** Edits the editor's Preferences (Edit > Preferences); applies them on OK. */
class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    explicit PreferencesDialog(QWidget *parent = nullptr);

    void accept() override;

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    QLabel *mAutosaveLabel = nullptr;
    QSpinBox *mAutosave = nullptr;
    QCheckBox *mSnap = nullptr;
    QLabel *mReactionLabel = nullptr;
    QDoubleSpinBox *mReaction = nullptr;
    QLabel *mMethodLabel = nullptr;
    QComboBox *mMethod = nullptr;
    QCheckBox *mLearn = nullptr;
    QLabel *mLearnHint = nullptr;
    QLabel *mCacheLabel = nullptr;
    QComboBox *mCacheLocation = nullptr;
    QLabel *mBudgetLabel = nullptr;
    QSpinBox *mBudget = nullptr;
};

/** The About box: version, Qt version, licences and the CMU acknowledgement. */
void showAboutDialog(QWidget *parent);

} // namespace mocapcut
