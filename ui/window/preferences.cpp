// SPDX-License-Identifier: GPL-3.0-or-later
#include "preferences.h"

#include "analysis/changepointdetector.h"
#include "analysis/detector.h"
#include "io/exportformats.h"

#include <QSettings>

namespace mocapcut {

namespace {
const char *const kAutosaveKey = "autosave/intervalMinutes";
const char *const kSnapKey = "chart/snapToExtrema";
const char *const kReactionKey = "playback/reactionSeconds";
const char *const kShowRejectedKey = "chart/showRejected";
const char *const kNewTakeMethodKey = "detection/newTakeMethod";
const char *const kDefaultNewTakeMethod = ChangePointDetector::kId;
const char *const kLearnFromProjectKey = "detection/learnFromProject";
const char *const kExportFormatKey = "export/format";
const char *const kExportOneFileKey = "export/oneFilePerTake";
const char *const kExportSeamBlendKey = "export/seamBlend";
const char *const kExportSeamBlendFramesKey = "export/seamBlendFrames";
constexpr int kDefaultAutosaveMinutes = 2;
} // namespace

Preferences &Preferences::instance()
{
    static Preferences preferences;
    return preferences;
}

int Preferences::autosaveMinutes() const
{
    return QSettings().value(QLatin1String(kAutosaveKey), kDefaultAutosaveMinutes).toInt();
}

void Preferences::setAutosaveMinutes(int minutes)
{
    if (minutes == autosaveMinutes())
        return;
    QSettings().setValue(QLatin1String(kAutosaveKey), minutes);
    emit autosaveMinutesChanged(minutes);
}

double Preferences::reactionSeconds() const
{
    bool ok = false;
    const double s = QSettings().value(QLatin1String(kReactionKey), kDefaultReactionSeconds).toDouble(&ok);
    return ok && s >= 0.0 && s <= 2.0 ? s : kDefaultReactionSeconds;
}

void Preferences::setReactionSeconds(double seconds)
{
    if (seconds == reactionSeconds())
        return;
    QSettings().setValue(QLatin1String(kReactionKey), seconds);
    emit reactionSecondsChanged(seconds);
}

bool Preferences::showRejected() const
{
    return QSettings().value(QLatin1String(kShowRejectedKey), false).toBool();
}

void Preferences::setShowRejected(bool on)
{
    QSettings().setValue(QLatin1String(kShowRejectedKey), on);
}

bool Preferences::snapping() const
{
    return QSettings().value(QLatin1String(kSnapKey), true).toBool();
}

void Preferences::setSnapping(bool on)
{
    if (on == snapping())
        return;
    QSettings().setValue(QLatin1String(kSnapKey), on);
    emit snappingChanged(on);
}

QString Preferences::newTakeMethod() const
{
    const QString id = QSettings().value(QLatin1String(kNewTakeMethodKey), QLatin1String(kDefaultNewTakeMethod)).toString();
    if (Detector::find(id))
        return id;
    // An unknown id (a detector of another version): the default, or the paper's rule.
    return Detector::find(QLatin1String(kDefaultNewTakeMethod)) ? QString::fromLatin1(kDefaultNewTakeMethod) : DetectionParams().method;
}

void Preferences::setNewTakeMethod(const QString &id)
{
    const QString before = newTakeMethod();
    QSettings().setValue(QLatin1String(kNewTakeMethodKey), id);
    const QString after = newTakeMethod();
    if (after != before)
        emit newTakeMethodChanged(after);
}

bool Preferences::learnFromProject() const
{
    return QSettings().value(QLatin1String(kLearnFromProjectKey), true).toBool();
}

void Preferences::setLearnFromProject(bool on)
{
    if (on == learnFromProject())
        return;
    QSettings().setValue(QLatin1String(kLearnFromProjectKey), on);
    emit learnFromProjectChanged(on);
}

DetectionParams Preferences::newTakeParams() const
{
    DetectionParams p;
    p.method = newTakeMethod();
    return p;
}

ExportOptions Preferences::exportOptions() const
{
    QSettings settings;
    ExportOptions options;
    const QString format = settings.value(QLatin1String(kExportFormatKey)).toString();
    if (const std::optional<ExportFormat> saved = exportFormatById(format)) {
        options.format = *saved;
        if (exportFormatInfo(*saved).severalAnimations)
            options.oneFilePerTake = settings.value(QLatin1String(kExportOneFileKey), false).toBool();
    }
    options.seamBlendFrames = exportSeamBlend() ? exportSeamBlendFrames() : 0;
    return options;
}

bool Preferences::exportSeamBlend() const
{
    return QSettings().value(QLatin1String(kExportSeamBlendKey), false).toBool();
}

int Preferences::exportSeamBlendFrames() const
{
    bool ok = false;
    const int frames = QSettings().value(QLatin1String(kExportSeamBlendFramesKey), kDefaultSeamBlendFrames).toInt(&ok);
    return ok && frames > 0 ? frames : kDefaultSeamBlendFrames;  // a hand-edited setting of 0 or text reads as the default
}

void Preferences::setExportSeamBlend(bool on, int frames)
{
    QSettings settings;
    settings.setValue(QLatin1String(kExportSeamBlendKey), on);
    settings.setValue(QLatin1String(kExportSeamBlendFramesKey), frames > 0 ? frames : kDefaultSeamBlendFrames);
}

void Preferences::setExportFormat(ExportFormat format, bool oneFilePerTake)
{
    const ExportOptions before = exportOptions();
    QSettings settings;
    settings.setValue(QLatin1String(kExportFormatKey), exportFormatInfo(format).id);
    settings.setValue(QLatin1String(kExportOneFileKey), oneFilePerTake);
    const ExportOptions after = exportOptions();
    if (after.format != before.format || after.oneFilePerTake != before.oneFilePerTake)
        emit exportFormatChanged();
}

} // namespace mocapcut
