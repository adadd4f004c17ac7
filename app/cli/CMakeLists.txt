# pvgrid: the command line. Links the core and the VTK scene library, never Qt Widgets.
add_executable(pvgrid
  main.cpp
  AllCommands.cpp
  CommandLine.cpp
  InfoCommand.cpp
  RegisterCommand.cpp
  RenderCommand.cpp
  SimulateCommand.cpp
  TerminalProgress.cpp
)
# pvgrid_offscreen (OSMesa) first, so that libOSMesa leads the program's library search order.
target_link_libraries(pvgrid PRIVATE pvgrid::offscreen pvgrid::scene pvgrid::core pvgrid_warnings
                                     nlohmann_json::nlohmann_json)
install(TARGETS pvgrid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
