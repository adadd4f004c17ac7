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
/// `pvgrid export INPUT [--mesh FILE] [--volume FILE.vti] [...]`: writes the map for other
/// programs.
Command exportCommand();

/// `pvgrid build INPUT --out MAP.pvg [...]`: integrates an input into a voxel grid map.
Command buildCommand();
/// `pvgrid bench INPUT --against octomap --resolution R [...]`: pvgrid against liboctomap.
Command benchCommand();
/// `pvgrid eval INPUT [--filters rbf,brf,...] --report DIR`: registration report per filter.
Command evalCommand();

/// All commands in the order `pvgrid --help` lists them.
std::vector<Command> allCommands();

}  // namespace pvgrid::cli
