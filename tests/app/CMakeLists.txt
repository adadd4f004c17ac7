
pvgrid_add_qtest(NAME test_app_simulate SOURCES TestSimulateCommand.cpp)
target_compile_definitions(test_app_simulate PRIVATE PVGRID_CLI_EXECUTABLE="$<TARGET_FILE:pvgrid>")
add_dependencies(test_app_simulate pvgrid)

# Golden images of `pvgrid render` (headless, DISPLAY unset; baselines in tests/baselines/).
# Tolerances: the pictures are rendered by Mesa's llvmpipe without multisampling, so on the same
# Mesa they match exactly; 0.5 % of pixels allows a different Mesa/LLVM version or CPU to
# rasterise point and text edges one pixel differently.
pvgrid_add_golden_test(NAME render_cloud_synthetic TOLERANCE 0.005  # point/text edges only
  ARGS ${PROJECT_SOURCE_DIR}/tests/data/render/room-corner.xyz --size 400x300)
pvgrid_add_golden_test(NAME render_cloud_synthetic_top_dark TOLERANCE 0.005  # edges only
  ARGS ${PROJECT_SOURCE_DIR}/tests/data/render/room-corner.xyz --size 400x300 --camera top
       --background dark --colormap magma --point-size 3)
# The sample dataset (sample_data/box-room, 8 stops, 1.56 M points), all stops by odometry pose.
pvgrid_add_golden_test(NAME render_cloud_box_room TOLERANCE 0.01  # 1.5 M points: dense edges
  ARGS ${PROJECT_SOURCE_DIR}/sample_data/box-room --size 400x300)
# The map views (sample_data/box-room built on the fly at 0.1 m from stops 0..2, the ceiling
# hidden by --clip-z 2.2). Tolerances: llvmpipe without multisampling gives the same pixels on
# the same Mesa; 1 % allows another Mesa/LLVM or CPU to rasterise the many small face, glyph and
# text edges one pixel differently.
pvgrid_add_golden_test(NAME render_voxels_probability TOLERANCE 0.01  # small face edges
  ARGS ${PROJECT_SOURCE_DIR}/sample_data/box-room --resolution 0.1 --stop 2 --view voxels --clip-z 2.2 --size 400x300)
pvgrid_add_golden_test(NAME render_voxels_threshold TOLERANCE 0.01  # small face edges
  ARGS ${PROJECT_SOURCE_DIR}/sample_data/box-room --resolution 0.1 --stop 2 --view voxels --threshold 0.9:1 --camera top
       --clip-z 2.2 --colormap cividis --size 400x300)
pvgrid_add_golden_test(NAME render_slice_2d TOLERANCE 0.005  # axis-aligned texels, text only
  ARGS ${PROJECT_SOURCE_DIR}/sample_data/box-room --resolution 0.1 --stop 2 --view slice --slice 4,3,0.3:0,0,1 --size 400x300)
pvgrid_add_golden_test(NAME render_gradient_arrows TOLERANCE 0.015  # hundreds of thin glyphs
  ARGS ${PROJECT_SOURCE_DIR}/sample_data/box-room --resolution 0.1 --stop 2 --view gradient --camera top --clip-z 2.2
       --size 400x300)
pvgrid_add_golden_test(NAME render_iso_surface TOLERANCE 0.01  # shaded triangle edges
  ARGS ${PROJECT_SOURCE_DIR}/sample_data/box-room --resolution 0.1 --stop 2 --view iso --iso 0.6 --clip-z 2.2 --size 400x300)
pvgrid_add_golden_test(NAME render_trajectory_ellipsoids TOLERANCE 0.01  # sphere edges
  ARGS ${PROJECT_SOURCE_DIR}/sample_data/box-room --resolution 0.1 --stop 4 --view trajectory --sigma-scale 3 --camera top
       --clip-z 2.2 --size 400x300)
pvgrid_add_golden_test(NAME render_side_by_side TOLERANCE 0.01  # point and face edges
  ARGS ${PROJECT_SOURCE_DIR}/sample_data/box-room --resolution 0.1 --stop 2 --side-by-side --camera top --clip-z 2.2
       --size 400x300)
# Views of a map file alone (built once by pvgrid build); views needing sweeps are refused.
# The map is written into the golden output folder, which a fresh build tree does not have yet.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/golden)
add_test(NAME render_fixture_map
         COMMAND pvgrid build ${PROJECT_SOURCE_DIR}/sample_data/box-room --resolution 0.1 --out ${PROJECT_BINARY_DIR}/golden/box-room-0.1.pvg)
set_tests_properties(render_fixture_map PROPERTIES FIXTURES_SETUP render_map ENVIRONMENT "DISPLAY=")
pvgrid_add_golden_test(NAME render_map_file_views TOLERANCE 0.01  # face and texel edges
  ARGS ${PROJECT_BINARY_DIR}/golden/box-room-0.1.pvg --view voxels,slice --clip-z 2.2
       --size 400x300)
set_tests_properties(golden_render_map_file_views PROPERTIES FIXTURES_REQUIRED render_map)
add_test(NAME render_rejects_sweep_view_on_map
         COMMAND pvgrid render ${PROJECT_BINARY_DIR}/golden/box-room-0.1.pvg
                 --out ${PROJECT_BINARY_DIR}/golden/unused.png --view voxels,trajectory)
set_tests_properties(render_rejects_sweep_view_on_map PROPERTIES ENVIRONMENT "DISPLAY="
  FIXTURES_REQUIRED render_map
  PASS_REGULAR_EXPRESSION "view 'trajectory' needs the sweeps of a dataset, but [^ ]*box-room-0.1.pvg is a map file without them")
add_test(NAME render_rejects_unknown_view
         COMMAND pvgrid render ${PROJECT_SOURCE_DIR}/tests/data/render/room-corner.xyz
                 --out ${PROJECT_BINARY_DIR}/golden/unused.png --view clouds)
set_tests_properties(render_rejects_unknown_view PROPERTIES ENVIRONMENT "DISPLAY="
  PASS_REGULAR_EXPRESSION "unknown view 'clouds' in --view \\(valid: cloud, voxels, gradient, slice, iso, trajectory\\)")
# --steps --filter: each step registered by the session (two stops at 0.2 m keep it quick).
add_test(NAME render_steps_registered
         COMMAND pvgrid render ${PROJECT_SOURCE_DIR}/sample_data/box-room --steps --side-by-side
                 --filter rbf --stop 1 --resolution 0.2 --size 320x160
                 --out ${PROJECT_BINARY_DIR}/golden/steps-registered)
set_tests_properties(render_steps_registered PROPERTIES ENVIRONMENT "DISPLAY="
  PASS_REGULAR_EXPRESSION "wrote [^\n]*step_000.png \\(320x160, 2 views\\)\nwrote [^\n]*step_001.png \\(320x160, 2 views\\)")
add_test(NAME render_rejects_filter_on_map
         COMMAND pvgrid render ${PROJECT_BINARY_DIR}/golden/box-room-0.1.pvg --filter rbf
                 --out ${PROJECT_BINARY_DIR}/golden/unused.png)
set_tests_properties(render_rejects_filter_on_map PROPERTIES ENVIRONMENT "DISPLAY="
  FIXTURES_REQUIRED render_map
  PASS_REGULAR_EXPRESSION "--filter needs the sweeps of a dataset, but [^ ]*box-room-0.1.pvg is a map file")
add_test(NAME render_rejects_unknown_filter
         COMMAND pvgrid render ${PROJECT_SOURCE_DIR}/sample_data/box-room --filter kalman
                 --out ${PROJECT_BINARY_DIR}/golden/unused.png)
set_tests_properties(render_rejects_unknown_filter PROPERTIES ENVIRONMENT "DISPLAY="
  PASS_REGULAR_EXPRESSION "kalman")

# pvgrid_add_cli_test(NAME <name> SOURCES <files>): a QtTest that runs the built `pvgrid`
# (tests/support/RunPvgrid.h), with DISPLAY unset.
function(pvgrid_add_cli_test)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES" ${ARGN})
  pvgrid_add_qtest(NAME ${ARG_NAME} SOURCES ${ARG_SOURCES})
  target_compile_definitions(${ARG_NAME} PRIVATE PVGRID_CLI_EXECUTABLE="$<TARGET_FILE:pvgrid>")
  add_dependencies(${ARG_NAME} pvgrid)
  set_property(TEST ${ARG_NAME} APPEND PROPERTY ENVIRONMENT "DISPLAY=")
endfunction()

pvgrid_add_cli_test(NAME test_app_info SOURCES TestInfoCommand.cpp)
pvgrid_add_cli_test(NAME test_app_register SOURCES TestRegisterCommand.cpp)

# pvgrid build / bench / info on maps (bench needs liboctomap).
if(PVGRID_WITH_OCTOMAP)
  pvgrid_add_qtest(NAME test_app_build SOURCES TestBuildCommand.cpp LIBS pvgrid::core)
  target_compile_definitions(test_app_build PRIVATE PVGRID_CLI_EXECUTABLE="$<TARGET_FILE:pvgrid>")
  add_dependencies(test_app_build pvgrid)
endif()

# pvgrid build --filter and pvgrid eval --report (the registration session on the command line).
pvgrid_add_cli_test(NAME test_app_eval SOURCES TestEvalCommand.cpp)
target_link_libraries(test_app_eval PRIVATE pvgrid::scene)

# pvgrid export: every output read back (VTK readers, liboctomap for .bt).
pvgrid_add_cli_test(NAME test_app_export SOURCES TestExportCommand.cpp)
target_link_libraries(test_app_export PRIVATE pvgrid::scene pvgrid::core VTK::IOGeometry VTK::IOPLY
                                              VTK::IOXML VTK::CommonDataModel)
if(PVGRID_WITH_OCTOMAP)
  target_include_directories(test_app_export SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(test_app_export PRIVATE ${OCTOMAP_LIBRARIES})
endif()

# The whole workbench window at a fixed size (pvgrid-workbench's scripted start), under the X
# server of the test command; fresh settings.
if(PVGRID_BUILD_GUI)
  pvgrid_add_window_golden_test(NAME workbench_window TOLERANCE 0.02  # text antialiasing, points
    ARGS ${PROJECT_SOURCE_DIR}/sample_data/box-room --resolution 0.1 --step 2 --hide-ceiling
         --size 1280x800 --quit)
  # A scripted run leaves the saved settings alone; a bad --step is refused with its message.
  add_test(NAME workbench_scripted_run_keeps_settings
           COMMAND ${CMAKE_COMMAND} "-DPROGRAM=$<TARGET_FILE:pvgrid-workbench>"
                   "-DINPUT=${PROJECT_SOURCE_DIR}/sample_data/box-room/stop_00.csv"
                   "-DCONFIG=${PROJECT_BINARY_DIR}/workbench-settings-config"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/WorkbenchSettingsRun.cmake)
  set_tests_properties(workbench_scripted_run_keeps_settings PROPERTIES
    ENVIRONMENT "XDG_CONFIG_HOME=${PROJECT_BINARY_DIR}/workbench-settings-config"
    LABELS gui RESOURCE_LOCK ${PVGRID_DISPLAY_LOCK} TIMEOUT ${PVGRID_SHORT_TEST_TIMEOUT})
  # --help needs no display (it used to abort: no xcb platform plugin without X).
  add_test(NAME workbench_help_without_display COMMAND pvgrid-workbench --help)
  set_tests_properties(workbench_help_without_display PROPERTIES
    ENVIRONMENT "DISPLAY=;QT_QPA_PLATFORM=" PASS_REGULAR_EXPRESSION "--screenshot <FILE>"
    TIMEOUT ${PVGRID_SHORT_TEST_TIMEOUT})
endif()
