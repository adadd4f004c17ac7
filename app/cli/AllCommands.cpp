#include "Commands.h"

namespace pvgrid::cli {

std::vector<Command> allCommands() {
  return {infoCommand(),   simulateCommand(), renderCommand(), registerCommand(),
          exportCommand(), evalCommand(),     buildCommand(),  benchCommand()};
}

}  // namespace pvgrid::cli
