// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/take.h"
#include "takereader.h"

#include <QByteArray>

namespace mocapcut {

/**
 * A compact binary form of a Take (skeleton, motion, source path, format, warnings, up
 * axis) for handing a take from the import helper process to the application. decode()
 * trusts nothing: counts are bounded by the read limits and the skeleton, every value must
 * be finite, parents must precede children.
 */
class TakeCodec {
public:
    static QByteArray encode(const Take &take);
    static bool decode(const QByteArray &bytes, Take &out, const ReadLimits &limits = {});
};

} // namespace mocapcut
