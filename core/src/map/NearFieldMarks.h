#pragma once
/// \file NearFieldMarks.h
/// A dense miss bitmap of the cube of cells around the sensor, where most ray steps of a sweep
/// happen (neighbouring beams cross the same cells there). Marking a cell is pure arithmetic (no
/// hash lookup, no dependent loads), so the DDA loop stays call-free. The bitmap is block-major:
/// the 512 bits of one 8^3 block are one 64-byte cache line. Cells outside the cube go to the
/// hashed SweepMarks. Private to the map code.

#include <cstdint>
#include <vector>

#include "SweepMarks.h"

namespace pvgrid::detail {

/// The near-field bitmap of one thread.
class NearFieldMarks {
 public:
  /// Blocks per axis of the cube (cells per axis = 8 times this).
  static constexpr int kBlocks = 32;
  /// Cells per axis of the cube.
  static constexpr std::uint32_t kCells = kBlocks * kBlockEdge;

  /// Words of the bitmap; word kWords is a scratch word that a branch-free marking loop may OR
  /// into for lanes that mark nothing (never read).
  static constexpr std::uint32_t kWords = std::uint32_t(kBlocks) * kBlocks * kBlocks * kMaskWords;

  NearFieldMarks() : words_(std::size_t(kWords) + 1, 0) {}

  /// Centres the (empty) cube on cell `center`, block-aligned.
  void center(const VoxelKey& center) {
    const std::int32_t half = kBlocks / 2;
    base_ = {(center.x >> kBlockShift) - half, (center.y >> kBlockShift) - half,
             (center.z >> kBlockShift) - half};
    base_cell_ = {base_.x * kBlockEdge, base_.y * kBlockEdge, base_.z * kBlockEdge};
  }

  /// Sets the miss bit of `key` when it lies in the cube; false (nothing done) otherwise.
  bool mark(const VoxelKey& key) {
    const std::uint32_t ux = static_cast<std::uint32_t>(key.x - base_cell_.x);
    const std::uint32_t uy = static_cast<std::uint32_t>(key.y - base_cell_.y);
    const std::uint32_t uz = static_cast<std::uint32_t>(key.z - base_cell_.z);
    if ((ux | uy | uz) >= kCells)
      return false;
    const std::uint32_t line =
        ((uz >> kBlockShift) * kBlocks + (uy >> kBlockShift)) * kBlocks + (ux >> kBlockShift);
    const std::uint32_t bit = (ux & 7u) | ((uy & 7u) << 3) | ((uz & 7u) << 6);
    words_[line * kMaskWords + (bit >> 6)] |= std::uint64_t(1) << (bit & 63);
    return true;
  }

  /// The cube's placement and bitmap as a value for the DDA loop: its fields live in registers
  /// (a VoxelKey stored elsewhere in the loop could alias the members, forcing reloads).
  struct Cursor {
    /// Cell index of the cube's minimum corner.
    VoxelKey base_cell;
    /// The bitmap.
    std::uint64_t* words;
    /// As NearFieldMarks::mark.
    bool mark(const VoxelKey& key) const {
      const std::uint32_t ux = static_cast<std::uint32_t>(key.x - base_cell.x);
      const std::uint32_t uy = static_cast<std::uint32_t>(key.y - base_cell.y);
      const std::uint32_t uz = static_cast<std::uint32_t>(key.z - base_cell.z);
      if ((ux | uy | uz) >= kCells)
        return false;
      const std::uint32_t line =
          ((uz >> kBlockShift) * kBlocks + (uy >> kBlockShift)) * kBlocks + (ux >> kBlockShift);
      const std::uint32_t bit = (ux & 7u) | ((uy & 7u) << 3) | ((uz & 7u) << 6);
      words[line * kMaskWords + (bit >> 6)] |= std::uint64_t(1) << (bit & 63);
      return true;
    }
  };
  /// The current placement as a Cursor (valid until center() is called again).
  Cursor cursor() { return {base_cell_, words_.data()}; }

  /// ORs every non-empty block of the cube into `marks` and empties the cube.
  void flushInto(SweepMarks& marks) {
    for (std::uint32_t line = 0; line < std::uint32_t(kBlocks) * kBlocks * kBlocks; ++line) {
      std::uint64_t* w = &words_[std::size_t(line) * kMaskWords];
      std::uint64_t any = 0;
      for (int i = 0; i < kMaskWords; ++i)
        any |= w[i];
      if (any == 0)
        continue;
      const BlockKey block{base_.x + std::int32_t(line % kBlocks),
                           base_.y + std::int32_t((line / kBlocks) % kBlocks),
                           base_.z + std::int32_t(line / (kBlocks * kBlocks))};
      std::uint64_t* miss = marks.at(block).miss.words;
      for (int i = 0; i < kMaskWords; ++i) {
        miss[i] |= w[i];
        w[i] = 0;
      }
    }
  }

 private:
  BlockKey base_;
  VoxelKey base_cell_;
  std::vector<std::uint64_t> words_;
};

}  // namespace pvgrid::detail
