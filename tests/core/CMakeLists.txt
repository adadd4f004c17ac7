pvgrid_add_qtest(NAME test_core_pose SOURCES pose/TestPose.cpp LIBS pvgrid::core)
pvgrid_add_qtest(NAME test_core_sweep SOURCES sweep/TestSweepConversion.cpp LIBS pvgrid::core)
