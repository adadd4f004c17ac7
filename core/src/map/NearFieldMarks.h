#pragma once
/// \file NearFieldMarks.h
/// A dense miss bitmap of the cube of cells around the sensor, where most ray steps of a sweep
/// happen (neighbouring beams cross the same cells there). Marking a cell is pure arithmetic (no
/// hash lookup, no dependent loads), so the DDA loop stays call-free. The bit of the cell at
/// (x, y, z) relative to the cube's corner is x | y << 8 | z << 16: a row of 256 cells along x
/// is 32 bytes, and the DDA loops compute the bit number from their packed keys in one to seven
/// vector instructions (BatchTrace.cpp, NearTrace.cpp). Cells outside the cube go to the hashed
/// SweepMarks. Private to the map code.

#include <algorithm>
#include <cstdint>

#include "SweepMarks.h"
#include "ZeroedPages.h"

namespace pvgrid::detail {

/// The near-field bitmap of one thread.
class NearFieldMarks {
 public:
  /// Blocks per axis of the cube (cells per axis = 8 times this).
  static constexpr int kBlocks = 32;
  /// Cells per axis of the cube.
  static constexpr std::uint32_t kCells = kBlocks * kBlockEdge;

  /// Words per row of cells along x.
  static constexpr std::uint32_t kRowWords = kCells / 64;
  /// Words of the bitmap (2 MiB).
  static constexpr std::uint32_t kWords = kCells * kCells * kRowWords;
  /// A scratch word after the bitmap that a branch-free marking loop may OR into for lanes that
  /// mark nothing (never read; flushInto clears it).
  static constexpr std::uint32_t kScratchWord = kWords;

  /// The bit number of the cell (ux, uy, uz) relative to the cube's corner, each below kCells.
  static std::uint32_t bitOf(std::uint32_t ux, std::uint32_t uy, std::uint32_t uz) {
    return ux | (uy << 8) | (uz << 16);
  }

  NearFieldMarks() : words_(ZeroedPages::take(kWords + 8)) {}
  /// Gives the bitmap back for the next grid unless marks may be left in it.
  ~NearFieldMarks() {
    if (!dirty_)
      ZeroedPages::giveBack(std::move(words_));
  }
  NearFieldMarks(NearFieldMarks&&) noexcept = default;
  NearFieldMarks& operator=(NearFieldMarks&&) noexcept = default;

  /// Centres the cube on cell `center`, block-aligned, and empties it if a sweep left marks in
  /// it (an exception between marking and flushInto).
  void center(const VoxelKey& center) {
    if (dirty_) {
      std::fill(words_.data(), words_.data() + kWords + 1, std::uint64_t(0));
      dirty_ = false;
    }
    const std::int32_t half = kBlocks / 2;
    base_ = {(center.x >> kBlockShift) - half, (center.y >> kBlockShift) - half,
             (center.z >> kBlockShift) - half};
    base_cell_ = {base_.x * kBlockEdge, base_.y * kBlockEdge, base_.z * kBlockEdge};
  }

  /// The cube's placement and bitmap as a value for the DDA loop: its fields live in registers
  /// (a VoxelKey stored elsewhere in the loop could alias the members, forcing reloads).
  struct Cursor {
    /// Cell index of the cube's minimum corner.
    VoxelKey base_cell;
    /// The bitmap.
    std::uint64_t* words;
    /// Sets the miss bit of `key` when it lies in the cube; false (nothing done) otherwise.
    bool mark(const VoxelKey& key) const {
      // Differences taken unsigned: keys and the cube at opposite ends of the grid would
      // overflow int32 (the wrapped value is out of the cube either way).
      const std::uint32_t ux =
          static_cast<std::uint32_t>(key.x) - static_cast<std::uint32_t>(base_cell.x);
      const std::uint32_t uy =
          static_cast<std::uint32_t>(key.y) - static_cast<std::uint32_t>(base_cell.y);
      const std::uint32_t uz =
          static_cast<std::uint32_t>(key.z) - static_cast<std::uint32_t>(base_cell.z);
      if ((ux | uy | uz) >= kCells)
        return false;
      const std::uint32_t bit = bitOf(ux, uy, uz);
      words[bit >> 6] |= std::uint64_t(1) << (bit & 63);
      return true;
    }
  };
  /// The current placement as a Cursor (valid until center() is called again).
  Cursor cursor() {
    dirty_ = true;
    return {base_cell_, words_.data()};
  }

  /// ORs every non-empty block of the cube into `marks` and empties the cube: per row of
  /// blocks, the union of its 64 cell rows tells which blocks hold marks; their bytes are then
  /// gathered into the blocks' masks (bit (x & 7) | (y & 7) << 3 | (z & 7) << 6).
  void flushInto(SweepMarks& marks) {
    constexpr std::uint32_t kUsedWords = kRowWords;
    for (std::int32_t bz = 0; bz < kBlocks; ++bz) {
      for (std::int32_t by = 0; by < kBlocks; ++by) {
        std::uint64_t* rows[kBlockEdge][kBlockEdge];
        std::uint64_t any[kUsedWords] = {};
        for (int z = 0; z < kBlockEdge; ++z) {
          for (int y = 0; y < kBlockEdge; ++y) {
            std::uint64_t* row = &words_.data()[bitOf(0, std::uint32_t(by * kBlockEdge + y),
                                                      std::uint32_t(bz * kBlockEdge + z)) >>
                                                6];
            rows[z][y] = row;
            for (std::uint32_t w = 0; w < kUsedWords; ++w)
              any[w] |= row[w];
          }
        }
        std::uint64_t all = 0;
        for (std::uint32_t w = 0; w < kUsedWords; ++w)
          all |= any[w];
        if (all == 0)
          continue;
        for (std::uint32_t w = 0; w < kUsedWords; ++w) {
          for (std::uint64_t bytes = any[w]; bytes != 0;) {
            const int byte = __builtin_ctzll(bytes) >> 3;
            bytes &= ~(std::uint64_t(0xff) << (8 * byte));
            const std::int32_t bx = std::int32_t(w * 8 + byte);
            std::uint64_t* miss = marks.at({base_.x + bx, base_.y + by, base_.z + bz}).miss.words;
            for (int z = 0; z < kBlockEdge; ++z) {
              std::uint64_t word = 0;
              for (int y = 0; y < kBlockEdge; ++y)
                word |= ((rows[z][y][w] >> (8 * byte)) & 0xff) << (8 * y);
              miss[z] |= word;
            }
          }
        }
        for (int z = 0; z < kBlockEdge; ++z) {
          for (int y = 0; y < kBlockEdge; ++y) {
            for (std::uint32_t w = 0; w < kUsedWords; ++w)
              rows[z][y][w] = 0;
          }
        }
      }
    }
    words_.data()[kScratchWord] = 0;
    dirty_ = false;
  }

 private:
  BlockKey base_;
  VoxelKey base_cell_;
  ZeroedPages words_;
  /// True from the first cursor() until the cube is flushed (the bitmap may hold marks).
  bool dirty_ = false;
};

}  // namespace pvgrid::detail
