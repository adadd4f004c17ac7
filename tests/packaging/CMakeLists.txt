# Packaging tests (label `packaging`, docs/packaging.md): the installed CMake package, the
# resources the .deb installs, and the .deb itself.

# find_package(pvgrid) from a temporary install prefix. The consumer integrates two sweeps of
# three beams in crisp mode: the end-point cell is hit twice, p = 1 / (1 + (3/7)^2) = 49/58;
# the cell halfway is crossed twice, p = 1 / (1 + (3/2)^2) = 4/13.
add_test(NAME packaging_find_package
         COMMAND ${CMAKE_COMMAND}
                 "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
                 "-DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer"
                 "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/find_package"
                 "-DGENERATOR=${CMAKE_GENERATOR}"
                 "-DCXX=${CMAKE_CXX_COMPILER}"
                 "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
                 "-DEXPECTED=pvgrid ${PROJECT_VERSION}: hit 0.844828 crossed 0.307692"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/FindPackageTest.cmake")
set_tests_properties(packaging_find_package PROPERTIES LABELS packaging TIMEOUT 300)

set(_app_id io.github.pvgrid.Workbench)  # as in cmake/PvgridPackaging.cmake

# The committed PNG icons are what scripts/make-icons.py makes of the SVG.
find_program(PVGRID_PYTHON3 python3)
if(PVGRID_PYTHON3)
  add_test(NAME packaging_icons COMMAND ${PVGRID_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/make-icons.py --check)
  set_tests_properties(packaging_icons PROPERTIES LABELS packaging TIMEOUT 120)
endif()

# The desktop entry and the AppStream metainfo validate.
find_program(PVGRID_APPSTREAMCLI appstreamcli)
if(PVGRID_APPSTREAMCLI)
  add_test(NAME packaging_metainfo
           COMMAND ${PVGRID_APPSTREAMCLI} validate --no-net
                   ${PROJECT_SOURCE_DIR}/resources/${_app_id}.metainfo.xml)
  set_tests_properties(packaging_metainfo PROPERTIES LABELS packaging TIMEOUT 120)
endif()
find_program(PVGRID_DESKTOP_FILE_VALIDATE desktop-file-validate)
if(PVGRID_DESKTOP_FILE_VALIDATE)
  add_test(NAME packaging_desktop_entry
           COMMAND ${PVGRID_DESKTOP_FILE_VALIDATE} ${PROJECT_SOURCE_DIR}/resources/${_app_id}.desktop)
  set_tests_properties(packaging_desktop_entry PROPERTIES LABELS packaging TIMEOUT 60)
endif()

# The .deb holds both programs, the desktop entry, the icons and the metainfo (needs the
# programs built, as after a full build).
find_program(PVGRID_DPKG_DEB dpkg-deb)
if(PVGRID_BUILD_GUI AND PVGRID_DPKG_DEB)
  add_test(NAME packaging_deb
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/package.sh --no-build ${PROJECT_BINARY_DIR})
  set_tests_properties(packaging_deb PROPERTIES LABELS packaging TIMEOUT 600)
endif()
