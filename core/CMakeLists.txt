# SPDX-License-Identifier: GPL-3.0-or-later
# mocapcut_core: everything that is not a widget. Sources are picked up per
# folder so each concern (io, model, analysis, retrieval, document, commands, project, library)
# stays in its own files.
file(GLOB_RECURSE MOCAPCUT_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(mocapcut_core STATIC ${MOCAPCUT_CORE_SOURCES})
target_include_directories(mocapcut_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
# Assimp through pkg-config: the CMake package of Debian's libassimp-dev 5.2 names targets
# (draco::draco) it does not define.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp>=5.2)
target_link_libraries(mocapcut_core PUBLIC Qt6::Core Qt6::Gui Qt6::Concurrent Eigen3::Eigen PRIVATE OpenSSL::Crypto PkgConfig::ASSIMP)
# Every QString in core is built from an explicit encoding (QStringLiteral, QLatin1String,
# fromUtf8): a bare char literal does not convert silently.
target_compile_definitions(mocapcut_core PRIVATE QT_NO_CAST_FROM_ASCII)
target_compile_definitions(mocapcut_core PUBLIC
  MOCAPCUT_VERSION="${PROJECT_VERSION}")
mocapcut_precompile(mocapcut_core core.h)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/mocapcut_version.h @ONLY)

# Build identification (commit, build type, compiler) for About and --version,
# regenerated on every build but rewritten only when the commit changes.
set(MOCAPCUT_BUILDINFO_CPP ${CMAKE_CURRENT_BINARY_DIR}/buildinfo.cpp)
add_custom_target(mocapcut_buildinfo
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}
          -DIN=${CMAKE_CURRENT_SOURCE_DIR}/buildinfo.cpp.in -DOUT=${MOCAPCUT_BUILDINFO_CPP}
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -P ${PROJECT_SOURCE_DIR}/cmake/BuildInfo.cmake
  BYPRODUCTS ${MOCAPCUT_BUILDINFO_CPP}
  COMMENT "Build identification"
  VERBATIM)
target_sources(mocapcut_core PRIVATE ${MOCAPCUT_BUILDINFO_CPP})
add_dependencies(mocapcut_core mocapcut_buildinfo)
