# pvgrid_core: sweeps, sensor model, readers/writers, the voxel grid, pose filters, registration,
# analysis, simulator. Eigen and PCL only: no Qt, no VTK.
add_library(pvgrid_core
  src/Error.cpp
  src/dataset/Dataset.cpp
  src/io/AtomicFile.cpp
  src/io/DatasetManifestReader.cpp
  src/io/DatasetManifestWriter.cpp
  src/io/DatasetReader.cpp
  src/io/FileBytes.cpp
  src/io/JsonSupport.cpp
  src/io/NumberText.cpp
  src/io/PointCloudFile.cpp
  src/io/PointCloudHeaders.cpp
  src/io/SceneJson.cpp
  src/io/SensorJson.cpp
  src/io/SweepCsvReader.cpp
  src/io/SweepCsvWriter.cpp
  src/io/TextLines.cpp
  src/io/ThreeDtk.cpp
  src/io/XyzText.cpp
  src/pose/Pose.cpp
  src/pose/BayesRuleFilter.cpp
  src/pose/GaussianFusion.cpp
  src/pose/MatchingFilter.cpp
  src/pose/OdometryFilter.cpp
  src/pose/OdometryModel.cpp
  src/pose/PoseFilter.cpp
  src/pose/PoseTangent.cpp
  src/pose/PoseWithCovariance.cpp
  src/pose/RecursiveBayesFilter.cpp
  src/registration/ScanMatcher.cpp
  src/registration/ScanMatcherAlign.cpp
  src/registration/ScanMatcherCloud.cpp
  src/registration/ScanMatcherSolve.cpp
  src/registration/PointKdTree.cpp
  src/registration/ScanMatcherCovariance.cpp
  src/registration/MapHistory.cpp
  src/registration/RegistrationOptions.cpp
  src/registration/RegistrationSession.cpp
  src/registration/SessionAccuracy.cpp
  src/registration/SessionFilter.cpp
  src/registration/SessionMatching.cpp
  src/registration/SessionTarget.cpp
  src/registration/StageTargets.cpp
  src/sweep/Cloud.cpp
  src/sweep/SensorModel.cpp
  src/sweep/Sweep.cpp
  src/sweep/SweepConversion.cpp
  src/map/BatchTrace.cpp
  src/map/LaneFeeder.cpp
  src/map/NearTrace.cpp
  src/map/NearStart.cpp
  src/map/Block.cpp
  src/map/CellHistory.cpp
  src/map/Coarsen.cpp
  src/map/CrispIntegrator.cpp
  src/map/MapFiles.cpp
  src/map/OccupancyOptions.cpp
  src/map/PvgFileFormat.cpp
  src/map/PvgFileReader.cpp
  src/map/PvgFileWriter.cpp
  src/map/RayCast.cpp
  src/map/RelaxedIntegrator.cpp
  src/map/VoxelGrid.cpp
  src/map/WorkerPool.cpp
  src/map/ZeroedPages.cpp
  src/analysis/Ceiling.cpp
  src/analysis/DenseVolume.cpp
  src/analysis/Gradient.cpp
  src/analysis/GradientArrows.cpp
  src/analysis/Histogram.cpp
  src/analysis/Metrics.cpp
  src/analysis/PathPreview.cpp
  src/analysis/Sampling.cpp
  src/analysis/Slice.cpp
  src/analysis/Streamline.cpp
  src/analysis/SurfaceVoxels.cpp
  src/analysis/Threshold.cpp
  src/sim/Random.cpp
  src/sim/SceneRayCaster.cpp
  src/sim/SimulatedSweep.cpp
  src/sim/Simulator.cpp
)
add_library(pvgrid::core ALIAS pvgrid_core)
target_include_directories(pvgrid_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(pvgrid_core PUBLIC cxx_std_17)
target_compile_definitions(pvgrid_core PRIVATE PVGRID_VERSION_STRING="${PROJECT_VERSION}")
# The ray casting reproduces OctoMap's float and double arithmetic bit for bit: no fused
# multiply-add may replace a multiplication and an addition, whatever -march a build adds.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(pvgrid_core PRIVATE -ffp-contract=off)
endif()
target_link_libraries(pvgrid_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE pvgrid_warnings nlohmann_json::nlohmann_json)
# PCL stays private and is compiled only in the few files that need it.
target_link_libraries(pvgrid_core PRIVATE pvgrid::pcl)
if(PVGRID_WITH_OCTOMAP)
  target_compile_definitions(pvgrid_core PUBLIC PVGRID_HAVE_OCTOMAP=1)
  target_include_directories(pvgrid_core SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(pvgrid_core PRIVATE ${OCTOMAP_LIBRARIES})
  target_sources(pvgrid_core PRIVATE src/map/OctomapFile.cpp src/map/OctomapScan.cpp)
else()
  target_sources(pvgrid_core PRIVATE src/map/OctomapFileUnavailable.cpp)
endif()
# Install rules and the exported CMake package (pvgrid::core): cmake/PvgridInstall.cmake.
