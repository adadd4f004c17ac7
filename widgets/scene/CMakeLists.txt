# pvgrid_scene: the scene builders (one per kind of picture), colour maps, image files. VTK only,
# never Qt; never OSMesa either (the headless window lives in offscreen/, linked only by headless
# programs). Public headers in include/pvgrid/scene/ carry no VTK type; the VTK-facing builders
# used by the offscreen renderer and the GUI are in include/pvgrid/scene/vtk/ and only
# forward-declare VTK classes.
add_library(pvgrid_scene STATIC
  src/AnalysisLayers.cpp
  src/ArrowActor.cpp
  src/BlockFaces.cpp
  src/Camera.cpp
  src/CloudActor.cpp
  src/ColorMap.cpp
  src/ColorMapTables.cpp
  src/Compose.cpp
  src/Decorations.cpp
  src/FaceDirectionActor.cpp
  src/Image.cpp
  src/IsoSurface.cpp
  src/IsoSurfaceActor.cpp
  src/LayerCache.cpp
  src/LayerProps.cpp
  src/LevelOfDetail.cpp
  src/SceneBuilder.cpp
  src/SceneSpec.cpp
  src/SliceActor.cpp
  src/StreamlineActor.cpp
  src/TrajectoryActor.cpp
  src/VoxelActor.cpp
  src/VoxelMesh.cpp
)
add_library(pvgrid::scene ALIAS pvgrid_scene)
# Exports for other programs (`pvgrid export`, Export.h): meshes, dense volumes, cell lists.
target_sources(pvgrid_scene PRIVATE src/ExportCells.cpp src/ExportFiles.cpp src/ExportGltf.cpp src/ExportMesh.cpp
                                    src/ExportMeshFiles.cpp src/ExportVolume.cpp)
target_link_libraries(pvgrid_scene PRIVATE VTK::IOXML nlohmann_json::nlohmann_json)
# The evaluation report (Report.h) of `pvgrid eval` and the workbench, with its own PNG plots.
target_sources(pvgrid_scene PRIVATE src/report/BitmapFont.cpp src/report/Plot.cpp
                                    src/report/Report.cpp)
target_include_directories(pvgrid_scene PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pvgrid_scene
  PUBLIC pvgrid::core VTK::CommonCore
  PRIVATE pvgrid_warnings VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOImage VTK::FiltersCore VTK::FiltersSources
          VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingAnnotation
          VTK::RenderingFreeType VTK::InteractionStyle)
# VTK's object factories (OpenGL2 render classes, FreeType text) must be registered in every
# program that renders: vtk_module_autoinit writes the registration for these modules.
vtk_module_autoinit(TARGETS pvgrid_scene MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
                    VTK::InteractionStyle)

add_subdirectory(offscreen)
