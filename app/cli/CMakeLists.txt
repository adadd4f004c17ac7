# pvgrid: the command line. Links the core and the VTK scene library, never Qt Widgets.
add_executable(pvgrid
  main.cpp
  AllCommands.cpp
  BenchCommand.cpp
  BuildCommand.cpp
  EvalCommand.cpp
  SessionJson.cpp
  CommandLine.cpp
  ExportCommand.cpp
  InfoCommand.cpp
  InputMap.cpp
  MapInfo.cpp
  MapInput.cpp
  MatcherArgs.cpp
  RegisterCommand.cpp
  RenderCommand.cpp
  RenderInput.cpp
  RenderViews.cpp
  SessionArgs.cpp
  SimulateCommand.cpp
  TerminalProgress.cpp
)
# pvgrid_offscreen (OSMesa) first, so that libOSMesa leads the program's library search order.
target_link_libraries(pvgrid PRIVATE pvgrid::offscreen pvgrid::scene pvgrid::core pvgrid_warnings
                                     nlohmann_json::nlohmann_json)
install(TARGETS pvgrid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# `pvgrid bench --against octomap` needs liboctomap (through app/bench's support library).
if(PVGRID_WITH_OCTOMAP)
  target_link_libraries(pvgrid PRIVATE pvgrid_bench_support)
  target_compile_definitions(pvgrid PRIVATE PVGRID_CLI_WITH_OCTOMAP_BENCH=1)
endif()
