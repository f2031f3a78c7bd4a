// SPDX-License-Identifier: GPL-3.0-or-later
#include "groundtruthcontroller.h"

#include "document/motiondocument.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>

namespace mocapcut {

GroundTruthController::GroundTruthController(QWidget *dialogParent, QObject *parent)
    : QObject(parent)
    , mDialogParent(dialogParent)
{
}

GroundTruthController::~GroundTruthController() = default;

const GroundTruth *GroundTruthController::truthFor(const MotionDocument *doc) const
{
    if (!doc)
        return nullptr;
    const auto it = mEntries.find(doc);
    return it == mEntries.end() ? nullptr : &it->second.truth;
}

MotionDocument *GroundTruthController::currentDocument() const
{
    return mCurrent;
}

const GroundTruth *GroundTruthController::currentTruth() const
{
    return truthFor(mCurrent);
}

QString GroundTruthController::currentPath() const
{
    const auto it = mEntries.find(mCurrent.data());
    return it == mEntries.end() ? QString() : it->second.path;
}

void GroundTruthController::setCurrentDocument(MotionDocument *doc)
{
    if (mCurrent == doc)
        return;
    mCurrent = doc;
    emit truthChanged();
}

bool GroundTruthController::importDialog()
{
    if (!mCurrent) {
        fail(tr("Open a take before importing its ground truth."));
        return false;
    }
    QSettings settings;
    const QString dir = settings.value(QStringLiteral("groundTruth/lastDir"), QDir::homePath()).toString();
    const QString path = QFileDialog::getOpenFileName(mDialogParent, tr("Import Ground Truth for %1").arg(mCurrent->name()),
                                                      dir, tr("Ground truth (*.json);;All files (*)"));
    if (path.isEmpty())
        return false;
    settings.setValue(QStringLiteral("groundTruth/lastDir"), QFileInfo(path).absolutePath());
    return importFile(path);
}

bool GroundTruthController::importFile(const QString &path)
{
    if (!mCurrent) {
        fail(tr("Open a take before importing its ground truth."));
        return false;
    }
    QString error;
    std::optional<GroundTruth> truth = GroundTruth::readFile(path, &error);
    const QString file = QDir::toNativeSeparators(path);
    if (!truth) {
        fail(error.isEmpty() ? tr("%1: not a ground-truth file.").arg(file) : error);
        return false;
    }
    const int frames = mCurrent->frameCount();
    if (truth->frames > 0 && truth->frames != frames) {
        fail(tr("%1: annotated for %2 frames, but take %3 has %4 frames.")
                 .arg(file).arg(truth->frames).arg(mCurrent->name()).arg(frames));
        return false;
    }
    for (const int cut : truth->cuts) {
        if (cut < 0 || cut >= frames) {
            fail(tr("%1: cut at frame %2 lies outside take %3 (frames 0 to %4).")
                     .arg(file).arg(cut).arg(mCurrent->name()).arg(frames - 1));
            return false;
        }
    }
    const QString take = truth->take;
    MotionDocument *doc = mCurrent.data();
    if (!mEntries.count(doc)) {
        // A closed take's truth goes with it (a new document could reuse the address).
        connect(doc, &QObject::destroyed, this, [this, doc] { mEntries.erase(doc); });
    }
    mEntries[doc] = Entry{std::move(*truth), path};
    if (!take.isEmpty() && take != mCurrent->name())
        emit statusMessage(tr("Ground truth of \"%1\" imported for take \"%2\".").arg(take, mCurrent->name()));
    else
        emit statusMessage(tr("Imported %n true cut(s) for %1.", nullptr, int(currentTruth()->cuts.size())).arg(mCurrent->name()));
    emit truthChanged();
    emit truthImported();
    return true;
}

void GroundTruthController::clearCurrent()
{
    if (mEntries.erase(mCurrent.data()) > 0)
        emit truthChanged();
}

void GroundTruthController::setMarkersVisible(bool on)
{
    if (mMarkersVisible == on)
        return;
    mMarkersVisible = on;
    emit markersVisibleChanged(on);
}

void GroundTruthController::fail(const QString &message)
{
    emit errorOccurred(message);
    if (mInteractive)
        QMessageBox::warning(mDialogParent, tr("Import Ground Truth"), message);
}

} // namespace mocapcut
