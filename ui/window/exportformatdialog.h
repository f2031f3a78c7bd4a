#pragma once

#include "io/clipexporter.h"

#include <QDialog>

QT_BEGIN_NAMESPACE
class QComboBox;
class QLabel;
QT_END_NAMESPACE

namespace mocapcut {

/**
 * Asks how clips are exported: BVH or binary glTF, and for glTF a file per clip or one
 * file per take with every clip as a named animation (what engines list as a character's
 * animations). The choice is kept in Preferences for the next export.
 */
class ExportFormatDialog : public QDialog {
    Q_OBJECT
public:
    /** withLayout = false when a single clip is exported: only the format is asked. */
    explicit ExportFormatDialog(bool withLayout, QWidget *parent = nullptr);

    void accept() override;

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void updateLayoutEnabled();
    QLabel *mFormatLabel = nullptr;
    QComboBox *mFormat = nullptr;
    QLabel *mLayoutLabel = nullptr;
    QComboBox *mLayout = nullptr;
    bool mWithLayout = true;
};

} // namespace mocapcut
