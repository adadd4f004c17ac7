include(PvgridTesting)

get_filename_component(_shared "${PROJECT_SOURCE_DIR}/../shared/realdata" ABSOLUTE)
set(PVGRID_REALDATA_DIR "${_shared}" CACHE PATH "The shared real recorded data (../shared/realdata)")

add_library(pvgrid_test_support STATIC support/TestData.cpp)
target_include_directories(pvgrid_test_support PUBLIC support)
target_compile_definitions(pvgrid_test_support PRIVATE
  PVGRID_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PVGRID_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}"
  PVGRID_TEST_REALDATA_DIR="${PVGRID_REALDATA_DIR}")
target_link_libraries(pvgrid_test_support PRIVATE pvgrid_warnings)

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)
