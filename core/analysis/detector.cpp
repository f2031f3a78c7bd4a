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

std::vector<DetectionMethod> detectionMethods()
{
    std::vector<DetectionMethod> out;
    for (const Detector *d : Detector::all())
        out.push_back({d->id(), d->displayName(), false});
    out.push_back({QString::fromLatin1(kLibraryMethodId), detectionMethodName(QString::fromLatin1(kLibraryMethodId)), true});
    return out;
}

QString detectionMethodName(const QString &id)
{
    if (id == QLatin1String(kLibraryMethodId))
        return QCoreApplication::translate("Detector", "Learned from this project");
    if (const Detector *d = Detector::find(id))
        return d->displayName();
    return id;
}

double minClipSeconds(const DetectionParams &params)
{
    if (params.minGapSeconds > 0)
        return params.minGapSeconds;
    // The library's cuts are refined change points: the same minimum clip.
    if (params.method == QLatin1String("changepoint") || params.method == QLatin1String(kLibraryMethodId))
        return ChangePointSettings().minSegmentSeconds;
    return 0.5;
}

QString describeCandidate(const Candidate &c, double frameTime)
{
    if (c.kind == Candidate::Kind::Score && c.detector == QLatin1String("changepoint")) {
        return QCoreApplication::translate("Detector", "movement changes at %1 s: pose distributions before and after differ by MMD\u00b2 %2; the cut saves %3\u00d7 the penalty (%4 s)")
            .arg(c.frame * frameTime, 0, 'f', 2)
            .arg(c.score, 0, 'f', 3)
            .arg(c.ratio, 0, 'f', 2)
            .arg(c.param, 0, 'f', 2);
    }
    if (c.kind == Candidate::Kind::Score && c.detector == QLatin1String("ppca")) {
        return QCoreApplication::translate("Detector", "PPCA at %1 s: the next frames fit the model of the clip so far badly; Mahalanobis distance rose %2 over its valley (%3\u00d7 the required rise)")
            .arg(c.frame * frameTime, 0, 'f', 2)
            .arg(c.score, 0, 'g', 3)
            .arg(c.ratio, 0, 'f', 2);
    }
    if (c.kind == Candidate::Kind::Score && c.detector == QLatin1String("pcasvd")) {
        return QCoreApplication::translate("Detector", "PCA-SVD at %1 s: the projection error of the clip's low-dimensional fit grows faster than before, %2 standard deviations above its mean rate (a cut needs %3)")
            .arg(c.frame * frameTime, 0, 'f', 2)
            .arg(c.score, 0, 'f', 1)
            .arg(c.param, 0, 'f', 1);
    }
    if (c.kind == Candidate::Kind::Score && c.detector == QLatin1String(kLibraryMethodId)) {
        return QCoreApplication::translate("Detector", "learned from this project at %1 s: the movement changes here, and the cut sits "
                                                       "where the curated takes put theirs; the clip it starts matches the curated clips "
                                                       "with confidence %2 %")
            .arg(c.frame * frameTime, 0, 'f', 2)
            .arg(std::lround(c.score * 100.0f));
    }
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

double candidateConfidence(const Candidate &c)
{
    // Evidence that is a multiple of what the detector requires (ratio >= 1 at a proposed cut).
    const auto margin = [](double multiple) { return multiple > 1.0 ? 1.0 - 1.0 / multiple : 0.0; };
    if (c.detector.isEmpty())
        return 0.0;
    if (c.kind != Candidate::Kind::Score)
        return c.param > 0.0f ? std::clamp(1.0 - double(c.ratio) / double(c.param), 0.0, 1.0) : 0.0;
    if (c.detector == QLatin1String(kLibraryMethodId))
        return std::clamp(double(c.score), 0.0, 1.0);
    if (c.detector == QLatin1String("changepoint") || c.detector == QLatin1String("ppca"))
        return margin(c.ratio);
    if (c.detector == QLatin1String("pcasvd"))
        return c.param > 0.0f ? margin(double(c.score) / double(c.param)) : 0.0;
    return std::clamp(double(c.score), 0.0, 1.0);
}

} // namespace mocapcut
