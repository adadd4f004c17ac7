include(PvgridTesting)
include(PvgridGolden)

get_filename_component(_shared "${PROJECT_SOURCE_DIR}/../shared/realdata" ABSOLUTE)
set(PVGRID_REALDATA_DIR "${_shared}" CACHE PATH "The shared real recorded data (../shared/realdata)")

add_library(pvgrid_test_support STATIC support/TestData.cpp)
target_include_directories(pvgrid_test_support PUBLIC support)
target_compile_definitions(pvgrid_test_support PRIVATE
  PVGRID_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PVGRID_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}"
  PVGRID_TEST_REALDATA_DIR="${PVGRID_REALDATA_DIR}")
target_link_libraries(pvgrid_test_support PRIVATE pvgrid_warnings)

# Compares a rendered PNG with its baseline (golden-image tests, cmake/PvgridGolden.cmake).
add_executable(pvgrid_image_compare support/ImageCompare.cpp)
target_link_libraries(pvgrid_image_compare PRIVATE pvgrid::scene pvgrid_warnings)

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(packaging)

# Repository-wide checks: every C++ file formatted with .clang-format, and no layer including
# headers of a layer above it.
add_test(NAME check_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
add_test(NAME check_layers COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-layers.sh)
