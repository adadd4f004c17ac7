#pragma once
/// \file Coarsen.h
/// A coarser copy of a grid, for drawing while the camera moves (level of detail) and for
/// overviews: OctoMap's rule for inner nodes, applied 2^levels cells at a time.

#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid {

/// A grid with cells 2^levels times as large as `grid`'s (same options otherwise), where a
/// coarse cell is observed when any of its (2^levels)^3 children is, and holds the largest
/// log-odds of its observed children (OctoMap's maxChild rule: a coarse cell is occupied when
/// any child is). levels = 0 gives an exact copy. Throws InvalidArgument for levels outside
/// 0..6 and when the coarse resolution exceeds 1 m (OccupancyOptions::validate).
VoxelGrid coarsenGrid(const VoxelGrid& grid, int levels);

}  // namespace pvgrid
