# pvgrid::pcl: PCL's headers and libraries for pvgrid_core, without the VTK include directories
# that PCL's own targets carry, so that a VTK header included under core/ fails to compile.
# PCL's shared libraries record their own VTK dependencies, so nothing else needs linking.
add_library(pvgrid_pcl INTERFACE)
add_library(pvgrid::pcl ALIAS pvgrid_pcl)
target_include_directories(pvgrid_pcl SYSTEM INTERFACE ${PCL_CONF_INCLUDE_DIR})
target_link_libraries(pvgrid_pcl INTERFACE
  ${PCL_COMMON_LIBRARY} ${PCL_IO_LIBRARY} ${PCL_KDTREE_LIBRARY} ${PCL_SEARCH_LIBRARY}
  ${PCL_REGISTRATION_LIBRARY} ${PCL_FILTERS_LIBRARY} ${PCL_FEATURES_LIBRARY}
  ${PCL_SAMPLE_CONSENSUS_LIBRARY} ${PCL_OCTREE_LIBRARY}
  Boost::system Boost::filesystem FLANN::FLANN Eigen3::Eigen)
target_compile_definitions(pvgrid_pcl INTERFACE ${PCL_DEFINITIONS})
