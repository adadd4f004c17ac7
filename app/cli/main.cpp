// pvgrid: the command line. Dispatches to one subcommand per file; every pvgrid::Error is
// caught here once and printed as "pvgrid: error: MESSAGE" with exit status 1.

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "Commands.h"
#include "pvgrid/Error.h"
#include "pvgrid/Version.h"

namespace {

void printOverview() {
  std::cout << "usage: pvgrid COMMAND [ARGS...]\n\n"
               "Probabilistic voxel grid maps from tilted 2D laser sweeps.\n\ncommands:\n";
  for (const auto& command : pvgrid::cli::allCommands()) {
    std::string name = "  " + command.name;
    name.resize(14, ' ');
    std::cout << name << command.summary << "\n";
  }
  std::cout
      << "\nRun 'pvgrid COMMAND --help' for a command's options. Documentation: docs/cli.md\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printOverview();
    return args.empty() ? 1 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "pvgrid " << pvgrid::version() << "\n";
    return 0;
  }
  const std::string name = args[0];
  args.erase(args.begin());
  for (const auto& command : pvgrid::cli::allCommands()) {
    if (command.name != name)
      continue;
    for (const auto& arg : args) {
      if (arg == "--help" || arg == "-h") {
        std::cout << pvgrid::cli::commandHelp(command);
        return 0;
      }
    }
    try {
      return command.run(pvgrid::cli::parseArguments(command, args));
    } catch (const pvgrid::Cancelled&) {
      std::cerr << "pvgrid: cancelled\n";
      return 130;
    } catch (const pvgrid::Error& error) {
      std::cerr << "pvgrid: error: " << error.what() << "\n";
      return 1;
    } catch (const std::bad_alloc&) {
      std::cerr << "pvgrid: error: out of memory\n";
      return 1;
    } catch (const std::exception& error) {
      std::cerr << "pvgrid: internal error: " << error.what() << "\n";
      return 2;
    }
  }
  std::cerr << "pvgrid: error: unknown command '" << name << "' (see pvgrid --help)\n";
  return 1;
}
