#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Configures and builds MocapCut into ./build (Ninja, ccache when present).
# Extra arguments go to the CMake configure step.
set -e
cd "$(dirname "$0")/.."
BUILD_DIR="${MOCAPCUT_BUILD_DIR:-build}"
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMOCAPCUT_WERROR=ON "$@"
elif [ $# -gt 0 ]; then
  cmake "$BUILD_DIR" "$@"
fi
cmake --build "$BUILD_DIR" --parallel "$(nproc)"
