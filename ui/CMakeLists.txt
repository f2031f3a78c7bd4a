# SPDX-License-Identifier: GPL-3.0-or-later
# mocapcut_ui: views and item-model adapters over the document (no main()).
file(GLOB_RECURSE MOCAPCUT_UI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.qrc)
add_library(mocapcut_ui STATIC ${MOCAPCUT_UI_SOURCES})
target_include_directories(mocapcut_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mocapcut_ui PUBLIC mocapcut_core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts)
mocapcut_precompile(mocapcut_ui ui.h)
