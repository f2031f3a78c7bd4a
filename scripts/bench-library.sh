#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The library benchmark (docs/PERFORMANCE.md): for each N, a library of N takes of
# 5,000-10,000 frames made by make-library.sh (in ROOT/lib-N, default /work/lib-N; kept
# outside the repository; above 5,000 takes, or with LIBRARY_FRAMES=MIN-MAX, short takes of
# 600-1,200 frames in ROOT/lib-N-MIN-MAX), its feature cache built and its annotated takes curated
# (import-truth) once, then, on the warm cache, time and peak memory of:
#   open      mocapcut-cli project cache P       (project file + every take's cache header)
#   show      mocapcut-cli project show P        (the JSON listing)
#   similar   mocapcut-cli similar P --take take-0002 --range 1000:1400 (whole library; 100:400 for short takes)
#   library   mocapcut-cli detect NEW --method library --library P (one new take, 13_31)
#   automatic mocapcut-cli detect NEW --library P, the Automatic choice computed (each curated
#             take, at most 40, held out from the others), then kept: the same again, reusing it
#   editor    the editor opening P (MOCAPCUT_OPEN_BENCHMARK=1 build/app/mocapcut P, under xvfb-run): it
#             prints when the window is usable (and the CPU time used by then), whether the first take's chart is drawn by then
#             (from the feature cache) and when its motion is in, then the time to switch to
#             other takes (chart and motion shown) and the Takes panel's filter over every take
#   export    with BENCH_EXPORT=1 and N <= 100: the editor's Export All Takes of P into a fresh
#             folder (MOCAPCUT_EXPORT_BENCHMARK), its time and peak memory, and the CLI's
#             mocapcut-cli export P (both write every clip: 0.5 GB at N = 100)
#
#   scripts/bench-library.sh [N...]        (default 10 100 1000)
set -e
cd "$(dirname "$0")/.."
ROOT="${LIBRARY_ROOT:-/work}"
CLI="${MOCAPCUT_CLI:-build/app/mocapcut-cli}"
GUI="${MOCAPCUT_GUI:-build/app/mocapcut}"
NEW="tests/data/cmu/bvh/13_31.bvh"
[ -x "$CLI" ] || { echo "bench-library.sh: build $CLI first" >&2; exit 1; }
[ $# -gt 0 ] || set -- 10 100 1000

measure() { # label, command...: prints "N  label  wall s  CPU s  peak MB"
  label="$1"; shift
  /usr/bin/time -f '%e %U %S %M' -o /tmp/bench-library.time "$@" > /tmp/bench-library.out 2>/tmp/bench-library.err || {
    echo "bench-library.sh: $label failed:" >&2; cat /tmp/bench-library.err >&2; exit 1; }
  read -r secs user sys kb < /tmp/bench-library.time
  printf '%-6s %-8s %7.2f s %7.2f s %6d MB\n' "$N" "$label" "$secs" "$(echo "$user + $sys" | bc)" "$((kb / 1024))"
}

# Wall time depends on what else the machine runs; CPU time (user + system) is the figure to compare.
printf '%-6s %-8s %9s %9s %9s\n' "N" "step" "wall" "CPU" "peak"
for N in "$@"; do
  FRAMES="${LIBRARY_FRAMES:-}"
  [ -n "$FRAMES" ] || [ "$N" -le 5000 ] || FRAMES=600-1200
  if [ -n "$FRAMES" ]; then
    DIR="$ROOT/lib-$N-$FRAMES"
    P="$DIR/library.mocapcut"
    [ -f "$P" ] || scripts/make-library.sh "$N" "$DIR" 10 "${FRAMES%-*}" "${FRAMES#*-}" >&2
  else
    DIR="$ROOT/lib-$N"
    P="$DIR/library.mocapcut"
    [ -f "$P" ] || scripts/make-library.sh "$N" "$DIR" >&2
  fi
  if [ ! -f "$DIR/.curated" ]; then
    "$CLI" project cache "$P" >&2
    "$CLI" project import-truth "$P" --gt-dir "$DIR/truth" > /dev/null
    touch "$DIR/.curated"
  fi
  "$CLI" project cache "$P" > /dev/null 2>&1 # warm the page cache
  measure open "$CLI" project cache "$P"
  measure show "$CLI" project show "$P"
  # Frames 1000-1400 of take-0002 (a short take: frames 100-400).
  RANGE=1000:1400
  [ -z "$FRAMES" ] || RANGE=100:400
  measure similar "$CLI" similar "$P" --take take-0002 --range "$RANGE" --json
  measure library "$CLI" detect "$NEW" --method library --library "$P"
  rm -f "$P-cache/automatic-choice.json"
  measure automatic "$CLI" detect "$NEW" --library "$P"
  measure kept "$CLI" detect "$NEW" --library "$P"
  if [ -x "$GUI" ] && command -v xvfb-run > /dev/null; then
    H=$(mktemp -d)
    HOME=$H XDG_CONFIG_HOME=$H/c XDG_DATA_HOME=$H/d XDG_CACHE_HOME=$H/k MOCAPCUT_OPEN_BENCHMARK=1 \
      measure editor xvfb-run -a -s "-screen 0 1600x1000x24" "$GUI" "$P"
    grep -h "usable\|shown\|chart\|switch\|filter" /tmp/bench-library.out /tmp/bench-library.err | sed "s/^/$N       editor: /" || true
    rm -rf "$H"
  fi
  if [ "${BENCH_EXPORT:-0}" = 1 ] && [ "$N" -le 100 ]; then
    OUT=$(mktemp -d)
    measure export-cli "$CLI" export "$P" --out "$OUT/cli"
    if [ -x "$GUI" ] && command -v xvfb-run > /dev/null; then
      H=$(mktemp -d)
      mkdir -p "$OUT/gui"
      HOME=$H XDG_CONFIG_HOME=$H/c XDG_DATA_HOME=$H/d XDG_CACHE_HOME=$H/k MOCAPCUT_EXPORT_BENCHMARK="$OUT/gui" \
        measure export xvfb-run -a -s "-screen 0 1600x1000x24" "$GUI" "$P"
      grep -h "export of" /tmp/bench-library.out /tmp/bench-library.err | sed "s/^/$N       editor: /" || true
      rm -rf "$H"
    fi
    rm -rf "$OUT"
  fi
done
