// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "asfamcconverter.h"
#include "asfskeleton.h"
#include "model/loaderror.h"
#include "takereader.h"

#include <QByteArray>
#include <QStringList>
#include <vector>

namespace mocapcut {

/** What the AMC motion holds after parsing, in Motion layout. */
struct AmcMotion {
    std::vector<float> rows;   ///< frameCount x converter channel count
    int frameCount = 0;
    double frameTime = 1.0 / 120.0;
};

/**
 * Parses Acclaim/CMU motion (.amc): header keywords (`:FULLY-SPECIFIED`,
 * `:DEGREES` / `:RADIANS`, optionally `:SAMPLES-PER-SECOND n`), then frames,
 * each a frame-number line followed by one `bone v1 v2 ...` line per bone with
 * degrees of freedom, values in the bone's dof order. Every frame is converted
 * to a Motion row as soon as it is complete.
 */
class AmcParser {
public:
    static bool parse(const QByteArray &data, const QString &displayName, const AsfSkeleton &asf,
                      AsfAmcConverter &converter, AmcMotion &out, QStringList &warnings,
                      LoadError &error, const ProgressCallback &progress = {},
                      const ReadLimits &limits = {});
};

} // namespace mocapcut
