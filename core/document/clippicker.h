// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/cutlist.h"
#include "model/detectionparams.h"
#include "model/featuresignal.h"

#include <QList>
#include <QString>

namespace mocapcut {

class MotionDocument;

/**
 * "Pick a frame, get its clip" (the paper's future work (b)).
 *
 * Given one frame, or several selected frames, the result is the clip that
 * contains them. When the frames fall into different clips, the result is the
 * smallest run of consecutive clips covering all of them (from the clip of the
 * earliest frame to the clip of the latest), and clipSpan says how many clips
 * that is; callers that want a single clip only check clipSpan == 1.
 *
 * When the take has no cuts yet, nothing needs to be segmented: the detector
 * runs on a window of the features around the frames only (growing the window
 * until a candidate is found on each side, or the take's ends are reached) and
 * the nearest candidate cut on either side bounds the clip.
 */
struct ClipPick {
    QString reason;          ///< translated refusal; empty on success
    int first = 0;           ///< first frame, inclusive
    int last = -1;           ///< last frame, inclusive
    int firstClip = -1;      ///< index of the first covered clip (-1 when from detection)
    int clipSpan = 0;        ///< number of clips covered (1 = the frames share one clip)
    bool fromDetection = false;
    QString label;           ///< label of the clip when clipSpan == 1, else empty

    bool ok() const { return reason.isEmpty(); }
    int frameCount() const { return last - first + 1; }
};

class ClipPicker {
public:
    /** From existing cuts. Refuses empty selections and frames outside the take. */
    static ClipPick fromCuts(const CutList &cuts, const QList<int> &frames);

    /**
     * By local detection on features around the frames (no cut list needed).
     * windowSeconds is the initial half width of the analysed window.
     */
    static ClipPick byDetection(const FeatureSignal &features, const DetectionParams &params,
                                const QList<int> &frames, double windowSeconds = 8.0);

    /** The document's cuts if it has any, otherwise byDetection() on its features. */
    static ClipPick pick(const MotionDocument &doc, const QList<int> &frames);
};

} // namespace mocapcut
