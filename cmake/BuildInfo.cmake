# SPDX-License-Identifier: GPL-3.0-or-later
# Script mode (cmake -P): writes the build identification source OUT from the
# template IN, with the current git commit. Run on every build by the
# mocapcut_buildinfo target; configure_file only touches OUT when its content
# changes, so an unchanged commit rebuilds nothing.
#   -DSRC=<source dir> -DIN=<template> -DOUT=<generated file> -DBUILD_TYPE=<type> -DCOMPILER=<id version>
set(MOCAPCUT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${SRC}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SRC}" rev-parse --short=10 HEAD
    OUTPUT_VARIABLE _commit OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc ERROR_QUIET)
  if(_rc EQUAL 0 AND _commit)
    set(MOCAPCUT_COMMIT "${_commit}")
    execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SRC}" status --porcelain --untracked-files=no
      OUTPUT_VARIABLE _dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(_dirty)
      string(APPEND MOCAPCUT_COMMIT "-modified")
    endif()
  endif()
endif()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE "unspecified")
endif()
set(MOCAPCUT_BUILD_TYPE "${BUILD_TYPE}")
set(MOCAPCUT_COMPILER "${COMPILER}")
configure_file("${IN}" "${OUT}" @ONLY)
