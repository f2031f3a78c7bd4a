# SPDX-License-Identifier: GPL-3.0-or-later
# Precompiled headers (cmake/pch/): the Qt, Eigen and standard headers most files include are
# parsed once per target family instead of once per file. The build is compile-bound (two
# builds of ~470 files in CI) and those headers are most of each file's compile time.
# -DMOCAPCUT_PCH=OFF builds without them, which shows a source that forgot an include.
option(MOCAPCUT_PCH "Precompiled headers for the libraries, the programs and the tests" ON)
set(MOCAPCUT_PCH_DIR ${CMAKE_CURRENT_LIST_DIR}/pch)

# target precompiles cmake/pch/<header> for its own sources.
function(mocapcut_precompile target header)
  if(MOCAPCUT_PCH)
    target_precompile_headers(${target} PRIVATE ${MOCAPCUT_PCH_DIR}/${header})
  endif()
endfunction()

# target's sources use the precompiled header of from (the same compile flags and the same
# Qt modules, hence the same QT_*_LIB definitions, or GCC rejects it: -Winvalid-pch, -Werror).
# These targets (programs, tests, benchmarks) have no QObject header of their own (a test
# includes its .moc), so AUTOMOC's mocs_compilation.cpp is empty: loading the precompiled header
# into it would cost more than the file (docs/PERFORMANCE.md, "Build and CI time").
function(mocapcut_reuse_precompiled target from)
  if(MOCAPCUT_PCH)
    target_precompile_headers(${target} REUSE_FROM ${from})
    set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/${target}_autogen/mocs_compilation.cpp
      PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  endif()
endfunction()
