#pragma once
/// \file MapInfo.h
/// `pvgrid info` on a map file (.pvg, .bt, .ot): resolution, cell counts, memory, bounds,
/// options.

#include <string>

namespace pvgrid::cli {

/// True when `path` names a map file by its extension (.pvg, .bt, .ot, any case).
bool isMapFilePath(const std::string& path);

/// Reads the map at `path` and prints its description (one JSON object when `json`); returns
/// the exit status. Throws FileError / ParseError as loadMap and readOctomap do.
int describeMapFile(const std::string& path, bool json);

}  // namespace pvgrid::cli
