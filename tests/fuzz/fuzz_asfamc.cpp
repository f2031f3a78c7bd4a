// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the ASF parser, the ASF->BVH converter and the AMC parser,
// through their in-memory entry points (AsfParser::parse, AmcParser::parse).
// Input: ASF text, then a line "%%AMC%%", then AMC text (see kSeparator). Without
// the separator the whole input is parsed as ASF only. Seeds: tests/fuzz/corpus/asfamc.
#include "fuzz_common.h"

#include "io/amcparser.h"
#include "io/asfamcconverter.h"
#include "io/asfparser.h"

#include <QByteArray>
#include <QString>
#include <cmath>

namespace mocapcut_fuzz_asfamc {
constexpr char kSeparator[] = "\n%%AMC%%\n";
}

extern "C" int MOCAPCUT_FUZZ_ENTRY(const uint8_t *data, size_t size)
{
    using namespace mocapcut;
    const QByteArray all = QByteArray::fromRawData(reinterpret_cast<const char *>(data), qsizetype(size));
    const qsizetype split = all.indexOf(mocapcut_fuzz_asfamc::kSeparator);
    const qsizetype sepLen = qsizetype(sizeof(mocapcut_fuzz_asfamc::kSeparator) - 1);
    // Views into libFuzzer's buffer (no copies, no terminator), so ASan sees the exact extent of
    // each part, like the memory-mapped files AsfAmcReader::readFile hands to the parsers.
    const char *bytes = reinterpret_cast<const char *>(data);
    const QByteArray asfText = split < 0 ? all : QByteArray::fromRawData(bytes, split);
    const QByteArray amcText = split < 0 ? QByteArray() : QByteArray::fromRawData(bytes + split + sepLen, all.size() - split - sepLen);

    ReadLimits limits;
    limits.maxThreads = 1;
    AsfSkeleton asf;
    QStringList warnings;
    LoadError error;
    if (!AsfParser::parse(asfText, QStringLiteral("fuzz.asf"), asf, warnings, error, limits)) {
        if (error.message.isEmpty())
            __builtin_trap();
        return 0;
    }
    AsfAmcConverter converter(asf);
    if (split < 0)
        return 0;
    AmcMotion motion;
    error = LoadError();
    if (!AmcParser::parse(amcText, QStringLiteral("fuzz.amc"), asf, converter, motion, warnings, error, {}, limits)) {
        if (error.message.isEmpty())
            __builtin_trap();
        return 0;
    }
    const size_t channels = static_cast<size_t>(converter.skeleton().channelCount());
    if (motion.rows.size() != static_cast<size_t>(motion.frameCount) * channels)
        __builtin_trap();
    if (!(motion.frameTime > 0.0) || !std::isfinite(motion.frameTime))
        __builtin_trap();
    return 0;
}
