# pvgrid_bench_support: pvgrid's crisp grid against liboctomap on the same rays (timing, cell
# comparison, memory), linked by `pvgrid bench` and by pvgrid_map_bench. OctoMap headers stay in
# this folder's .cpp files and OctomapComparison.h.
# pvgrid_map_bench: the same on the real scans with its own small 3DTK reader (a benchmark, never
# a test). Built with the project's flags (Release: -O3 -DNDEBUG) like liboctomap's own inlined
# code.
if(PVGRID_WITH_OCTOMAP)
  add_library(pvgrid_bench_support STATIC BenchRun.cpp CoreScaling.cpp OctomapComparison.cpp)
  target_include_directories(pvgrid_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(pvgrid_bench_support SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(pvgrid_bench_support PUBLIC pvgrid::core PRIVATE pvgrid_warnings
                                             ${OCTOMAP_LIBRARIES})

  get_filename_component(_realdata "${PROJECT_SOURCE_DIR}/../shared/realdata" ABSOLUTE)
  add_executable(pvgrid_map_bench MapBench.cpp RealScans.cpp)
  target_compile_definitions(pvgrid_map_bench PRIVATE PVGRID_BENCH_REALDATA_DIR="${_realdata}")
  target_link_libraries(pvgrid_map_bench PRIVATE pvgrid_bench_support pvgrid::core pvgrid_warnings)
endif()

# pvgrid_render_bench: the fast voxel view (exposed faces per block) against vtkGlyph3DMapper
# cubes, 1M cells at 1280x720 through OSMesa (a benchmark, never a test). pvgrid_offscreen first,
# so that libOSMesa leads the program's library search order.
add_library(pvgrid_bench_maps STATIC SyntheticMaps.cpp)
target_include_directories(pvgrid_bench_maps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pvgrid_bench_maps PUBLIC pvgrid::core PRIVATE pvgrid_warnings)

add_executable(pvgrid_render_bench RenderBench.cpp)
target_link_libraries(pvgrid_render_bench PRIVATE pvgrid::offscreen pvgrid_bench_maps pvgrid::scene pvgrid::core
                                                  pvgrid_warnings VTK::RenderingCore
                                                  VTK::FiltersSources VTK::RenderingOpenGL2)

# pvgrid_workbench_bench: the workbench's responsiveness under an X server (xvfb-run): time from
# a step change to both views drawn on the sample data, and orbit frames of a 1M-cell map with
# and without level of detail (a benchmark, never a test).
if(PVGRID_BUILD_GUI)
  add_executable(pvgrid_workbench_bench WorkbenchBench.cpp)
  target_compile_definitions(pvgrid_workbench_bench
                             PRIVATE PVGRID_BENCH_SAMPLE_DIR="${PROJECT_SOURCE_DIR}/sample_data/box-room")
  target_link_libraries(pvgrid_workbench_bench PRIVATE pvgrid_bench_maps pvgrid::widgets pvgrid::core
                                                       pvgrid_warnings VTK::RenderingCore)
  vtk_module_autoinit(TARGETS pvgrid_workbench_bench MODULES VTK::RenderingOpenGL2
                      VTK::InteractionStyle VTK::RenderingFreeType)
endif()
