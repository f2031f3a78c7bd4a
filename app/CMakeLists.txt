# SPDX-License-Identifier: GPL-3.0-or-later
# mocapcut-import: the helper process that lets Assimp read FBX/glTF/Collada files, so a file
# that crashes or hangs Assimp does not take the editor or a CLI batch with it.
add_executable(mocapcut-import ${CMAKE_CURRENT_SOURCE_DIR}/import/main.cpp)
target_link_libraries(mocapcut-import PRIVATE mocapcut_core)
install(TARGETS mocapcut-import RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# mocapcut-cli: one file per subcommand under cli/, dispatched from cli/main.cpp.
file(GLOB MOCAPCUT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.h)
add_executable(mocapcut-cli ${MOCAPCUT_CLI_SOURCES})
target_link_libraries(mocapcut-cli PRIVATE mocapcut_core)
add_dependencies(mocapcut-cli mocapcut-import)
install(TARGETS mocapcut-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# mocapcut: the editor.
file(GLOB MOCAPCUT_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.h)
if(MOCAPCUT_BUILD_UI)
  add_executable(mocapcut ${MOCAPCUT_GUI_SOURCES})
  target_link_libraries(mocapcut PRIVATE mocapcut_ui)
  mocapcut_reuse_precompiled(mocapcut mocapcut_ui)
  add_dependencies(mocapcut mocapcut-import)
  install(TARGETS mocapcut RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
