# pvgrid_map_bench: pvgrid's crisp grid against liboctomap on the real scans (a benchmark, never a
# test). Built with the project's flags (Release: -O3 -DNDEBUG) like liboctomap's own inlined code.
if(PVGRID_WITH_OCTOMAP)
  get_filename_component(_realdata "${PROJECT_SOURCE_DIR}/../shared/realdata" ABSOLUTE)
  add_executable(pvgrid_map_bench MapBench.cpp OctomapComparison.cpp RealScans.cpp)
  target_include_directories(pvgrid_map_bench SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_compile_definitions(pvgrid_map_bench PRIVATE PVGRID_BENCH_REALDATA_DIR="${_realdata}")
  target_link_libraries(pvgrid_map_bench PRIVATE pvgrid::core pvgrid_warnings ${OCTOMAP_LIBRARIES})
endif()
