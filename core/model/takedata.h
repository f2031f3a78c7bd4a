// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bonemap.h"
#include "cutlist.h"
#include "detectionparams.h"
#include "featuresignal.h"
#include "proposalrecord.h"
#include "suggestedlabel.h"
#include "take.h"

#include <QByteArray>
#include <QString>
#include <array>
#include <memory>
#include <optional>
#include <utility>

namespace mocapcut {

/** Whether the source take file behind a document is usable. */
enum class SourceState {
    Ok,       ///< loaded, matches what the project recorded
    Missing,  ///< the file is not there (or unreadable): cuts kept, relocate() it
    Changed   ///< loaded, but its SHA-256 or frame count differs from the project's record
};

/** Where a take came from and what the project knew about it. */
struct SourceInfo {
    QString absolutePath;
    QString relativePath;   ///< relative to the project file (as saved); may be empty
    QByteArray sha256;      ///< hex, of the file as last loaded or saved
    int frameCount = 0;     ///< as last loaded or saved
    /** Which of the file's animations is the take (FBX, glTF and Collada files may hold several). */
    int animation = 0;
    SourceState state = SourceState::Ok;
    QString stateMessage;   ///< translated detail for Missing/Changed ("file not found: ...")

    bool operator==(const SourceInfo &o) const
    {
        return absolutePath == o.absolutePath && relativePath == o.relativePath && sha256 == o.sha256
            && frameCount == o.frameCount && animation == o.animation && state == o.state;
    }
};

/**
 * Everything a MotionDocument holds, as a plain value. Loaders build it on a
 * worker thread (no QObjects involved); MotionDocument::adopt() swaps it in on
 * the caller's thread.
 */
struct TakeData {
    QString name;                                    ///< display name (file base name by default)
    Take take;                                       ///< empty skeleton/motion when the source is missing
    std::shared_ptr<const FeatureSignal> features;   ///< null when missing or bone map incomplete
    std::shared_ptr<const DetectionOutput> detection;///< last detection run (chart); may be null
    QString featureMessage;                          ///< why features is null (bone map problem), translated
    CutList cuts;
    DetectionParams params;
    std::optional<BoneMapNames> boneMapOverride;
    SourceInfo source;
    /** Seconds per frame of the source as last analysed: what frameTime() says while neither motion nor features are loaded (a take opened from the feature cache). */
    double frameTime = 0.0;
    /** The take's feature-cache file when the project was opened from its caches (see project/takecache.h); may be empty. */
    QString featureCacheFile;
    /** Labels the project's curated takes suggest (detection method "library"); saved with the take. */
    SuggestedLabels suggestions;
    /** Label suggestions the user dismissed, by clip: renewed proposals leave them out (saved with the take). */
    DismissedSuggestions dismissed;
    /** What the last detection run proposed, before the user's edits (saved with the take; may be unset). */
    ProposalRecord proposal;
    /** When the user last edited the take (an undo entry, its undo or redo), ms since the epoch in UTC; 0 = never. Saved with the take. */
    qint64 editedMs = 0;
};

} // namespace mocapcut
