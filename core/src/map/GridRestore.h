#pragma once
/// \file GridRestore.h
/// Filling a VoxelGrid from a file through its public API. Private to the map file code.
/// Kept in one place so that a bulk API of VoxelGrid (setting a whole block, setting the sweep
/// count) can replace these loops without touching the readers.

#include <climits>

#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid::detail {

/// Sets the observed cells `observed` of block `key` to `values` (offset order, one per set
/// bit), clamped to the grid's bounds, creating the block.
inline void restoreBlock(VoxelGrid& grid, const BlockKey& key, const BlockMask& observed,
                         const float* values) {
  int rank = 0;
  for (int w = 0; w < kMaskWords; ++w) {
    for (std::uint64_t bits = observed.words[w]; bits != 0; bits &= bits - 1) {
      const int offset = w * 64 + __builtin_ctzll(bits);
      grid.setLogOdds(cellKeyOf(key, offset), values[rank++]);
    }
  }
}

/// Brings the grid's sweep count up to `count`. VoxelGrid has no setter, so this integrates
/// empty clouds, which only count (about 0.1 us each).
inline void restoreSweepCount(VoxelGrid& grid, int count) {
  const Cloud empty;
  while (grid.sweepCount() < count)
    grid.integrate(empty, -1);
}

}  // namespace pvgrid::detail
