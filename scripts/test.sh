#!/bin/sh
# Installs what is missing, builds, and runs the whole test suite.
set -e
cd "$(dirname "$0")/.."
./scripts/setup-deps.sh
./scripts/build.sh
BUILD_DIR="${MOCAPCUT_BUILD_DIR:-build}"
ctest --test-dir "$BUILD_DIR" --output-on-failure --parallel "$(nproc)"
# ASan + UBSan build of the core suite in build-asan (issue 8). Off by default until its
# run time on the CI machine has been measured; MOCAPCUT_SANITIZE_STEP=1 turns it on.
[ "${MOCAPCUT_SANITIZE_STEP:-0}" = 0 ] || ./scripts/sanitize.sh
