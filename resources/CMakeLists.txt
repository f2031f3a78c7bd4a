# SPDX-License-Identifier: GPL-3.0-or-later
# Desktop integration and the bundled sample take.
install(FILES desktop/io.github.mocapcut.MocapCut.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES desktop/io.github.mocapcut.MocapCut.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES desktop/io.github.mocapcut.MocapCut.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES samples/13_29.bvh samples/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/mocapcut/samples)
