# pvgrid_scene (VTK, no Qt) is always built: `pvgrid render` and the golden-image tests need it.
add_subdirectory(scene)

if(PVGRID_BUILD_GUI)
  # pvgrid_widgets (Qt + VTK): views, panels and actions of the workbench, reusing the scene
  # builders of pvgrid_scene (include/pvgrid/scene/vtk/SceneBuilder.h) to fill its own
  # vtkRenderer.
  add_subdirectory(qt)
endif()
