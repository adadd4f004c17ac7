#pragma once
/// \file MapFiles.h
/// Any map file pvgrid reads, chosen by its extension: the native .pvg (MapFile.h) and OctoMap's
/// .bt and .ot (OctomapFile.h). Shared by the command line and the workbench.

#include <string>

#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid {

/// True when `path` names a map file by its extension (.pvg, .bt, .ot; case-insensitive).
bool isMapFile(const std::string& path);

/// The map format of `path` by its extension: "pvg", "bt" or "ot"; empty for anything else.
std::string mapFormatOf(const std::string& path);

/// Reads a map file by extension: .pvg (loadMap), .bt / .ot (readOctomap). Throws InvalidArgument
/// for another extension, FileError / ParseError (naming the file) from the readers.
VoxelGrid readMapFile(const std::string& path);

}  // namespace pvgrid
