#pragma once

#include "analysis/detectionparams.h"

#include <QDialog>

QT_BEGIN_NAMESPACE
class QCheckBox;
class QComboBox;
class QSpinBox;
class QLabel;
QT_END_NAMESPACE

namespace mocapcut {

/** Editor preferences stored in QSettings (read them through the static getters). */
class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    explicit PreferencesDialog(QWidget *parent = nullptr);

    /** Minutes between autosaves; 0 = off. */
    static int autosaveMinutes();
    static bool snapping();
    static void setSnapping(bool on);
    /**
     * Detector that proposes the cuts of a take opened in the editor (projects keep their
     * own). Default: the change-point detector, which needs the fewest edits on the
     * annotated takes (docs/EVALUATION.md); the paper's swing rule is one choice away.
     */
    static QString newTakeMethod();
    static void setNewTakeMethod(const QString &id);
    /** Default detection parameters with newTakeMethod(). */
    static DetectionParams newTakeParams();

    void accept() override;

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    QLabel *mAutosaveLabel = nullptr;
    QSpinBox *mAutosave = nullptr;
    QCheckBox *mSnap = nullptr;
    QLabel *mMethodLabel = nullptr;
    QComboBox *mMethod = nullptr;
};

/** The About box: version, Qt version, licences and the CMU acknowledgement. */
void showAboutDialog(QWidget *parent);

} // namespace mocapcut
