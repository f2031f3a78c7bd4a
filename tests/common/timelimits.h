// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Time limits of tests that assert speed ("rejected quickly", "cancels promptly").
// Instrumented builds (MOCAPCUT_SANITIZE: ASan + UBSan) run several times slower, so
// there the limits are multiplied rather than the checks dropped: a hang still fails.

namespace mocapcut::testing {

#ifdef MOCAPCUT_TIME_FACTOR
constexpr int kTimeFactor = MOCAPCUT_TIME_FACTOR;
#else
constexpr int kTimeFactor = 1;
#endif

/** ms scaled for this build. */
constexpr long long timeLimitMs(long long ms) { return ms * kTimeFactor; }

} // namespace mocapcut::testing
