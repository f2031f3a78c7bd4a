// SPDX-License-Identifier: GPL-3.0-or-later
#include "bonemappingdialog.h"

#include "analysis/bonemap.h"
#include "analysis/bonemappresets.h"
#include "document/motiondocument.h"
#include "skeleton/skeletonview.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

namespace mocapcut {

BoneMappingDialog::BoneMappingDialog(MotionDocument *document, SkeletonView *preview, QWidget *parent)
    : QDialog(parent), mDocument(document), mPreview(preview)
{
    setObjectName(QStringLiteral("boneMappingDialog"));
    // Named by the take's file: several takes may be open, and the file is what the map is of.
    const QString path = mDocument->source().absolutePath;
    const QString file = path.isEmpty() ? mDocument->name() : QFileInfo(path).fileName();
    //: %1 is the take's file name
    setWindowTitle(tr("Bone Mapping \u2013 %1").arg(file));
    const Skeleton &skeleton = mDocument->skeleton();
    const bool sameName = path.isEmpty() || QFileInfo(path).completeBaseName() == mDocument->name();
    auto *heading = new QLabel(sameName ? tr("<b>%1</b>").arg(file.toHtmlEscaped())
                                        //: %1 the take's name, %2 its file
                                        : tr("<b>%1</b> (%2)").arg(mDocument->name().toHtmlEscaped(), file.toHtmlEscaped()),
                               this);
    heading->setObjectName(QStringLiteral("boneMappingTake"));
    heading->setToolTip(QDir::toNativeSeparators(path));
    heading->setTextFormat(Qt::RichText);
    QStringList joints;
    for (const Joint &j : skeleton.joints())
        joints << j.name;

    auto *intro = new QLabel(tr("For each bone choose the joint nearer the root and the joint farther from it. "
                                "The feature is the angle of each limb bone to the spine axis."),
                             this);
    intro->setWordWrap(true);
    auto *grid = new QGridLayout;
    grid->addWidget(new QLabel(tr("Bone"), this), 0, 0);
    grid->addWidget(new QLabel(tr("From joint"), this), 0, 1);
    grid->addWidget(new QLabel(tr("To joint"), this), 0, 2);
    for (size_t b = 0; b < mFrom.size(); ++b) {
        const int row = static_cast<int>(b);
        const auto bone = static_cast<FeatureBone>(b);
        auto *label = new QLabel(featureBoneName(bone), this);
        QComboBox *from = mFrom[b] = new QComboBox(this);
        QComboBox *to = mTo[b] = new QComboBox(this);
        for (QComboBox *combo : {from, to}) {
            combo->addItems(joints);
            combo->setObjectName(QStringLiteral("%1%2").arg(featureBoneId(bone), combo == from ? QStringLiteral("From") : QStringLiteral("To")));
            combo->installEventFilter(this);
            connect(combo, &QComboBox::currentIndexChanged, this, [this, row] {
                mCurrentRow = row;
                updateStatus();
                updatePreview();
            });
        }
        label->setBuddy(from);
        grid->addWidget(label, row + 1, 0);
        grid->addWidget(from, row + 1, 1);
        grid->addWidget(to, row + 1, 2);
    }

    mPreset = new QComboBox(this);
    mPreset->setObjectName(QStringLiteral("boneMapPreset"));
    mPreset->addItem(tr("Preset\u2026"), QString());
    for (const BoneMapPreset &p : boneMapPresets())
        mPreset->addItem(p.name, p.id);
    connect(mPreset, &QComboBox::activated, this, [this](int index) {
        const QString id = mPreset->itemData(index).toString();
        if (!id.isEmpty())
            applyPreset(id);
        mPreset->setCurrentIndex(0);
    });
    mAutomatic = new QPushButton(tr("&Automatic"), this);
    mAutomatic->setObjectName(QStringLiteral("boneMapAutomatic"));
    mAutomatic->setToolTip(tr("The map MocapCut finds from the joint names"));
    connect(mAutomatic, &QPushButton::clicked, this, &BoneMappingDialog::applyAutomatic);
    auto *tools = new QHBoxLayout;
    tools->addWidget(mPreset);
    tools->addWidget(mAutomatic);
    tools->addStretch(1);

    mStatus = new QLabel(this);
    mStatus->setObjectName(QStringLiteral("boneMapStatus"));
    mStatus->setWordWrap(true);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &BoneMappingDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &BoneMappingDialog::reject);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(heading);
    layout->addWidget(intro);
    layout->addLayout(tools);
    layout->addLayout(grid);
    layout->addWidget(mStatus);
    layout->addWidget(buttons);

    if (mDocument->boneMapOverride())
        fill(*mDocument->boneMapOverride());
    else
        applyAutomatic();
    updateStatus();
    updatePreview();
}

BoneMappingDialog::~BoneMappingDialog() = default;

BoneMapNames BoneMappingDialog::names() const
{
    BoneMapNames out;
    for (size_t b = 0; b < out.size(); ++b)
        out[b] = {mFrom[b]->currentText(), mTo[b]->currentText()};
    return out;
}

void BoneMappingDialog::fill(const BoneMapNames &names)
{
    for (size_t b = 0; b < names.size(); ++b) {
        QSignalBlocker blockFrom(mFrom[b]), blockTo(mTo[b]);
        mFrom[b]->setCurrentIndex(mFrom[b]->findText(names[b].first));
        mTo[b]->setCurrentIndex(mTo[b]->findText(names[b].second));
    }
    updateStatus();
    updatePreview();
}

bool BoneMappingDialog::applyPreset(const QString &id)
{
    for (const BoneMapPreset &p : boneMapPresets()) {
        if (p.id == id) {
            fill(resolvePreset(mDocument->skeleton(), p));
            return true;
        }
    }
    return false;
}

void BoneMappingDialog::applyAutomatic()
{
    fill(boneMapNames(mDocument->skeleton(), detectBoneMap(mDocument->skeleton()).map));
}

void BoneMappingDialog::setCurrentRow(int row)
{
    mCurrentRow = std::clamp(row, 0, kFeatureBoneCount - 1);
    updatePreview();
}

void BoneMappingDialog::updateStatus()
{
    const BoneMapResult result = boneMapFromNames(mDocument->skeleton(), names());
    mStatus->setText(result.ok() ? tr("Every bone is mapped.") : result.message);
}

void BoneMappingDialog::updatePreview()
{
    if (!mPreview)
        return;
    const Skeleton &skeleton = mDocument->skeleton();
    const BoneMap map = boneMapFromNames(skeleton, names()).map;
    mPreview->setBoneColours(skeleton, map, map.bones[static_cast<size_t>(mCurrentRow)]);
}

void BoneMappingDialog::accept()
{
    const BoneMapNames chosen = names();
    // The automatic map stays "automatic" in the project, so a better detector later applies.
    const BoneMapNames automatic = boneMapNames(mDocument->skeleton(), detectBoneMap(mDocument->skeleton()).map);
    const std::optional<BoneMapNames> override = chosen == automatic ? std::nullopt : std::optional<BoneMapNames>(chosen);
    if (override != mDocument->boneMapOverride()) {
        const EditResult result = mDocument->setBoneMap(override);
        if (!result.ok()) {
            mStatus->setText(result.reason);
            return;
        }
    }
    restorePreview();
    QDialog::accept();
}

void BoneMappingDialog::reject()
{
    restorePreview();
    QDialog::reject();
}

void BoneMappingDialog::restorePreview()
{
    if (mPreview && mDocument->features())
        mPreview->setBoneColours(mDocument->skeleton(), mDocument->features()->boneMap);
}

bool BoneMappingDialog::eventFilter(QObject *watched, QEvent *event)
{
    // The row whose combo box has the focus is the one the 3D view highlights.
    if (event->type() == QEvent::FocusIn) {
        for (size_t b = 0; b < mFrom.size(); ++b)
            if (watched == mFrom[b] || watched == mTo[b])
                setCurrentRow(static_cast<int>(b));
    }
    return QDialog::eventFilter(watched, event);
}

} // namespace mocapcut
