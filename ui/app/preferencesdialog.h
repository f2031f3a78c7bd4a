#pragma once

#include <QDialog>

QT_BEGIN_NAMESPACE
class QCheckBox;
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

    void accept() override;

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    QLabel *mAutosaveLabel = nullptr;
    QSpinBox *mAutosave = nullptr;
    QCheckBox *mSnap = nullptr;
};

/** The About box: version, Qt version, licences and the CMU acknowledgement. */
void showAboutDialog(QWidget *parent);

} // namespace mocapcut
