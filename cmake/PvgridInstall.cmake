# Install rules of the CMake package `pvgrid`: find_package(pvgrid) gives pvgrid::core.
#
# Components (docs/packaging.md):
#   runtime      the programs, the desktop entry, icons, AppStream metainfo, docs (apps' own
#                install rules and cmake/PvgridPackaging.cmake)
#   development  headers (include/pvgrid), libpvgrid_core.a and the package files below
#
# pvgrid_core is a static library that links PCL (through our INTERFACE target pvgrid::pcl),
# OctoMap, nlohmann_json and pvgrid_warnings privately. A static library's private link items
# still reach its consumers' link lines (as $<LINK_ONLY:...>), so the two INTERFACE targets are
# exported beside it (as pvgrid::pcl and pvgrid::warnings, link-only: their include directories
# and compile options never reach a consumer), and pvgridConfig.cmake finds the packages whose
# imported targets they name (packaging/pvgridConfig.cmake.in).
include(CMakePackageConfigHelpers)

set(PVGRID_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/pvgrid"
    CACHE STRING "Where pvgridConfig.cmake is installed, relative to the prefix")
mark_as_advanced(PVGRID_INSTALL_CMAKEDIR)

set_target_properties(pvgrid_core PROPERTIES EXPORT_NAME core)
set_target_properties(pvgrid_pcl PROPERTIES EXPORT_NAME pcl)
set_target_properties(pvgrid_warnings PROPERTIES EXPORT_NAME warnings)

install(TARGETS pvgrid_core pvgrid_pcl pvgrid_warnings EXPORT pvgridTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/core/include/pvgrid"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development
  FILES_MATCHING PATTERN "*.h")
install(EXPORT pvgridTargets NAMESPACE pvgrid:: DESTINATION ${PVGRID_INSTALL_CMAKEDIR}
  COMPONENT development)

configure_package_config_file("${PROJECT_SOURCE_DIR}/packaging/pvgridConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/packaging/pvgridConfig.cmake"
  INSTALL_DESTINATION ${PVGRID_INSTALL_CMAKEDIR})
# 0.x releases: a minor version may change the API, so only the same major.minor is compatible.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/packaging/pvgridConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/packaging/pvgridConfig.cmake"
              "${PROJECT_BINARY_DIR}/packaging/pvgridConfigVersion.cmake"
  DESTINATION ${PVGRID_INSTALL_CMAKEDIR} COMPONENT development)
