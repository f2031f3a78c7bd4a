// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "asfskeleton.h"
#include "model/loaderror.h"
#include "takereader.h"

#include <QByteArray>
#include <QStringList>

namespace mocapcut {

/**
 * Parses an Acclaim/CMU skeleton file (.asf): `:units`, `:root`, `:bonedata`,
 * `:hierarchy`. Bones not reachable from the root are dropped with a warning;
 * everything else that does not make sense is a LoadError with line and column.
 */
class AsfParser {
public:
    static bool parse(const QByteArray &data, const QString &displayName, AsfSkeleton &out,
                      QStringList &warnings, LoadError &error, const ReadLimits &limits = {});
};

} // namespace mocapcut
