
# pvgrid_scene with the headless OSMesa window; runs with DISPLAY unset (no X server).
pvgrid_add_qtest(NAME test_widgets_scene SOURCES scene/TestSceneBuilders.cpp
                 LIBS pvgrid::offscreen pvgrid::scene LABELS render)
set_property(TEST test_widgets_scene APPEND PROPERTY ENVIRONMENT "DISPLAY=")
# The map layers: exposed-face voxel meshes, slices, iso-surfaces, ellipsoids.
pvgrid_add_qtest(NAME test_widgets_scene_voxels SOURCES scene/TestVoxelScene.cpp
                 LIBS pvgrid::offscreen pvgrid::scene LABELS render)
set_property(TEST test_widgets_scene_voxels APPEND PROPERTY ENVIRONMENT "DISPLAY=")
# The opaque voxel layer's face groups and the actors that skip what the camera cannot see.
pvgrid_add_qtest(NAME test_widgets_scene_face_groups SOURCES scene/TestFaceGroups.cpp
                 LIBS pvgrid::offscreen pvgrid::scene LABELS render)
set_property(TEST test_widgets_scene_face_groups APPEND PROPERTY ENVIRONMENT "DISPLAY=")
# The layer cache of the views (LayerCache.h): building only, nothing is rendered.
pvgrid_add_qtest(NAME test_widgets_scene_cache SOURCES scene/TestLayerCache.cpp
                 LIBS pvgrid::scene)
# The exporters of pvgrid_scene (Export.h), every file read back through VTK's readers.
pvgrid_add_qtest(NAME test_widgets_scene_export SOURCES scene/TestExport.cpp
                 LIBS pvgrid::scene VTK::IOPLY VTK::IOGeometry VTK::IOXML VTK::CommonDataModel
                      nlohmann_json::nlohmann_json)

if(PVGRID_BUILD_GUI)
  # pvgrid_add_gui_test(NAME <name> SOURCES <files> [LIBS <libs>]): a QtTest of the workbench's
  # widgets, run under the X server of xvfb-run (VTK's Qt widget needs GLX).
  function(pvgrid_add_gui_test)
    cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
    pvgrid_add_qtest(NAME ${ARG_NAME} SOURCES ${ARG_SOURCES}
                     LIBS pvgrid::widgets pvgrid::core VTK::GUISupportQt ${ARG_LIBS} GUI)
    vtk_module_autoinit(TARGETS ${ARG_NAME} MODULES VTK::RenderingOpenGL2
                        VTK::InteractionStyle VTK::RenderingFreeType)
  endfunction()

  # Session, stepping, threshold, opening, cancel: the views against the core.
  pvgrid_add_gui_test(NAME test_widgets_qt SOURCES qt/TestWorkbenchViews.cpp)
  # Picking a cell, the cursor probe and the map layers against the core, on 4 registered stops.
  pvgrid_add_gui_test(NAME test_widgets_qt_pick SOURCES qt/TestCellPick.cpp
                      LIBS VTK::RenderingCore)
  # File > Export (ExportActions): every export read back, screenshots re-rendered at a scale.
  pvgrid_add_gui_test(NAME test_widgets_qt_export SOURCES qt/TestExportActions.cpp
                      LIBS pvgrid::scene VTK::IOGeometry VTK::IOPLY VTK::IOXML
                           VTK::CommonDataModel)
  # The poses table and the plots, after registering the first stops of the sample.
  pvgrid_add_gui_test(NAME test_widgets_qt_poses SOURCES qt/TestPosesPlots.cpp)
  # The slice panel and its 2D view against the core's sliceGrid, on a map-only session.
  pvgrid_add_gui_test(NAME test_widgets_qt_slice SOURCES qt/TestSlicePanel.cpp
                      LIBS VTK::RenderingCore)
endif()
