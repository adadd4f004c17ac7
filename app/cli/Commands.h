#pragma once
/// \file Commands.h
/// Every subcommand of `pvgrid`, one file each; main.cpp only dispatches.

#include <vector>

#include "CommandLine.h"

namespace pvgrid::cli {

/// `pvgrid info PATH [--json]`: describes any input or map file.
Command infoCommand();
/// `pvgrid simulate --scene SCENE.json --out DIR [--seed N]`: writes a simulated dataset.
Command simulateCommand();
/// `pvgrid render INPUT --out IMAGE.png [...]`: renders a picture headlessly (OSMesa).
Command renderCommand();
/// `pvgrid register SOURCE TARGET [--init T] [--method M] [--json]`: aligns two clouds.
Command registerCommand();

/// All commands in the order `pvgrid --help` lists them.
std::vector<Command> allCommands();

}  // namespace pvgrid::cli
