#!/bin/sh
# Installs what is missing, builds, and runs the whole test suite.
set -e
cd "$(dirname "$0")/.."
./scripts/setup-deps.sh
./scripts/build.sh
BUILD_DIR="${MOCAPCUT_BUILD_DIR:-build}"
ctest --test-dir "$BUILD_DIR" --output-on-failure --parallel "$(nproc)"
# ASan + UBSan build of the core suite (fuzz regressions included) in build-asan (issue 8).
# Measured on a clean clone of this 2-core machine: 16.6 min of CPU, 12-17 min wall
# (build 783 s + tests 220 s while the machine was shared), after the ~8.3 min above.
# MOCAPCUT_SANITIZE_STEP=0 skips it for a quick local run.
[ "${MOCAPCUT_SANITIZE_STEP:-1}" = 0 ] || ./scripts/sanitize.sh
