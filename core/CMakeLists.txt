# mocapcut_core: everything that is not a widget. Sources are picked up per
# folder so each concern (io, model, analysis, document, commands) stays in its own files.
file(GLOB_RECURSE MOCAPCUT_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(mocapcut_core STATIC ${MOCAPCUT_CORE_SOURCES})
target_include_directories(mocapcut_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(mocapcut_core PUBLIC Qt6::Core Qt6::Gui Qt6::Concurrent Eigen3::Eigen)
target_compile_definitions(mocapcut_core PUBLIC
  MOCAPCUT_VERSION="${PROJECT_VERSION}")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/mocapcut_version.h @ONLY)
