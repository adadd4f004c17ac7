# pvgrid-workbench: the GUI. The main window only assembles the widgets library's parts.
add_executable(pvgrid-workbench main.cpp MainWindow.cpp MainWindow.h)
set_target_properties(pvgrid-workbench PROPERTIES AUTOMOC ON)
target_link_libraries(pvgrid-workbench PRIVATE pvgrid::widgets pvgrid_warnings VTK::GUISupportQt
                                               VTK::CommonCore)
vtk_module_autoinit(TARGETS pvgrid-workbench MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
                    VTK::RenderingFreeType)
install(TARGETS pvgrid-workbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
