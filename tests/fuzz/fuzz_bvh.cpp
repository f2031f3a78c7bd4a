// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: BvhReader::readData on arbitrary bytes.
// Build and run: see tests/fuzz/README.md.
#include "fuzz_common.h"

#include "io/takereader.h"

#include <QByteArray>
#include <QString>
#include <cmath>

extern "C" int MOCAPCUT_FUZZ_ENTRY(const uint8_t *data, size_t size)
{
    using namespace mocapcut;
    const QByteArray bytes = QByteArray::fromRawData(reinterpret_cast<const char *>(data), qsizetype(size));
    ReadLimits limits;        // the application's limits: a small input must never allocate much
    limits.maxThreads = 1;    // deterministic; inputs are far below the parallel threshold anyway
    Take take;
    LoadError error;
    const bool ok = BvhReader::readData(bytes, QStringLiteral("fuzz.bvh"), take, error, {}, limits);
    // Invariants of the contract: success means a consistent take, failure means a message.
    if (ok) {
        if (take.motion.channelCount() != take.skeleton.channelCount())
            __builtin_trap();
        if (!(take.motion.frameTime() > 0.0) || !std::isfinite(take.motion.frameTime()))
            __builtin_trap();
        for (const float v : take.motion.data())
            if (!std::isfinite(v))
                __builtin_trap();
    } else if (error.message.isEmpty()) {
        __builtin_trap();
    }
    return 0;
}
