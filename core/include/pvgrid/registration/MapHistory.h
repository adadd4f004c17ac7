#pragma once
/// \file MapHistory.h
/// The map as it stood after every step, kept as a per-step log of the blocks that changed, so
/// that the map after any step k is rebuilt in a fraction of the time of recomputing it.

#include <cstddef>
#include <unordered_map>
#include <utility>
#include <vector>

#include "pvgrid/map/Block.h"
#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid {

/// The content of one block at some moment: its observed mask and log-odds (offset order).
struct BlockSnapshot {
  /// Which block.
  BlockKey key;
  /// Observed cells.
  BlockMask observed;
  /// Log-odds of the observed cells, in offset order.
  std::vector<float> values;
};

/// A log of block changes, one entry per step: step k holds the new content of every block the
/// step changed. The map after step k is the newest snapshot at or before k of every block.
class MapHistory {
 public:
  /// An empty history for grids made with `options`.
  explicit MapHistory(const OccupancyOptions& options = {});

  /// Records step `steps()` : compares `grid` (the map after the step) with the map after the
  /// previous step and logs the blocks that differ. Returns the number of changed blocks.
  std::size_t record(const VoxelGrid& grid);
  /// Number of recorded steps.
  int steps() const { return static_cast<int>(steps_.size()); }
  /// Blocks logged by step k.
  std::size_t changedBlocks(int k) const;
  /// Bytes held by the log.
  std::size_t memoryBytes() const;
  /// The map after step k (0 <= k < steps()); k = -1 gives the empty map. Throws
  /// InvalidArgument for other k.
  VoxelGrid mapAfter(int k) const;
  /// Forgets the steps after k (k = -1: everything).
  void truncateAfter(int k);

 private:
  struct Step {
    std::vector<BlockSnapshot> blocks;
  };
  void rebuildLatest();
  OccupancyOptions options_;
  std::vector<Step> steps_;
  /// Per block: (step, index) of its newest snapshot.
  std::unordered_map<BlockKey, std::pair<int, int>, VoxelKeyHash> latest_;
};

}  // namespace pvgrid
