#pragma once
/// \file GridRestore.h
/// Filling a VoxelGrid from a file through its bulk API (setBlock, setSweepCount). Private to
/// the map file code (.pvg and OctoMap readers).

#include <cstdint>

#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid::detail {

/// Sets the observed cells `observed` of block `key` to `values` (offset order, one per set
/// bit), clamped to the grid's bounds, creating the block.
inline void restoreBlock(VoxelGrid& grid, const BlockKey& key, const BlockMask& observed,
                         const float* values) {
  grid.setBlock(key, observed, values);
}

/// Sets the grid's sweep count to `count`.
inline void restoreSweepCount(VoxelGrid& grid, int count) {
  grid.setSweepCount(count);
}

/// Collects single cells (in any order) into dense blocks and hands each block to setBlock
/// when a cell of another block arrives, so a reader that visits cells block by block (an
/// octree's depth-first leaf order does) costs O(512) per block instead of O(cells) per cell.
/// Cells arriving out of order are still correct: setBlock merges into an existing block.
class BlockRestorer {
 public:
  /// Restores into `grid`.
  explicit BlockRestorer(VoxelGrid& grid) : grid_(grid) {}
  BlockRestorer(const BlockRestorer&) = delete;
  BlockRestorer& operator=(const BlockRestorer&) = delete;
  /// Flushes the last block.
  ~BlockRestorer() { flush(); }

  /// Sets cell `key` to `log_odds` (a later value of the same cell wins).
  void set(const VoxelKey& key, float log_odds) {
    const BlockKey block = blockKeyOf(key);
    if (!mask_.none() && block != current_)
      flush();
    current_ = block;
    const int offset = cellOffsetInBlock(key);
    mask_.set(offset);
    dense_[offset] = log_odds;
  }

  /// Writes the pending block into the grid.
  void flush() {
    if (mask_.none())
      return;
    float values[kBlockCells];
    int rank = 0;
    for (int w = 0; w < kMaskWords; ++w) {
      for (std::uint64_t bits = mask_.words[w]; bits != 0; bits &= bits - 1)
        values[rank++] = dense_[w * 64 + __builtin_ctzll(bits)];
    }
    grid_.setBlock(current_, mask_, values);
    mask_ = BlockMask{};
  }

 private:
  VoxelGrid& grid_;
  BlockKey current_;
  BlockMask mask_;
  float dense_[kBlockCells] = {};
};

}  // namespace pvgrid::detail
