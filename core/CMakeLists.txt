# pvgrid_core: sweeps, sensor model, readers/writers, the voxel grid, pose filters, registration,
# analysis, simulator. Eigen and PCL only: no Qt, no VTK.
add_library(pvgrid_core
  src/Error.cpp
  src/dataset/Dataset.cpp
  src/pose/Pose.cpp
  src/sweep/Cloud.cpp
  src/sweep/SensorModel.cpp
  src/sweep/Sweep.cpp
  src/sweep/SweepConversion.cpp
)
add_library(pvgrid::core ALIAS pvgrid_core)
target_include_directories(pvgrid_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(pvgrid_core PUBLIC cxx_std_17)
target_compile_definitions(pvgrid_core PRIVATE PVGRID_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(pvgrid_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE pvgrid_warnings nlohmann_json::nlohmann_json)
# PCL stays private and is compiled only in the few files that need it.
target_link_libraries(pvgrid_core PRIVATE pvgrid::pcl)
if(PVGRID_WITH_OCTOMAP)
  target_compile_definitions(pvgrid_core PUBLIC PVGRID_HAVE_OCTOMAP=1)
  target_include_directories(pvgrid_core SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(pvgrid_core PRIVATE ${OCTOMAP_LIBRARIES})
endif()
