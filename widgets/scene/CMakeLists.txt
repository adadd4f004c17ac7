# pvgrid_scene: the scene builders (one per kind of picture), colour maps, image files. VTK only,
# never Qt; never OSMesa either (the headless window lives in offscreen/, linked only by headless
# programs). Public headers in include/pvgrid/scene/ carry no VTK type; the VTK-facing builders
# used by the offscreen renderer and the GUI are in include/pvgrid/scene/vtk/ and only
# forward-declare VTK classes.
add_library(pvgrid_scene STATIC
  src/Camera.cpp
  src/CloudActor.cpp
  src/ColorMap.cpp
  src/ColorMapTables.cpp
  src/Compose.cpp
  src/Decorations.cpp
  src/Image.cpp
  src/SceneBuilder.cpp
  src/SceneSpec.cpp
)
add_library(pvgrid::scene ALIAS pvgrid_scene)
target_include_directories(pvgrid_scene PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pvgrid_scene
  PUBLIC pvgrid::core VTK::CommonCore
  PRIVATE pvgrid_warnings VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOImage
          VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingAnnotation
          VTK::RenderingFreeType VTK::InteractionStyle)
# VTK's object factories (OpenGL2 render classes, FreeType text) must be registered in every
# program that renders: vtk_module_autoinit writes the registration for these modules.
vtk_module_autoinit(TARGETS pvgrid_scene MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
                    VTK::InteractionStyle)

add_subdirectory(offscreen)
