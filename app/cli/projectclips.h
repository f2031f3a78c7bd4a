// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace mocapcut {
struct LoadedProject;
}

namespace mocapcut::cli {

/**
 * `mocapcut-cli project clips PROJECT [--label L] [--json]`: every clip labelled L across the
 * project's takes (every labelled clip without --label), with its take, range, duration and
 * loop (project/libraryclips.h), from the cut lists alone. Returns an ExitCode.
 */
int printLibraryClips(const LoadedProject &project, const QString &label, bool json);

} // namespace mocapcut::cli
