#pragma once
/// \file SyntheticMaps.h
/// Synthetic 5 cm voxel maps of any size for the benchmarks: a noisy terrain (an outdoor map,
/// the hard case of the face merging) or a maze of walls (an indoor map).

#include <cstddef>

#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid::bench {

/// The shape of a synthetic map.
enum class SyntheticScene {
  Terrain,  ///< One occupied cell per column, at the height of smooth hills plus bumps.
  Walls,    ///< Walls one cell thick and 2 m high on a 2.5 m grid.
};

/// A 5 cm grid of `cells` occupied cells shaped as `scene`, with p as crisp integration gives it
/// (1 to 4 hits: 0.7, 0.845, 0.927, 0.971) in patches like a real scan's coverage, or drawn
/// independently per cell when `random_p` (the worst case of the face merging). Deterministic.
VoxelGrid syntheticMap(SyntheticScene scene, std::size_t cells, bool random_p = false);

}  // namespace pvgrid::bench
