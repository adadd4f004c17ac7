#pragma once
/// \file MapInfo.h
/// `pvgrid info` on a map file (.pvg, .bt, .ot): resolution, cell counts, memory, bounds,
/// options.

#include <string>

namespace pvgrid::cli {

/// Reads the map at `path` and prints its description (one JSON object when `json`); returns
/// the exit status. Throws FileError / ParseError as loadMap and readOctomap do.
int describeMapFile(const std::string& path, bool json);

}  // namespace pvgrid::cli
