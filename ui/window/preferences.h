// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/clipexporter.h"
#include "model/detectionparams.h"

#include <QObject>
#include <QString>

namespace mocapcut {

/**
 * The editor's preferences, stored in QSettings, with a signal per setting so that
 * whoever depends on one (the chart's snapping, the autosave timer, the Detection
 * panel) follows a change wherever it was made: the Preferences dialog, the chart's
 * own Snap toggle, a test. One instance per application (instance()).
 */
class Preferences : public QObject {
    Q_OBJECT
public:
    static Preferences &instance();

    /** Minutes between autosaves; 0 = off. */
    int autosaveMinutes() const;
    void setAutosaveMinutes(int minutes);

    /** Whether dragged cuts snap to extrema of the filtered signal. */
    /** Marking while watching: how long before the key press the user saw the change (default 0.25 s). */
    double reactionSeconds() const;
    void setReactionSeconds(double seconds);
    static constexpr double kDefaultReactionSeconds = 0.25;

    /** Whether the chart marks rejected candidates (its "Show Rejected Cuts" toggle, remembered). */
    bool showRejected() const;
    void setShowRejected(bool on);

    bool snapping() const;
    void setSnapping(bool on);

    /**
     * Detector that proposes the cuts of a take opened in the editor (projects keep their
     * own). Default: the change-point detector, which needs the fewest edits on the
     * annotated takes (docs/EVALUATION.md); the paper's swing rule is one choice away.
     * An id this version does not know reads as the default.
     */
    QString newTakeMethod() const;
    void setNewTakeMethod(const QString &id);
    /**
     * Whether a take added to a project with curated takes gets the proposals learned from
     * them, and curating a take renews the others' (default on). Off: new takes keep
     * newTakeMethod()'s candidates; "Learned from this project" stays one choice away.
     */
    bool learnFromProject() const;
    void setLearnFromProject(bool on);
    /** Default detection parameters with newTakeMethod(). */
    DetectionParams newTakeParams() const;

    /**
     * How File > Export Clips writes: BVH (the default) or glTF, and for glTF a file per
     * clip or one file per take with each clip a named animation; the seam blend of clips
     * with a loop range (ExportOptions::seamBlendFrames, 0 while it is off). Only these are
     * stored; the other options keep their defaults.
     */
    ExportOptions exportOptions() const;
    void setExportFormat(ExportFormat format, bool oneFilePerTake);
    /** Whether export blends loop seams (off by default), and over how many frames (kept while off). */
    bool exportSeamBlend() const;
    int exportSeamBlendFrames() const;
    void setExportSeamBlend(bool on, int frames);
    /** The seam blend's frames until the user picks others: 0.1 s at 120 fps. */
    static constexpr int kDefaultSeamBlendFrames = 12;

signals:
    void autosaveMinutesChanged(int minutes);
    void snappingChanged(bool on);
    void reactionSecondsChanged(double seconds);
    void newTakeMethodChanged(const QString &id);
    void learnFromProjectChanged(bool on);
    void exportFormatChanged();

private:
    Preferences() = default;
};

} // namespace mocapcut
