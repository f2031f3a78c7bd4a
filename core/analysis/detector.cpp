// SPDX-License-Identifier: GPL-3.0-or-later
#include "detector.h"

#include "changepointdetector.h"
#include "pcasvddetector.h"
#include "ppcadetector.h"
#include "swingdetector.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

namespace mocapcut {

const std::vector<const Detector *> &Detector::all()
{
    // An explicit list: self-registering statics would be dropped by the linker
    // from the static library. Add new detectors here, the paper's rule first.
    static const SwingDetector swing;
    static const PpcaDetector ppca;
    static const PcaSvdDetector pcasvd;
    static const ChangePointDetector changepoint;
    static const std::vector<const Detector *> detectors{&swing, &pcasvd, &ppca, &changepoint};
    return detectors;
}

const Detector *Detector::find(const QString &id)
{
    for (const Detector *d : all())
        if (d->id() == id)
            return d;
    return nullptr;
}

QString Detector::paramLabel() const
{
    return QCoreApplication::translate("Detector", "&Sensitivity");
}

QString Detector::paramToolTip() const
{
    return QCoreApplication::translate("Detector", "Higher proposes more cuts, lower fewer (0.5 is the evaluated default): it scales the "
                                                   "change-point penalty, PPCA's peak rise and PCA-SVD's threshold");
}

double Detector::minimumClipSeconds() const
{
    return 0.5;
}

QString Detector::describeCandidate(const Candidate &c, double frameTime) const
{
    if (c.kind == Candidate::Kind::Score) {
        return QCoreApplication::translate("Detector", "%1 at %2 s; score %3")
            .arg(c.detector)
            .arg(c.frame * frameTime, 0, 'f', 2)
            .arg(c.score, 0, 'g', 3);
    }
    const QString kind = c.kind == Candidate::Kind::Maximum ? QCoreApplication::translate("Detector", "maximum")
                                                            : QCoreApplication::translate("Detector", "minimum");
    return QCoreApplication::translate("Detector", "%1; swing left %2 rad, right %3 rad, ratio %4 \u2264 %5")
        .arg(kind)
        .arg(c.swingLeft, 0, 'f', 2)
        .arg(c.swingRight, 0, 'f', 2)
        .arg(c.ratio, 0, 'f', 2)
        .arg(c.param, 0, 'f', 2);
}

double Detector::confidence(const Candidate &c) const
{
    if (c.kind != Candidate::Kind::Score)
        return c.param > 0.0f ? std::clamp(1.0 - double(c.ratio) / double(c.param), 0.0, 1.0) : 0.0;
    return std::clamp(double(c.score), 0.0, 1.0);
}

double Detector::marginOver(double multiple)
{
    return multiple > 1.0 ? 1.0 - 1.0 / multiple : 0.0;
}

namespace {

/** The library method: not a Detector (it needs the project's curated takes), but a choice beside them. */
DetectionMethod libraryMethod()
{
    DetectionMethod m;
    m.id = QString::fromLatin1(kLibraryMethodId);
    m.displayName = QCoreApplication::translate("Detector", "Learned from this project");
    m.toolTip = QCoreApplication::translate("Detector", "Cuts and labels learned from the takes of this project you curated "
                                                        "(confirmed cuts and labelled clips)");
    m.paramLabel = QCoreApplication::translate("Detector", "&Sensitivity");
    m.paramToolTip = QCoreApplication::translate("Detector", "Not used: the library learns where to cut from the curated takes");
    m.usesParam = false;
    m.learnsFromProject = true;
    return m;
}

DetectionMethod methodOf(const Detector &d)
{
    DetectionMethod m;
    m.id = d.id();
    m.displayName = d.displayName();
    m.paramLabel = d.paramLabel();
    m.paramToolTip = d.paramToolTip();
    return m;
}

/** The library's cuts are refined change points: they share the change-point detector's minimum clip. */
double libraryMinimumClipSeconds()
{
    return ChangePointDetector().minimumClipSeconds();
}

} // namespace

std::vector<DetectionMethod> detectionMethods()
{
    std::vector<DetectionMethod> out;
    for (const Detector *d : Detector::all())
        out.push_back(methodOf(*d));
    out.push_back(libraryMethod());
    return out;
}

std::optional<DetectionMethod> detectionMethod(const QString &id)
{
    if (id == QLatin1String(kLibraryMethodId))
        return libraryMethod();
    if (const Detector *d = Detector::find(id))
        return methodOf(*d);
    return std::nullopt;
}

QString detectionMethodName(const QString &id)
{
    if (id == QLatin1String(kLibraryMethodId))
        return libraryMethod().displayName;
    if (const Detector *d = Detector::find(id))
        return d->displayName();
    return id;
}

double minClipSeconds(const DetectionParams &params)
{
    if (params.minGapSeconds > 0)
        return params.minGapSeconds;
    if (params.method == QLatin1String(kLibraryMethodId))
        return libraryMinimumClipSeconds();
    if (const Detector *d = Detector::find(params.method))
        return d->minimumClipSeconds();
    return 0.5;
}

namespace {

/** Explains a candidate of the library method (which is no Detector). */
QString describeLibraryCandidate(const Candidate &c, double frameTime)
{
    // The library's cuts are the change points and where it recognises another exercise; none
    // is moved towards where the curated takes put theirs (docs/EVALUATION.md, step 7).
    if (c.score > 0.0f)
        return QCoreApplication::translate("Detector", "learned from this project at %1 s: the movement changes here, or the curated takes' "
                                                       "exercises do; the clip it starts matches its label with confidence %2 %")
            .arg(c.frame * frameTime, 0, 'f', 2)
            .arg(std::lround(c.score * 100.0f));
    // The clip after it is unlike the curated exercises: the cut rests on the change point alone,
    // or, with no change point under it (an older cache, a split), on nothing the tooltip can give.
    if (!(c.ratio > 0.0f))
        return QCoreApplication::translate("Detector", "learned from this project at %1 s; the clip it starts is unlike the curated takes' "
                                                       "exercises, so it has no label")
            .arg(c.frame * frameTime, 0, 'f', 2);
    return QCoreApplication::translate("Detector", "learned from this project at %1 s: the movement changes here (the cut saves %2\u00d7 "
                                                   "the change points' penalty); the clip it starts is unlike the curated takes' exercises, so it has no label")
        .arg(c.frame * frameTime, 0, 'f', 2)
        .arg(c.ratio, 0, 'f', 2);
}

/** Explains and rates candidates whose detector id is unknown (restored by hand, or of another version). */
class UnknownDetector : public Detector {
public:
    QString id() const override { return {}; }
    QString displayName() const override { return {}; }
    DetectionOutput detect(const FeatureSignal &, const DetectionParams &) const override { return {}; }
};

const Detector &detectorOf(const Candidate &c)
{
    static const UnknownDetector unknown;
    const Detector *d = Detector::find(c.detector);
    return d ? *d : unknown;
}

} // namespace

QString describeCandidate(const Candidate &c, double frameTime)
{
    if (c.kind == Candidate::Kind::Score && c.detector == QLatin1String(kLibraryMethodId))
        return describeLibraryCandidate(c, frameTime);
    return detectorOf(c).describeCandidate(c, frameTime);
}

double candidateConfidence(const Candidate &c)
{
    if (c.detector.isEmpty())
        return 0.0;
    if (c.kind == Candidate::Kind::Score && c.detector == QLatin1String(kLibraryMethodId)) {
        // The label confidence of the clip the cut starts; before a clip the library does not
        // recognise, how clearly the movement changes there (as for the change points).
        if (c.score > 0.0f)
            return std::clamp(double(c.score), 0.0, 1.0);
        return Detector::marginOver(c.ratio);
    }
    return detectorOf(c).confidence(c);
}

} // namespace mocapcut
