#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs what is missing, builds, and runs the whole test suite.
set -e
cd "$(dirname "$0")/.."
./scripts/setup-deps.sh
# The include layering of docs/ARCHITECTURE.md, before spending minutes on a build.
./scripts/check-layers.sh
BUILD_DIR="${MOCAPCUT_BUILD_DIR:-build}"
# A build dir this script creates (a fresh clone, as in CI) keeps line tables only (-g1): what
# a backtrace of a failed test needs (function, file, line), and it compiles and links faster
# than -g (docs/PERFORMANCE.md, "Build and CI time"). A build dir made by scripts/build.sh keeps
# its full debug information.
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  ./scripts/build.sh -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
else
  ./scripts/build.sh
fi
ctest --test-dir "$BUILD_DIR" --output-on-failure --parallel "$(nproc)"
# ASan + UBSan build of the core suite (fuzz regressions included) in build-asan; it prints
# its own build and test times. MOCAPCUT_SANITIZE_STEP=0 skips it for a quick local run.
[ "${MOCAPCUT_SANITIZE_STEP:-1}" = 0 ] || ./scripts/sanitize.sh
