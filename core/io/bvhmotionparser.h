// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/loaderror.h"

#include <QtGlobal>
#include <vector>

namespace mocapcut::bvh {

/** Why the MOTION rows could not be read; pos points into the text (for line/column). */
struct MotionError {
    enum class Kind {
        None,
        TooFewValues,   ///< a row ended early (pos = the line break or the end of the text)
        TooManyValues,  ///< pos = the first extra value
        NotANumber,     ///< pos = the offending token
        NonFinite,      ///< NaN or infinity
        OutOfRange,     ///< does not fit a float
        TooManyFrames,  ///< more rows than ReadLimits::maxFrames / maxValues allow
        OutOfMemory,
        Cancelled,
    };
    Kind kind = Kind::None;
    const char *pos = nullptr;
    qint64 frame = 0;    ///< 0-based row the error is in
    int valuesFound = 0; ///< values read on that row before the error
};

/** What the MOTION parser needs to know besides the text. */
struct MotionParseOptions {
    int channels = 0;
    qint64 declaredFrames = 0;   ///< the Frames: value, only a capacity hint
    qint64 maxFrames = 0;
    qint64 maxValues = 0;
    int maxThreads = 0;          ///< 0 = one per core
    const ProgressCallback *progress = nullptr;
    qint64 progressOffset = 0;   ///< bytes before the MOTION rows (progress is reported file-wide)
    qint64 progressTotal = 0;
    /**
     * The text is a read-only file mapping: pages already parsed may be dropped from
     * the resident set (they fault back in from the file if read again, e.g. to locate
     * an error). Keeps the peak memory of a 330 MB take near its float data instead of
     * text + floats. Never set it for heap memory.
     */
    bool releaseInput = false;
};

/**
 * The hot loop of the BVH reader: the rows after "Frame Time:" straight into one
 * contiguous float vector. One row is one line of exactly `channels` numbers;
 * blank lines are skipped. No allocation per row and no QString: the output is
 * sized once from a bound the text can actually hold (never from Frames: alone).
 * Large blocks are cut at line boundaries and parsed on all cores; errors still
 * name the first bad row of the file.
 */
class BvhMotionParser {
public:
    /** Step between progress reports and cancellation checks. */
    static constexpr qint64 progressStep = qint64(1) << 20;
    /** Blocks at least this large are parsed in parallel. */
    static constexpr qint64 parallelThreshold = qint64(8) << 20;

    /**
     * Parses [begin, end). On success data holds frames * channels values and
     * true is returned; otherwise error says what and where.
     */
    static bool parse(const char *begin, const char *end, const MotionParseOptions &options,
                      std::vector<float> &data, qint64 &frames, MotionError &error);

    /** Upper bound of the rows [begin, end) can hold: each value needs a digit and a separator. */
    static qint64 rowBound(qint64 bytes, int channels) { return (bytes + 1) / (2 * qint64(channels)) + 1; }
};

} // namespace mocapcut::bvh
