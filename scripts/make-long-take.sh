#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds a long BVH take for the performance measurements (docs/PERFORMANCE.md) by
# repeating the MOTION rows of a real CMU take: the hierarchy is the take's own,
# frame 0 (the T-pose) appears once, then rows 1..n-1 repeat until FRAMES rows.
# The default, 432,000 frames of CMU 14_20 at 120 fps, is one hour and ~330 MB.
# Write it to /tmp (never commit it).
#
#   scripts/make-long-take.sh [FRAMES] [SOURCE.bvh] [OUT.bvh]
set -e
cd "$(dirname "$0")/.."
FRAMES="${1:-432000}"
SOURCE="${2:-tests/data/cmu/bvh/14_20.bvh}"
OUT="${3:-/tmp/mocapcut-long-${FRAMES}.bvh}"
case "$FRAMES" in
  ''|*[!0-9]*) echo "make-long-take.sh: FRAMES must be a positive integer, not '$FRAMES'" >&2; exit 1 ;;
esac
[ -f "$SOURCE" ] || { echo "make-long-take.sh: no such take: $SOURCE" >&2; exit 1; }
awk -v frames="$FRAMES" '
  { sub(/\r$/, "") }
  state == 0 { if ($1 == "MOTION") state = 1; else print; next }
  state == 1 && $1 == "Frames:" { next }
  state == 1 && $1 == "Frame" { frameTime = $0; state = 2; next }
  state == 2 && NF > 0 { rows[n++] = $0 }
  END {
    if (n < 2) { print "make-long-take.sh: the source has fewer than 2 frames" > "/dev/stderr"; exit 1 }
    print "MOTION"
    print "Frames: " frames
    print frameTime
    print rows[0]
    for (i = 1; i < frames; i++) print rows[1 + (i - 1) % (n - 1)]
  }' "$SOURCE" > "$OUT.part"
mv "$OUT.part" "$OUT"
echo "$OUT: $FRAMES frames, $(wc -c < "$OUT") bytes"
