#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the core library, the CLI and every core test with AddressSanitizer +
# UndefinedBehaviorSanitizer (MOCAPCUT_SANITIZE=ON) in a separate build dir and
# runs the core test suite (CTest label "core"), fuzz regressions included.
# The UI is left out to keep CI time down (its widgets code has its own tests in
# the normal build). Any sanitizer report aborts the test that triggered it.
#   MOCAPCUT_ASAN_BUILD_DIR  build dir (default build-asan)
#   MOCAPCUT_JOBS            parallel jobs (default: nproc)
set -e
cd "$(dirname "$0")/.."
BUILD_DIR="${MOCAPCUT_ASAN_BUILD_DIR:-build-asan}"
JOBS="${MOCAPCUT_JOBS:-$(nproc)}"
start=$(date +%s)
# -O1 -g1: line tables are all the sanitizers' stack traces need (function, file, line), and
# from an empty cache this build takes ~7 min instead of ~9 on 2 cores (417 s vs 532 s measured),
# with the tests as fast (143 s vs 158 s).
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DMOCAPCUT_SANITIZE=ON -DMOCAPCUT_BUILD_UI=OFF -DMOCAPCUT_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$BUILD_DIR" -j "$JOBS"
built=$(date +%s)
# QTEST_FUNCTION_TIMEOUT: Qt Test aborts a test function after 5 minutes; under ASan on a
# machine busy with other work tst_crashsafety's 60 kill-while-saving rounds can take longer;
# ctest's own limit per test (600 s, tests/CMakeLists.txt) still applies.
# MOCAPCUT_CRASH_KILLS: tst_crashsafety kills 20 saving children here instead of 60; every
# child runs the same save code, which the sanitizers check from the first one on, and the
# normal build's run of the suite keeps the 60 that test the crash safety itself.
# halt_on_error: the first report fails the test; leaks are not checked (Qt keeps
# process-lifetime singletons that LeakSanitizer would report).
ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=0:strict_string_checks=1:detect_stack_use_after_return=1}" \
UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
QTEST_FUNCTION_TIMEOUT="${QTEST_FUNCTION_TIMEOUT:-1200000}" \
MOCAPCUT_CRASH_KILLS="${MOCAPCUT_CRASH_KILLS:-20}" \
  ctest --test-dir "$BUILD_DIR" -L core --output-on-failure --parallel "$JOBS"
done_=$(date +%s)
echo "sanitizer step: build $((built - start)) s, tests $((done_ - built)) s"
