// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/detectionparams.h"
#include "model/featuresignal.h"

#include <QString>
#include <optional>
#include <vector>

namespace mocapcut {

/**
 * A cut detector. Implementations are stateless and thread-safe; detect() must be
 * fast enough to rerun while a slider moves (it gets the precomputed features).
 *
 * A detector describes itself: everything the editor, the CLI and the project code show or
 * decide about a method comes from here, so adding a detector is one subclass plus one line in
 * Detector::all(). Each subclass also has `static constexpr char kId[]` for code that names
 * a method (defaults, tests).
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

    /** Translated label of DetectionParams::param in the detection panel, with its accelerator. */
    virtual QString paramLabel() const;
    /** Translated tooltip of the parameter slider: what param does for this detector. */
    virtual QString paramToolTip() const;
    /**
     * The shortest clip the detector makes by itself, in seconds (DetectionParams::minGapSeconds
     * overrides it); half a second for detectors without a minimum of their own.
     */
    virtual double minimumClipSeconds() const;
    /**
     * Translated one-line explanation of one of this detector's candidates. The default explains
     * extremum evidence (the swing rule's terms) and gives a score candidate's score.
     */
    virtual QString describeCandidate(const Candidate &c, double frameTime) const;
    /**
     * How sure the detector was of one of its candidates, 0..1 (see candidateConfidence()). The
     * default: for extremum evidence how far the swing ratio clears the jump parameter, for a
     * score the score itself.
     */
    virtual double confidence(const Candidate &c) const;

    /** All registered detectors, the paper's swing rule first. */
    static const std::vector<const Detector *> &all();
    /** The detector with this id, or nullptr. */
    static const Detector *find(const QString &id);
    /** 1 - 1 / multiple for evidence that is a multiple (> 1) of what the detector requires, else 0. */
    static double marginOver(double multiple);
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
    QString toolTip;                 ///< translated; empty when the name says it all
    QString paramLabel;              ///< translated label of the parameter slider, with its accelerator
    QString paramToolTip;            ///< translated
    bool usesParam = true;           ///< false: the slider is disabled (the library learns its cuts)
    bool learnsFromProject = false;  ///< the library method: needs curated takes in the project
};

/** The choices of the method menus: every registered detector, then the library method. */
std::vector<DetectionMethod> detectionMethods();

/** The choice of this method id (a detector or the library), if there is one. */
std::optional<DetectionMethod> detectionMethod(const QString &id);

/** Translated name of a method id (a detector or the library); the id itself when unknown. */
QString detectionMethodName(const QString &id);

/**
 * The shortest clip a detection of these parameters makes, in seconds: minGapSeconds
 * when set, else the detector's Detector::minimumClipSeconds() (the library's cuts are refined
 * change points: the change-point detector's). A re-detection never proposes a candidate
 * closer than this to a cut the user confirmed.
 */
double minClipSeconds(const DetectionParams &params);

/** Translated one-line explanation of why a candidate was proposed (tooltips, CLI): its detector's Detector::describeCandidate(). */
QString describeCandidate(const Candidate &c, double frameTime);

/**
 * How sure the detector was of a candidate, 0..1, for ordering a review least sure first: the
 * learned detector's confidence as it is; for the others, how far the evidence clears the
 * detector's own threshold (1 - threshold / evidence; the swing rule: 1 - ratio / param), so a
 * cut that barely made it is near 0. A candidate without evidence (restored by hand) is 0.
 */
double candidateConfidence(const Candidate &c);

} // namespace mocapcut
