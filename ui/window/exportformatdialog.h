// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/clipexporter.h"

#include <QDialog>

QT_BEGIN_NAMESPACE
class QCheckBox;
class QComboBox;
class QLabel;
class QSpinBox;
QT_END_NAMESPACE

namespace mocapcut {

/**
 * Asks how clips are exported: BVH or binary glTF, and for glTF a file per clip or one
 * file per take with every clip as a named animation (what engines list as a character's
 * animations); and whether clips with a loop range get their seam blended over N frames
 * (what `mocapcut-cli export --seam-blend N` does). The choices are kept in Preferences
 * for the next export.
 */
class ExportFormatDialog : public QDialog {
    Q_OBJECT
public:
    /** withLayout = false when a single clip is exported: only the format is asked. */
    explicit ExportFormatDialog(bool withLayout, QWidget *parent = nullptr);

    /** What will be exported, in a sentence above the choices ("6 clips of 13_29"). */
    void setSubject(const QString &text);
    /**
     * A project's export with curated and other takes: offers "only the curated takes" (their
     * cuts are what the user decided; the others' are proposals).
     */
    void offerCuratedOnly(int curated, int total);
    bool curatedOnly() const;

    void accept() override;

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void updateLayoutEnabled();
    void updateBlendSuffix();
    QLabel *mFormatLabel = nullptr;
    QComboBox *mFormat = nullptr;
    QLabel *mLayoutLabel = nullptr;
    QComboBox *mLayout = nullptr;
    QCheckBox *mSeamBlend = nullptr;
    QSpinBox *mSeamBlendFrames = nullptr;
    QLabel *mSeamBlendNote = nullptr;
    QLabel *mSubject = nullptr;
    QCheckBox *mCuratedOnly = nullptr;
    int mCurated = 0;
    bool mWithLayout = true;
};

} // namespace mocapcut
