
# pvgrid_scene with the headless OSMesa window; runs with DISPLAY unset (no X server).
pvgrid_add_qtest(NAME test_widgets_scene SOURCES scene/TestSceneBuilders.cpp
                 LIBS pvgrid::offscreen pvgrid::scene LABELS render)
set_property(TEST test_widgets_scene APPEND PROPERTY ENVIRONMENT "DISPLAY=")
# The map layers: exposed-face voxel meshes, slices, iso-surfaces, ellipsoids.
pvgrid_add_qtest(NAME test_widgets_scene_voxels SOURCES scene/TestVoxelScene.cpp
                 LIBS pvgrid::offscreen pvgrid::scene LABELS render)
set_property(TEST test_widgets_scene_voxels APPEND PROPERTY ENVIRONMENT "DISPLAY=")
# The exporters of pvgrid_scene (Export.h), every file read back through VTK's readers.
pvgrid_add_qtest(NAME test_widgets_scene_export SOURCES scene/TestExport.cpp
                 LIBS pvgrid::scene VTK::IOPLY VTK::IOGeometry VTK::IOXML VTK::CommonDataModel
                      nlohmann_json::nlohmann_json)

if(PVGRID_BUILD_GUI)
  # The workbench's widgets, under the X server of xvfb-run (VTK's Qt widget needs GLX).
  pvgrid_add_qtest(NAME test_widgets_qt SOURCES qt/TestWorkbenchViews.cpp
                   LIBS pvgrid::widgets pvgrid::core VTK::GUISupportQt GUI)
  vtk_module_autoinit(TARGETS test_widgets_qt MODULES VTK::RenderingOpenGL2
                      VTK::InteractionStyle VTK::RenderingFreeType)
endif()
