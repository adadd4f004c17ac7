pvgrid_add_qtest(NAME test_core_pose SOURCES pose/TestPose.cpp LIBS pvgrid::core)
pvgrid_add_qtest(NAME test_core_pose_fusion SOURCES pose/TestGaussianFusion.cpp LIBS pvgrid::core)
pvgrid_add_qtest(NAME test_core_pose_filters SOURCES pose/TestPoseFilters.cpp LIBS pvgrid::core)
pvgrid_add_qtest(NAME test_core_registration SOURCES registration/TestScanMatcher.cpp LIBS pvgrid::core)
pvgrid_add_qtest(NAME test_core_kdtree SOURCES registration/TestPointKdTree.cpp LIBS pvgrid::core)
pvgrid_add_qtest(NAME test_core_registration_targets SOURCES registration/TestStageTargets.cpp
  LIBS pvgrid::core)
pvgrid_add_qtest(NAME test_core_sweep SOURCES sweep/TestSweepConversion.cpp LIBS pvgrid::core)
pvgrid_add_qtest(NAME test_core_sim SOURCES sim/TestSimulator.cpp LIBS pvgrid::core)
pvgrid_add_qtest(NAME test_core_io
  SOURCES io/IoTestMain.cpp io/TestAtomicFile.cpp io/TestSweepCsv.cpp io/TestDatasetManifest.cpp
          io/TestSceneJson.cpp io/TestPointCloudFile.cpp io/TestThreeDtk.cpp
          io/TestDatasetReader.cpp io/TestBrokenFiles.cpp
  LIBS pvgrid::core)
pvgrid_add_qtest(NAME test_core_analysis SOURCES analysis/AnalysisTestMain.cpp analysis/TestDenseVolume.cpp analysis/TestGradient.cpp analysis/TestPathPreview.cpp analysis/TestSlice.cpp analysis/TestSelection.cpp analysis/TestMetrics.cpp LIBS pvgrid::core)
pvgrid_add_qtest(NAME test_core_worker_pool SOURCES map/TestWorkerPool.cpp LIBS pvgrid::core)
pvgrid_add_qtest(NAME test_core_mapfile
  SOURCES map/MapTestMain.cpp map/TestMapFiles.cpp map/TestOctomapFiles.cpp LIBS pvgrid::core)
if(PVGRID_WITH_OCTOMAP)
  target_include_directories(test_core_mapfile SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(test_core_mapfile PRIVATE ${OCTOMAP_LIBRARIES})
endif()
# The voxel grid's tests check it against liboctomap cell by cell, so they need OctoMap.
if(PVGRID_WITH_OCTOMAP)
  pvgrid_add_qtest(NAME test_core_map
    SOURCES map/MapTestMain.cpp map/TestOccupancy.cpp map/TestRayCast.cpp map/TestRelaxed.cpp
            map/TestRealScans.cpp map/TestSetBlock.cpp map/TestBlock.cpp map/TestCellHistory.cpp
            map/TestCoarsen.cpp
    LIBS pvgrid::core)
  target_include_directories(test_core_map SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(test_core_map PRIVATE ${OCTOMAP_LIBRARIES})
  # The same tests with the one-ray-at-a-time DDA that CPUs without AVX2 run (the default run
  # takes the four-lane DDA where the CPU has AVX2).
  add_test(NAME test_core_map_scalar_dda COMMAND test_core_map)
  get_test_property(test_core_map ENVIRONMENT _map_env)
  get_test_property(test_core_map LABELS _map_labels)
  set_tests_properties(test_core_map_scalar_dda PROPERTIES
    ENVIRONMENT "${_map_env};PVGRID_SCALAR_DDA=1" LABELS "${_map_labels}"
    TIMEOUT ${PVGRID_TEST_TIMEOUT})
  # And with the four-lane near pass that CPUs with AVX2 but without AVX-512 run (the default
  # run takes the eight-lane one where the CPU has AVX-512).
  add_test(NAME test_core_map_avx2_dda COMMAND test_core_map)
  set_tests_properties(test_core_map_avx2_dda PROPERTIES
    ENVIRONMENT "${_map_env};PVGRID_DDA_AVX2=1" LABELS "${_map_labels}"
    TIMEOUT ${PVGRID_TEST_TIMEOUT})
endif()
# The registration session (sample data and the 3DTK scans) and its benchmark (not a test).
pvgrid_add_qtest(NAME test_core_session SOURCES registration/TestRegistrationSession.cpp registration/TestSessionRealScans.cpp registration/SessionTestMain.cpp LIBS pvgrid::core)
add_executable(bench_registration registration/BenchRegistration.cpp)
target_link_libraries(bench_registration PRIVATE pvgrid::core pvgrid_warnings)
if(PVGRID_WITH_OCTOMAP)
  target_include_directories(bench_registration SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(bench_registration PRIVATE ${OCTOMAP_LIBRARIES})
endif()
