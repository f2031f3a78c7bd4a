#include "detector.h"

#include "swingdetector.h"

#include <QCoreApplication>

namespace mocapcut {

const std::vector<const Detector *> &Detector::all()
{
    // An explicit list: self-registering statics would be dropped by the linker
    // from the static library. Add new detectors here, the paper's rule first.
    static const SwingDetector swing;
    static const std::vector<const Detector *> detectors{&swing};
    return detectors;
}

const Detector *Detector::find(const QString &id)
{
    for (const Detector *d : all())
        if (d->id() == id)
            return d;
    return nullptr;
}

QString describeCandidate(const Candidate &c, double frameTime)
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

} // namespace mocapcut
