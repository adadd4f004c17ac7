#pragma once
/// \file OctomapScan.h
/// Checks an OctoMap .bt / .ot file byte by byte before liboctomap reads it: liboctomap's
/// readers trust the data (a truncated or damaged file makes them recurse on uninitialised
/// bytes), so every node is walked here first with bounds and depth checks. No OctoMap headers.
/// Private to the map file code.

#include <cstddef>
#include <cstdint>
#include <string>

namespace pvgrid::detail {

/// OctoMap's tree depth: cells are the leaves at depth 16.
inline constexpr int kOctomapDepth = 16;
/// OctoMap's key of cell index 0 (tree_max_val): octomap key = pvgrid key + 32768.
inline constexpr int kOctomapKeyOffset = 32768;

/// What the scan found out about a valid file.
struct OctomapFileInfo {
  /// True for the binary (.bt) format, false for the full (.ot) format.
  bool binary = false;
  /// The tree type named in the header ("OcTree").
  std::string id;
  /// Leaf edge length, metres, as written in the header.
  double resolution = 0.0;
  /// Nodes the header announces (and the data holds).
  std::uint64_t nodes = 0;
  /// Leaves in the data.
  std::uint64_t leaves = 0;
  /// Cells at full depth the leaves expand to.
  std::uint64_t cells = 0;
  /// Smallest and largest leaf log-odds (.ot only; 0 when there is none).
  float min_leaf_log_odds = 0.0f;
  /// See min_leaf_log_odds.
  float max_leaf_log_odds = 0.0f;
};

/// Validates `data` (the whole file at `path`); throws ParseError naming the file when it is not
/// an OctoMap file, is truncated or damaged, has a resolution outside pvgrid's range (0.01 to
/// 1 m), an .ot tree type other than OcTree, or expands to more than `max_cells` cells.
OctomapFileInfo scanOctomapFile(const std::string& path, const std::string& data,
                                std::uint64_t max_cells);

}  // namespace pvgrid::detail
