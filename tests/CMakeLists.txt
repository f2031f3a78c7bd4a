# SPDX-License-Identifier: GPL-3.0-or-later
# Every tests/<group>/tst_<unit>.cpp is one Qt Test executable registered with CTest.
#   core/  links mocapcut_core, runs without a display
#   cli/   the end-to-end tests of mocapcut-cli (through common/clirunner.h); like core/
#          (labelled both cli and core)
#   ui/    links mocapcut_ui, runs on the offscreen platform
#   gl/    links mocapcut_ui, needs an X server: run under xvfb-run when available
# Benchmarks (benchmarks/bench_*.cpp) are built but are not tests.
find_program(XVFB_RUN xvfb-run)

# cmake/pch/tests.h precompiled once for the tests that link the core and once for those that
# link the widgets (each test then reuses it: the same libraries give the same flags).
if(MOCAPCUT_PCH)
  add_library(mocapcut_pch_coretests OBJECT ${MOCAPCUT_PCH_DIR}/empty.cpp)
  set_target_properties(mocapcut_pch_coretests PROPERTIES AUTOMOC OFF)
  target_link_libraries(mocapcut_pch_coretests PRIVATE mocapcut_core Qt6::Test)
  mocapcut_precompile(mocapcut_pch_coretests tests.h)
  if(TARGET mocapcut_ui)
    add_library(mocapcut_pch_uitests OBJECT ${MOCAPCUT_PCH_DIR}/empty.cpp)
    set_target_properties(mocapcut_pch_uitests PROPERTIES AUTOMOC OFF)
    target_link_libraries(mocapcut_pch_uitests PRIVATE mocapcut_ui Qt6::Test)
    mocapcut_precompile(mocapcut_pch_uitests tests.h)
  endif()
endif()

function(mocapcut_add_qtest src group)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  if(group STREQUAL "core" OR group STREQUAL "cli")
    target_link_libraries(${name} PRIVATE mocapcut_core Qt6::Test)
    mocapcut_reuse_precompiled(${name} mocapcut_pch_coretests)
  else()
    target_link_libraries(${name} PRIVATE mocapcut_ui Qt6::Test)
    mocapcut_reuse_precompiled(${name} mocapcut_pch_uitests)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  target_compile_definitions(${name} PRIVATE
    MOCAPCUT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    MOCAPCUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MOCAPCUT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    MOCAPCUT_CMAKE_COMMAND="${CMAKE_COMMAND}")
  if(MOCAPCUT_SANITIZE)
    # ASan + UBSan run code ~3-10x slower: tests scale their time limits (timelimits.h).
    # MOCAPCUT_SANITIZED: a test may leave out rows that run no code its other rows do not.
    target_compile_definitions(${name} PRIVATE MOCAPCUT_TIME_FACTOR=10 MOCAPCUT_SANITIZED)
  endif()
  # Only the tests that run the CLI or the editor wait for them to build (and know their path).
  file(READ ${src} source)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${src})
  string(FIND "${source}" "MOCAPCUT_CLI_PATH" uses_cli)
  string(FIND "${source}" "clirunner.h" uses_cli_runner)
  if(uses_cli GREATER -1 OR uses_cli_runner GREATER -1)
    target_compile_definitions(${name} PRIVATE MOCAPCUT_CLI_PATH="$<TARGET_FILE:mocapcut-cli>")
    add_dependencies(${name} mocapcut-cli)
  endif()
  # The tests that run the import helper wait for it to build (and know its path).
  string(FIND "${source}" "MOCAPCUT_IMPORT_PATH" uses_import)
  if(uses_import GREATER -1)
    target_compile_definitions(${name} PRIVATE MOCAPCUT_IMPORT_PATH="$<TARGET_FILE:mocapcut-import>")
    add_dependencies(${name} mocapcut-import)
  endif()
  string(FIND "${source}" "MOCAPCUT_GUI_PATH" uses_gui)
  # Without the editor (MOCAPCUT_BUILD_UI=OFF) such a test skips its editor part.
  if(uses_gui GREATER -1 AND TARGET mocapcut)
    target_compile_definitions(${name} PRIVATE MOCAPCUT_GUI_PATH="$<TARGET_FILE:mocapcut>")
    add_dependencies(${name} mocapcut)
  endif()
  if(group STREQUAL "gl")
    if(XVFB_RUN)
      add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${name}>)
    else()
      add_test(NAME ${name} COMMAND ${name})
    endif()
  else()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  # The CLI tests also carry "core": the sanitizer step (scripts/sanitize.sh) runs label core.
  if(group STREQUAL "cli")
    set_tests_properties(${name} PROPERTIES LABELS "core;cli" TIMEOUT 600)
  else()
    set_tests_properties(${name} PROPERTIES LABELS ${group} TIMEOUT 600)
  endif()
endfunction()

foreach(group core cli ui gl)
  if(group STREQUAL "core" OR group STREQUAL "cli" OR TARGET mocapcut_ui)
    file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${group}/tst_*.cpp)
    foreach(t ${tests})
      mocapcut_add_qtest(${t} ${group})
    endforeach()
  endif()
endforeach()

# The include layering of docs/ARCHITECTURE.md as a test: an include across layers, between ui
# families out of their order, or of a file the repository does not have fails a plain ctest.
add_test(NAME check_layers COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/check-layers.sh)
set_tests_properties(check_layers PROPERTIES LABELS core TIMEOUT 60)

# The numpy reference of the library detector (tests/tools/libraryref), the oracle the
# experiments in docs/EVALUATION.md run on, against the CLI's proposals clip by clip.
# Debian's python3 with python3-numpy (scripts/setup-deps.sh installs both).
if(TARGET mocapcut-cli AND EXISTS /usr/bin/python3)
  add_test(NAME libraryref_matches_cli
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/tools/libraryref/matches_cli.py)
  set_tests_properties(libraryref_matches_cli PROPERTIES LABELS core TIMEOUT 120 SKIP_RETURN_CODE 77
                       ENVIRONMENT "MOCAPCUT_CLI=$<TARGET_FILE:mocapcut-cli>;MOCAPCUT_DATA=${PROJECT_SOURCE_DIR}/tests/data")
endif()

# lupdate's inputs (translations/CMakeLists.txt) for the tests that check the .ts files.
foreach(t tst_translations tst_languageswitch)
  if(TARGET ${t})
    target_compile_definitions(${t} PRIVATE
      MOCAPCUT_LUPDATE_PATH="$<TARGET_FILE:Qt6::lupdate>"
      MOCAPCUT_LUPDATE_LST="${MOCAPCUT_LUPDATE_LST}"
      MOCAPCUT_LUPDATE_OPTIONS="${MOCAPCUT_LUPDATE_OPTIONS_JOINED}"
      MOCAPCUT_TS_ZH="${MOCAPCUT_TS_ZH}"
      MOCAPCUT_TS_EN="${MOCAPCUT_TS_EN}")
  endif()
endforeach()

if(MOCAPCUT_BUILD_BENCHMARKS)
  find_package(benchmark)
  if(NOT benchmark_FOUND)
    message(FATAL_ERROR "The benchmarks need Google Benchmark (Debian: libbenchmark-dev, installed by "
                        "scripts/setup-deps.sh); or configure with -DMOCAPCUT_BUILD_BENCHMARKS=OFF.")
  endif()
  file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/bench_*.cpp)
  foreach(b ${benches})
    get_filename_component(name ${b} NAME_WE)
    if(name MATCHES "^bench_ui_" AND NOT TARGET mocapcut_ui)
      message(STATUS "${name}: not built without the editor (MOCAPCUT_BUILD_UI=OFF)")
      continue()
    endif()
    add_executable(${name} ${b})
    target_link_libraries(${name} PRIVATE mocapcut_core benchmark::benchmark)
    if(name MATCHES "^bench_ui_")
      target_link_libraries(${name} PRIVATE mocapcut_ui)
      mocapcut_reuse_precompiled(${name} mocapcut_ui)
    endif()
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
    target_compile_definitions(${name} PRIVATE MOCAPCUT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  endforeach()
endif()
