# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.21)
project(MocapCut VERSION 0.1.0 DESCRIPTION "Interactive segmentation of motion-capture takes" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MOCAPCUT_WERROR "Treat warnings as errors" OFF)
option(MOCAPCUT_BUILD_UI "Build the Qt Widgets editor" ON)
option(MOCAPCUT_BUILD_TESTS "Build the tests" ON)
option(MOCAPCUT_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
option(MOCAPCUT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(cmake/Precompiled.cmake)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND MOCAPCUT_PCH)
  # ccache caches a compile that uses a precompiled header only with this sloppiness: it cannot
  # see the #defines and time macros inside the header (no source of ours uses __DATE__ or
  # __TIME__). Given here rather than by the build scripts, so that every build of the tree gets it.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros ${CCACHE_PROGRAM})
elseif(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# LLVM's linker when it is there (scripts/setup-deps.sh installs it): it links a test
# executable (65 MB with debug info, static core and UI libraries) about four times faster
# than GNU ld, and the build links over a hundred of them.
include(CheckLinkerFlag)
check_linker_flag(CXX "-fuse-ld=lld" MOCAPCUT_HAVE_LLD)
if(MOCAPCUT_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()
if(MOCAPCUT_WERROR)
  add_compile_options(-Werror)
endif()
if(MOCAPCUT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
option(MOCAPCUT_FUZZ "Build the libFuzzer targets in tests/fuzz (clang++; instruments everything)" OFF)
if(MOCAPCUT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Concurrent Test LinguistTools)
if(MOCAPCUT_BUILD_UI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets Charts)
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# SHA-256 of source takes (libcrypto uses the CPU's SHA extensions).
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)

include(GNUInstallDirs)

add_subdirectory(core)
if(MOCAPCUT_BUILD_UI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(translations)

if(MOCAPCUT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MOCAPCUT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

add_subdirectory(resources)

# Debian package: `cpack -G DEB` in the build directory (see docs/INSTALL.md).
set(CPACK_PACKAGE_NAME "mocapcut")
set(CPACK_PACKAGE_VENDOR "MocapCut")
set(CPACK_PACKAGE_CONTACT "MocapCut maintainers <maintainers@mocapcut.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Interactive segmentation editor for motion-capture takes")
set(CPACK_PACKAGE_INSTALL_DIRECTORY "mocapcut")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Debug info stays in the build tree: it is most of the binaries' size.
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, qt6-translations-l10n, libqt6svg6, libassimp5")  # shared libraries (libcrypto, Qt, Assimp) via SHLIBDEPS
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-noto-cjk | fonts-wqy-microhei")
include(CPack)
