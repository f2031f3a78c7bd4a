# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets (configure with -DMOCAPCUT_FUZZ=ON and clang++, see README.md).
# The top-level CMakeLists instruments every target with
# -fsanitize=fuzzer-no-link,address,undefined when MOCAPCUT_FUZZ is on; only these
# executables link the libFuzzer main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MOCAPCUT_FUZZ=ON needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
foreach(target bvh asfamc project assimp featurecache)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE mocapcut_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_all DEPENDS fuzz_bvh fuzz_asfamc fuzz_project fuzz_assimp fuzz_featurecache)
