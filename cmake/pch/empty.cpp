// SPDX-License-Identifier: GPL-3.0-or-later
// The one source of the targets that only precompile tests.h for the tests (tests/CMakeLists.txt).
