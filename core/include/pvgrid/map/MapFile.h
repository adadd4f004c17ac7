#pragma once
/// \file MapFile.h
/// pvgrid's native map file (.pvg): the whole VoxelGrid (options, sweep count, every observed
/// block with its observed mask and log-odds), bit for bit, with a CRC-32 over everything.
/// The byte layout is documented in docs/formats.md, section "Map files (.pvg)".

#include <cstdint>
#include <string>

#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid {

/// The format version this pvgrid writes and reads.
inline constexpr std::uint32_t kPvgFormatVersion = 1;

/// Writes `grid` to `path` (conventionally ending in .pvg) through writeFileAtomically: a crash
/// never leaves a damaged map and a failed save leaves the old file as it was. Throws FileError.
void saveMap(const VoxelGrid& grid, const std::string& path);

/// Reads a .pvg written by saveMap. Throws FileError when the file cannot be read and ParseError
/// (naming the file) when it is not a pvgrid map, has another format version, is truncated,
/// damaged (checksum mismatch) or holds options out of range. Never trusts a count before
/// checking it against the file size.
VoxelGrid loadMap(const std::string& path);

}  // namespace pvgrid
