# The Debian packages (CPack, DEB generator) and the files they install beside the programs.
#
#   cpack -G DEB            from a build directory whose programs are built, or
#   scripts/package.sh      configure, build, package and check (docs/packaging.md)
#
# Two packages: `pvgrid` (component runtime: pvgrid, pvgrid-workbench, the desktop entry, the
# icons, the AppStream metainfo, the docs) and `pvgrid-dev` (component development: headers,
# libpvgrid_core.a and the CMake package, cmake/PvgridInstall.cmake). dpkg-shlibdeps computes
# the runtime package's dependencies from the programs' shared libraries.
set(PVGRID_APP_ID "io.github.pvgrid.Workbench")

if(PVGRID_BUILD_GUI)
  install(FILES "${PROJECT_SOURCE_DIR}/resources/${PVGRID_APP_ID}.desktop"
    DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT runtime)
  install(FILES "${PROJECT_SOURCE_DIR}/resources/${PVGRID_APP_ID}.metainfo.xml"
    DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT runtime)
  # resources/icons/hicolor mirrors the installed theme folders (scripts/make-icons.py).
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/resources/icons/hicolor"
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons COMPONENT runtime
    FILES_MATCHING PATTERN "*.png" PATTERN "*.svg")
endif()

# share/doc/pvgrid: README.md with docs/ beside it, so that its relative links still work.
install(FILES "${PROJECT_SOURCE_DIR}/README.md" DESTINATION ${CMAKE_INSTALL_DOCDIR}
  COMPONENT runtime)
foreach(_license LICENSE LICENSE.md LICENSE.txt COPYING)
  if(EXISTS "${PROJECT_SOURCE_DIR}/${_license}")
    install(FILES "${PROJECT_SOURCE_DIR}/${_license}" DESTINATION ${CMAKE_INSTALL_DOCDIR}
      COMPONENT runtime)
  endif()
endforeach()
install(DIRECTORY "${PROJECT_SOURCE_DIR}/docs/" DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
  COMPONENT runtime)

set(CPACK_PACKAGE_NAME pvgrid)
set(CPACK_PACKAGE_VENDOR "pvgrid")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "pvgrid maintainers <maintainers@pvgrid.invalid>")
set(CPACK_GENERATOR DEB)
set(CPACK_SOURCE_GENERATOR "")
set(CPACK_PACKAGE_DIRECTORY "${PROJECT_BINARY_DIR}/packages")
set(CPACK_STRIP_FILES ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_COMPONENT_RUNTIME_DISPLAY_NAME "pvgrid programs")
# Debian's synopsis line is CPACK_PACKAGE_DESCRIPTION_SUMMARY for both packages; these are the
# extended descriptions.
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "pvgrid-workbench steps through the registration of laser sweeps into a\nprobabilistic voxel grid and thresholds and slices the probability volume;\npvgrid, the command line, builds, evaluates, exports and renders the same\nmaps without a display.")
set(CPACK_COMPONENT_DEVELOPMENT_DISPLAY_NAME "pvgrid development files")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION
    "Development files: the headers, the static library libpvgrid_core.a and the\nCMake package; find_package(pvgrid) gives the imported target pvgrid::core.")

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME pvgrid)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME pvgrid-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
# What a consumer of find_package(pvgrid) needs (packaging/pvgridConfig.cmake.in).
set(_dev_depends "libeigen3-dev (>= 3.3)" "nlohmann-json3-dev (>= 3)" "libpcl-dev (>= 1.10)")
if(PVGRID_WITH_OCTOMAP)
  list(APPEND _dev_depends "liboctomap-dev")
endif()
string(JOIN ", " CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS ${_dev_depends})
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)

include(CPack)
