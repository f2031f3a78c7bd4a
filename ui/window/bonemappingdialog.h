// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/bonemap.h"

#include <QDialog>
#include <array>

QT_BEGIN_NAMESPACE
class QComboBox;
class QLabel;
class QPushButton;
QT_END_NAMESPACE

namespace mocapcut {

class MotionDocument;
class SkeletonView;

/**
 * Take > Bone Mapping…: the 8 limb bones and the spine axis with the joints they run
 * between, editable (a combo box of the skeleton's joints at each end), with presets
 * for the common naming conventions and "Automatic". The 3D view highlights the row
 * being edited. OK applies the map as one undo entry (MotionDocument::setBoneMap);
 * a map that names no bone twice but misses one is refused with the reason shown.
 */
class BoneMappingDialog : public QDialog {
    Q_OBJECT
public:
    BoneMappingDialog(MotionDocument *document, SkeletonView *preview, QWidget *parent = nullptr);
    ~BoneMappingDialog() override;

    /** The (from, to) joints the dialog shows now. */
    BoneMapNames names() const;
    /** Fills every row from a preset (boneMapPresets() id); false when there is no such preset. */
    bool applyPreset(const QString &id);
    /** Fills every row with the automatic map. */
    void applyAutomatic();
    /** The row being edited, as the 3D view highlights it. */
    int currentRow() const { return mCurrentRow; }
    void setCurrentRow(int row);

    void accept() override;
    void reject() override;

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void restorePreview();
    void fill(const BoneMapNames &names);
    void updateStatus();
    void updatePreview();

    MotionDocument *mDocument;
    SkeletonView *mPreview;
    std::array<QComboBox *, kFeatureBoneCount> mFrom{};
    std::array<QComboBox *, kFeatureBoneCount> mTo{};
    QComboBox *mPreset = nullptr;
    QPushButton *mAutomatic = nullptr;
    QLabel *mStatus = nullptr;
    int mCurrentRow = 0;
};

} // namespace mocapcut
