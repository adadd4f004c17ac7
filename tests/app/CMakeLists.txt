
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
# --view: unknown and not-yet-available views are rejected naming the valid ones.
add_test(NAME render_rejects_unavailable_view
         COMMAND pvgrid render ${PROJECT_SOURCE_DIR}/tests/data/render/room-corner.xyz
                 --out ${PROJECT_BINARY_DIR}/golden/unused.png --view cloud,voxels)
set_tests_properties(render_rejects_unavailable_view PROPERTIES ENVIRONMENT "DISPLAY="
  PASS_REGULAR_EXPRESSION "view 'voxels' is not available yet: it needs the voxel grid \\(available now: cloud\\)")
add_test(NAME render_rejects_unknown_view
         COMMAND pvgrid render ${PROJECT_SOURCE_DIR}/tests/data/render/room-corner.xyz
                 --out ${PROJECT_BINARY_DIR}/golden/unused.png --view clouds)
set_tests_properties(render_rejects_unknown_view PROPERTIES ENVIRONMENT "DISPLAY="
  PASS_REGULAR_EXPRESSION "unknown view 'clouds' in --view \\(valid: cloud, voxels, gradient, slice, iso, trajectory\\)")
