// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace mocapcut {

/**
 * Identification of this build, for the About dialog, `--version` and bug reports:
 * a version number alone does not tell two development builds apart.
 * The values are generated at build time (cmake/BuildInfo.cmake).
 */
struct BuildInfo {
    /** Short git commit of the sources ("abc1234567", "…-modified" for a dirty tree, "unknown" outside git). */
    static QString commit();
    /** CMake build type (Release, RelWithDebInfo, Debug, …). */
    static QString buildType();
    /** Compiler and its version. */
    static QString compiler();
    /** Version, commit and build type in one line: "0.1.0 (abc1234567, RelWithDebInfo)". */
    static QString versionLine();
};

} // namespace mocapcut
