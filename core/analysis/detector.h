// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/detectionparams.h"
#include "model/featuresignal.h"

#include <QString>
#include <vector>

namespace mocapcut {

/**
 * A cut detector. Implementations are stateless and thread-safe; detect() must be
 * fast enough to rerun while a slider moves (it gets the precomputed features).
 */
class Detector {
public:
    virtual ~Detector() = default;
    /** Stable id used in project files and the CLI ("swing", "ppca", ...). */
    virtual QString id() const = 0;
    /** Translated name for menus. */
    virtual QString displayName() const = 0;
    /** motion/skeleton-level inputs some detectors need beyond Q live in FeatureSignal. */
    virtual DetectionOutput detect(const FeatureSignal &features, const DetectionParams &params) const = 0;

    /** All registered detectors, the paper's swing rule first. */
    static const std::vector<const Detector *> &all();
    /** The detector with this id, or nullptr. */
    static const Detector *find(const QString &id);
};

/**
 * Id of the method "Learned from this project" (the library detector, retrieval/labellibrary):
 * not a Detector, because it needs the project's curated takes besides the take's features; the
 * library layer runs it (library/libraryproposer, library/curatedlibrary).
 */
inline constexpr char kLibraryMethodId[] = "library";

/** One entry of the editor's detection-method choice. */
struct DetectionMethod {
    QString id;
    QString displayName;             ///< translated
    bool learnsFromProject = false;  ///< the library method: needs curated takes in the project
};

/** The choices of the method menus: every registered detector, then the library method. */
std::vector<DetectionMethod> detectionMethods();

/** Translated name of a method id (a detector or the library); the id itself when unknown. */
QString detectionMethodName(const QString &id);

/**
 * The shortest clip a detection of these parameters makes, in seconds: minGapSeconds
 * when set, else the change-point detector's minimum segment, else half a second (the
 * other detectors have no minimum of their own). A re-detection never proposes a
 * candidate closer than this to a cut the user confirmed.
 */
double minClipSeconds(const DetectionParams &params);

/** Translated one-line explanation of why a candidate was proposed (tooltips, CLI). */
QString describeCandidate(const Candidate &c, double frameTime);

/**
 * How sure the detector was of a candidate, 0..1, for ordering a review least sure first: the
 * learned detector's confidence as it is; for the others, how far the evidence clears the
 * detector's own threshold (1 - threshold / evidence; the swing rule: 1 - ratio / param), so a
 * cut that barely made it is near 0. A candidate without evidence (restored by hand) is 0.
 */
double candidateConfidence(const Candidate &c);

} // namespace mocapcut
