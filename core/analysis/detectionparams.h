#pragma once

#include <QString>

namespace mocapcut {

/**
 * Parameters of a detection run. Everything time-like is in seconds or Hz so that
 * 30 fps and 120 fps takes behave alike; detectors convert with the frame time.
 */
struct DetectionParams {
    QString method = QStringLiteral("swing"); ///< detector id
    double param = 0.5;        ///< the paper's jump parameter, 0..1
    double cutoffHz = 0.5;     ///< low-pass cutoff of the feature signal
    double minGapSeconds = 0.0;///< detector-specific; 0 = detector default

    bool operator==(const DetectionParams &o) const
    {
        return method == o.method && param == o.param && cutoffHz == o.cutoffHz
            && minGapSeconds == o.minGapSeconds;
    }
    bool operator!=(const DetectionParams &o) const { return !(*this == o); }
};

} // namespace mocapcut
