// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Shared by the libFuzzer targets and tests/core/tst_fuzzregression.cpp, which
// compiles the same sources into a Qt Test: the entry point's name is a macro so
// one test binary can hold all three targets.
#include <cstddef>
#include <cstdint>

#ifndef MOCAPCUT_FUZZ_ENTRY
#define MOCAPCUT_FUZZ_ENTRY LLVMFuzzerTestOneInput
#endif
