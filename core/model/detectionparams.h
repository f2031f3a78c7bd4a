// SPDX-License-Identifier: GPL-3.0-or-later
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
    /**
     * Low-pass cutoff of the feature signal (-3 dB point of the Gaussian, see
     * LowPassFilter). 2 Hz keeps the fundamental of everyday periodic actions
     * (walk/run strides, jumping jacks, punches, scrubbing: cycles of 0.5 s and
     * longer) so periodic motion shows as even swings the rule ignores, and
     * removes what makes spurious extrema: marker jitter, tremor and the higher
     * harmonics of Q (a 4 Hz component keeps 6 %, 6 Hz 0.2 %). sigma = 66 ms.
     */
    double cutoffHz = 2.0;
    double minGapSeconds = 0.0;///< detector-specific; 0 = detector default

    bool operator==(const DetectionParams &o) const
    {
        return method == o.method && param == o.param && cutoffHz == o.cutoffHz
            && minGapSeconds == o.minGapSeconds;
    }
    bool operator!=(const DetectionParams &o) const { return !(*this == o); }
};

} // namespace mocapcut
