# SPDX-License-Identifier: GPL-3.0-or-later
# Translations.
#
# lupdate scans every source of core/, ui/ and app/ (globbed, so a new file is never missed)
# into mocapcut_zh_CN.ts (all strings) and mocapcut_en.ts (plural forms only: English needs
# the .qm just for "%n frame(s)" -> "1 frame" / "2 frames"). Run `cmake --build <dir> --target
# update_translations` after adding strings, then translate the new entries (see README.md).
#
# lrelease runs at build time; the .qm files are embedded into mocapcut_core under :/i18n,
# so the CLI and the editor both find them without any installed data files.
set(MOCAPCUT_TS_ZH ${CMAKE_CURRENT_SOURCE_DIR}/mocapcut_zh_CN.ts)
set(MOCAPCUT_TS_EN ${CMAKE_CURRENT_SOURCE_DIR}/mocapcut_en.ts)

file(GLOB_RECURSE MOCAPCUT_I18N_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/core/*.h
  ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.h ${PROJECT_SOURCE_DIR}/ui/*.ui
  ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/app/*.h)
list(SORT MOCAPCUT_I18N_SOURCES)
set(MOCAPCUT_I18N_INCLUDES ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/ui)

# No source locations in the .ts: line numbers would make every commit of a source file churn
# the translations. -no-obsolete drops strings that left the sources instead of keeping them
# as "vanished" clutter.
set(MOCAPCUT_LUPDATE_OPTIONS -locations none -no-obsolete -silent)

qt_add_lupdate(mocapcut_core
  TS_FILES ${MOCAPCUT_TS_ZH}
  SOURCES ${MOCAPCUT_I18N_SOURCES}
  INCLUDE_DIRECTORIES ${MOCAPCUT_I18N_INCLUDES}
  OPTIONS ${MOCAPCUT_LUPDATE_OPTIONS})
# A second lupdate target name for the English plural-only catalogue (the function only uses
# the name for the custom target because SOURCES and INCLUDE_DIRECTORIES are explicit).
qt_add_lupdate(mocapcut_en
  TS_FILES ${MOCAPCUT_TS_EN}
  SOURCES ${MOCAPCUT_I18N_SOURCES}
  INCLUDE_DIRECTORIES ${MOCAPCUT_I18N_INCLUDES}
  OPTIONS ${MOCAPCUT_LUPDATE_OPTIONS} -pluralonly)

qt_add_lrelease(mocapcut_core
  TS_FILES ${MOCAPCUT_TS_EN} ${MOCAPCUT_TS_ZH}
  OPTIONS -silent
  QM_FILES_OUTPUT_VARIABLE MOCAPCUT_QM_FILES)
qt_add_resources(mocapcut_core mocapcut_translations
  PREFIX /i18n
  BASE ${CMAKE_CURRENT_BINARY_DIR}
  FILES ${MOCAPCUT_QM_FILES})

# The same source list and options for tests/core/tst_translations, which checks that the
# committed .ts files are up to date (lupdate into a temporary copy changes no source string).
set(lst "")
foreach(inc ${MOCAPCUT_I18N_INCLUDES})
  string(APPEND lst "-I${inc}\n")
endforeach()
foreach(src ${MOCAPCUT_I18N_SOURCES})
  string(APPEND lst "${src}\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/lupdate_sources.lst CONTENT "${lst}")
list(JOIN MOCAPCUT_LUPDATE_OPTIONS "|" opts)

set(MOCAPCUT_LUPDATE_LST ${CMAKE_CURRENT_BINARY_DIR}/lupdate_sources.lst PARENT_SCOPE)
set(MOCAPCUT_LUPDATE_OPTIONS_JOINED "${opts}" PARENT_SCOPE)
set(MOCAPCUT_TS_ZH ${MOCAPCUT_TS_ZH} PARENT_SCOPE)
set(MOCAPCUT_TS_EN ${MOCAPCUT_TS_EN} PARENT_SCOPE)
