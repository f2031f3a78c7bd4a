#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds one libFuzzer target (tests/fuzz, clang++ with ASan+UBSan, in build-fuzz/) and runs
# it niced for a while on its seed corpus; new inputs go to build-fuzz/corpus/TARGET, findings
# to build-fuzz/artifacts/TARGET/ (see tests/fuzz/README.md for what a finding becomes).
#
#   scripts/fuzz.sh TARGET [SECONDS]     TARGET: bvh asfamc project assimp featurecache (default 300 s)
set -e
cd "$(dirname "$0")/.."
TARGET="$1"
SECONDS_TO_RUN="${2:-300}"
case "$TARGET" in
  bvh) SEEDS="tests/fuzz/corpus/bvh tests/data/broken" ;;
  asfamc) SEEDS="tests/fuzz/corpus/asfamc" ;;
  project) SEEDS="tests/fuzz/corpus/project tests/data/projects" ;;
  assimp) SEEDS="tests/fuzz/corpus/assimp" ;;
  featurecache) SEEDS="tests/fuzz/corpus/featurecache" ;;
  *) echo "usage: fuzz.sh bvh|asfamc|project|assimp|featurecache [SECONDS]" >&2; exit 1 ;;
esac
case "$SECONDS_TO_RUN" in ''|*[!0-9]*) echo "fuzz.sh: SECONDS must be a whole number, not '$SECONDS_TO_RUN'" >&2; exit 1 ;; esac
CXX="${FUZZ_CXX:-clang++-14}"
command -v "$CXX" > /dev/null || CXX=clang++
command -v "$CXX" > /dev/null || { echo "fuzz.sh: needs clang++ (libFuzzer); set FUZZ_CXX" >&2; exit 1; }
BUILD="${FUZZ_BUILD_DIR:-build-fuzz}"
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$CXX" -DMOCAPCUT_FUZZ=ON \
        -DMOCAPCUT_BUILD_UI=OFF -DMOCAPCUT_BUILD_BENCHMARKS=OFF
fi
# Two jobs at most: the machine is shared.
nice cmake --build "$BUILD" --target "fuzz_$TARGET" -j2
mkdir -p "$BUILD/corpus/$TARGET" "$BUILD/artifacts/$TARGET"
EXTRA=""
if [ "$TARGET" = assimp ]; then
  # Assimp (not instrumented) aborts, crashes and leaks on some inputs by itself: in fork mode a
  # child that dies only leaves its input in the artifacts and the run goes on; leaks whose
  # allocation passes through libassimp are suppressed. tests/fuzz/triage.py then sorts the
  # artifacts into Assimp's faults (kept as a corpus for tst_fuzzregression) and ours.
  EXTRA="-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1"
  export LSAN_OPTIONS="suppressions=$(pwd)/tests/fuzz/assimp.supp:print_suppressions=0"
fi
STATUS=0
# shellcheck disable=SC2086
nice "$BUILD/tests/fuzz/fuzz_$TARGET" "$BUILD/corpus/$TARGET" $SEEDS \
  -max_len=16384 -rss_limit_mb=2048 -malloc_limit_mb=512 -timeout=10 -max_total_time="$SECONDS_TO_RUN" \
  -print_final_stats=1 -artifact_prefix="$BUILD/artifacts/$TARGET/" $EXTRA || STATUS=$?
# In fork mode the fuzzer exits 1 when any child found something: the triage says whose it was.
if [ "$TARGET" = assimp ] && [ -n "$(ls "$BUILD/artifacts/$TARGET")" ]; then
  python3 tests/fuzz/triage.py "$BUILD/tests/fuzz/fuzz_$TARGET" "$BUILD/artifacts/$TARGET" --keep-assimp "$BUILD/assimp-crashes"
  exit $?
fi
exit $STATUS
