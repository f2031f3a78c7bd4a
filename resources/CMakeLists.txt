# SPDX-License-Identifier: GPL-3.0-or-later
# Desktop integration and the bundled sample take.
install(FILES desktop/io.github.mocapcut.MocapCut.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES desktop/io.github.mocapcut.MocapCut.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES desktop/io.github.mocapcut.MocapCut.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES samples/13_29.bvh samples/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/mocapcut/samples)

# The user guide (Help > User Guide) with its screenshots and the documents it links to, in
# share/doc/mocapcut; copied to the same place in the build tree, so the editor run from the
# build finds it as the installed one does (beside its folder: ../share/doc/mocapcut).
set(MOCAPCUT_GUIDE_DOCS USER-GUIDE.md USER-GUIDE.zh_CN.md FORMATS.md EVALUATION.md)
file(GLOB MOCAPCUT_GUIDE_IMAGES CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/docs ${PROJECT_SOURCE_DIR}/docs/*.png)
foreach(doc IN LISTS MOCAPCUT_GUIDE_DOCS MOCAPCUT_GUIDE_IMAGES)
  configure_file(${PROJECT_SOURCE_DIR}/docs/${doc} ${PROJECT_BINARY_DIR}/share/doc/mocapcut/${doc} COPYONLY)
  install(FILES ${PROJECT_SOURCE_DIR}/docs/${doc} DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/mocapcut)
endforeach()
