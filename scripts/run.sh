#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs what is missing, builds, and runs MocapCut on the bundled sample take.
set -e
cd "$(dirname "$0")/.."
./scripts/setup-deps.sh
./scripts/build.sh
BUILD_DIR="${MOCAPCUT_BUILD_DIR:-build}"
SAMPLE=resources/samples/13_29.bvh
if [ -x "$BUILD_DIR/app/mocapcut" ]; then
  if [ -z "$DISPLAY" ] && [ -z "$WAYLAND_DISPLAY" ]; then
    echo "No display found: starting the editor under xvfb-run (headless)." >&2
    exec xvfb-run -a -s "-screen 0 1600x1000x24" "$BUILD_DIR/app/mocapcut" "$SAMPLE" "$@"
  fi
  exec "$BUILD_DIR/app/mocapcut" "$SAMPLE" "$@"
fi
exec "$BUILD_DIR/app/mocapcut-cli" detect "$SAMPLE" --json "$@"
