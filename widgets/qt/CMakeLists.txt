# pvgrid_widgets: the workbench's views, panels and actions (Qt + VTK). The scenes come from
# pvgrid_scene's builders, so the GUI shows what `pvgrid render` draws headless.
add_library(pvgrid_widgets STATIC
  include/pvgrid/widgets/CellPickPanel.h
  include/pvgrid/widgets/CursorProbe.h
  include/pvgrid/widgets/MapLayersPanel.h
  include/pvgrid/widgets/PickedCell.h
  include/pvgrid/widgets/ViewPicking.h
  src/CellPickPanel.cpp
  src/CursorProbe.cpp
  src/MapLayerJob.cpp
  src/MapLayerJob.h
  src/MapLayersPanel.cpp
  src/PickedCell.cpp
  src/ViewPicking.cpp
  include/pvgrid/widgets/ExportActions.h
  include/pvgrid/widgets/HistogramRangeWidget.h
  include/pvgrid/widgets/OpenAction.h
  include/pvgrid/widgets/PlotsPanel.h
  include/pvgrid/widgets/PoseTableModel.h
  include/pvgrid/widgets/PosesPanel.h
  include/pvgrid/widgets/QtProgress.h
  include/pvgrid/widgets/SceneView.h
  include/pvgrid/widgets/SideBySideView.h
  include/pvgrid/widgets/RegistrationPanel.h
  include/pvgrid/widgets/RegistrationRunner.h
  include/pvgrid/widgets/StepperPanel.h
  include/pvgrid/widgets/SliceComputer.h
  include/pvgrid/widgets/SlicePanel.h
  include/pvgrid/widgets/SlicePlaneWidget.h
  include/pvgrid/widgets/SliceView2D.h
  include/pvgrid/widgets/ThresholdPanel.h
  include/pvgrid/widgets/WorkbenchSession.h
  src/ExportActions.cpp
  src/ExportMenu.cpp
  src/HistogramRangeWidget.cpp
  src/OpenAction.cpp
  src/PlotsPanel.cpp
  src/PoseTableModel.cpp
  src/PosesPanel.cpp
  src/QtProgress.cpp
  src/SceneView.cpp
  src/ViewGraphics.cpp
  src/ScreenshotAction.cpp
  src/SideBySideView.cpp
  src/RegistrationPanel.cpp
  src/RegistrationRunner.cpp
  src/StepperPanel.cpp
  src/SliceComputer.cpp
  src/SlicePanel.cpp
  src/SlicePlaneWidget.cpp
  src/SliceView2D.cpp
  src/ThresholdPanel.cpp
  src/ValueBoxes.cpp
  src/ValueBoxes.h
  src/WorkbenchSession.cpp
)
add_library(pvgrid::widgets ALIAS pvgrid_widgets)
set_target_properties(pvgrid_widgets PROPERTIES AUTOMOC ON)
target_include_directories(pvgrid_widgets PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(pvgrid_widgets
  PUBLIC pvgrid::scene Qt5::Widgets Qt5::Charts
  PRIVATE pvgrid_warnings Qt5::Concurrent VTK::GUISupportQt VTK::RenderingOpenGL2
          VTK::InteractionStyle VTK::RenderingCore VTK::InteractionWidgets)
vtk_module_autoinit(TARGETS pvgrid_widgets MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
                    VTK::RenderingFreeType)
