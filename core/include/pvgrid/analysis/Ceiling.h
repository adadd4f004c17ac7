#pragma once
/// \file Ceiling.h
/// Finding a room's ceiling in a map, to look into the room from above: a ceiling is a large
/// horizontal layer of occupied cells at the top, like the floor at the bottom. Maps without one
/// (outdoors, or stray points above everything) have nothing to hide.

#include <optional>

namespace pvgrid {

class VoxelGrid;

/// Options of ceilingCut; defaults written once here.
struct CeilingOptions {
  /// Cell layers hidden from the ceiling's layer down (a ceiling is a few cells thick).
  int layers = 4;
  /// A layer is a ceiling when it holds at least this share of the occupied cells of the
  /// fullest layer (the floor, in a room).
  double min_share = 0.25;
};

/// The height (metres) above which cells are hidden to take off the ceiling of `map`: the
/// highest layer of occupied cells in the upper half of their height range holding at least
/// options.min_share of the fullest layer's cells, `layers` cells lower (so cell centres above
/// the value are hidden). None when no layer qualifies or the map has no occupied cell.
std::optional<double> ceilingCut(const VoxelGrid& map, const CeilingOptions& options = {});

}  // namespace pvgrid
