// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace mocapcut::cli {

/**
 * `mocapcut-cli project stats PROJECT [--json]`: how the proposals did on the curated takes
 * (library/proposalstats.h), per take and pooled, from the project file alone (no motion,
 * no feature cache). Returns an ExitCode.
 */
int printProposalStats(const QString &projectPath, bool json);

} // namespace mocapcut::cli
