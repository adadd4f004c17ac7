
# pvgrid_scene with the headless OSMesa window; runs with DISPLAY unset (no X server).
pvgrid_add_qtest(NAME test_widgets_scene SOURCES scene/TestSceneBuilders.cpp
                 LIBS pvgrid::offscreen pvgrid::scene LABELS render)
set_property(TEST test_widgets_scene APPEND PROPERTY ENVIRONMENT "DISPLAY=")

if(PVGRID_BUILD_GUI)
  # The workbench's widgets, under the X server of xvfb-run (VTK's Qt widget needs GLX).
  pvgrid_add_qtest(NAME test_widgets_qt SOURCES qt/TestWorkbenchViews.cpp
                   LIBS pvgrid::widgets pvgrid::core VTK::GUISupportQt GUI)
  vtk_module_autoinit(TARGETS test_widgets_qt MODULES VTK::RenderingOpenGL2
                      VTK::InteractionStyle VTK::RenderingFreeType)
endif()
