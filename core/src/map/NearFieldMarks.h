#pragma once
/// \file NearFieldMarks.h
/// A dense miss bitmap (and a hit bitmap for crisp beams' end cells) of the cube of cells around
/// the sensor, where most ray steps of a sweep happen (neighbouring beams cross the same cells
/// there). Marking a cell is pure arithmetic (no hash lookup, no dependent loads), so the DDA loop
/// stays call-free. The bit of the cell at (x, y, z) relative to the cube's corner is x | y << 8 |
/// z << 16: a row of 256 cells along x is 32 bytes, and the DDA loops compute the bit number from
/// their packed keys in one to seven vector instructions (BatchTrace.cpp, NearTrace.cpp). Cells
/// outside the cube go to the hashed SweepMarks. Private to the map code.

#include <algorithm>
#include <cstdint>
#include <iterator>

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

  /// The offset `u` of `key` from the cube's corner `base_cell`; false when it lies outside.
  static bool offsetOf(const VoxelKey& base_cell, const VoxelKey& key, std::uint32_t (&u)[3]) {
    // Differences taken unsigned: keys and the cube at opposite ends of the grid would overflow
    // int32 (the wrapped value is out of the cube either way).
    u[0] = static_cast<std::uint32_t>(key.x) - static_cast<std::uint32_t>(base_cell.x);
    u[1] = static_cast<std::uint32_t>(key.y) - static_cast<std::uint32_t>(base_cell.y);
    u[2] = static_cast<std::uint32_t>(key.z) - static_cast<std::uint32_t>(base_cell.z);
    return (u[0] | u[1] | u[2]) < kCells;
  }

  NearFieldMarks() : words_(ZeroedPages::take(kWords + 8)), hits_(ZeroedPages::take(kWords)) {}
  /// Gives the bitmaps back for the next grid unless marks may be left in them.
  ~NearFieldMarks() {
    if (!dirty_) {
      ZeroedPages::giveBack(std::move(words_));
      ZeroedPages::giveBack(std::move(hits_));
    }
  }
  NearFieldMarks(NearFieldMarks&&) noexcept = default;
  NearFieldMarks& operator=(NearFieldMarks&&) noexcept = default;

  /// Centres the cube on cell `center`, block-aligned, and empties it if a sweep left marks in
  /// it (an exception between marking and flushInto).
  void center(const VoxelKey& center) {
    if (dirty_) {
      std::fill(words_.data(), words_.data() + kWords + 1, std::uint64_t(0));
      std::fill(hits_.data(), hits_.data() + kWords, std::uint64_t(0));
      std::fill(std::begin(hit_rows_), std::end(hit_rows_), std::uint64_t(0));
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
      std::uint32_t u[3];
      if (!offsetOf(base_cell, key, u))
        return false;
      const std::uint32_t bit = bitOf(u[0], u[1], u[2]);
      words[bit >> 6] |= std::uint64_t(1) << (bit & 63);
      return true;
    }
  };
  /// The current placement as a Cursor (valid until center() is called again).
  Cursor cursor() {
    dirty_ = true;
    return {base_cell_, words_.data()};
  }

  /// Sets the hit bit of `key` when it lies in the cube (a crisp beam's end cell: a bit OR
  /// instead of a hashed block's lookup per beam); false (nothing done) otherwise.
  bool markHit(const VoxelKey& key) {
    std::uint32_t u[3];
    if (!offsetOf(base_cell_, key, u))
      return false;
    const std::uint32_t bit = bitOf(u[0], u[1], u[2]);
    hits_.data()[bit >> 6] |= std::uint64_t(1) << (bit & 63);
    const std::uint32_t row = (u[1] >> kBlockShift) | ((u[2] >> kBlockShift) << kRowShift);
    hit_rows_[row >> 6] |= std::uint64_t(1) << (row & 63);
    dirty_ = true;
    return true;
  }

  /// ORs every non-empty block of the cube's miss bitmap, and of its hit bitmap when hits were
  /// marked, into `marks` and empties the cube.
  void flushInto(SweepMarks& marks) {
    flushBitmap(words_.data(), &MarkBlock::miss, nullptr, marks);
    flushBitmap(hits_.data(), &MarkBlock::hit, hit_rows_, marks);
    words_.data()[kScratchWord] = 0;
    std::fill(std::begin(hit_rows_), std::end(hit_rows_), std::uint64_t(0));
    dirty_ = false;
  }

 private:
  /// Rows of blocks along x: row by | bz << kRowShift.
  static constexpr int kRowShift = 5;
  static_assert(kBlocks == 1 << kRowShift, "a row number holds by and bz");

  /// ORs every non-empty block of `bitmap` into mask `mask` of its block in `marks` and empties
  /// the bitmap: per row of blocks (those set in `rows_used`, or all when it is null), the union
  /// of its 64 cell rows tells which blocks hold marks; their bytes are then gathered into the
  /// blocks' masks (bit (x & 7) | (y & 7) << 3 | (z & 7) << 6).
  void flushBitmap(std::uint64_t* bitmap, BlockMask MarkBlock::*mask,
                   const std::uint64_t* rows_used, SweepMarks& marks) {
    constexpr std::uint32_t kUsedWords = kRowWords;
    for (std::int32_t bz = 0; bz < kBlocks; ++bz) {
      for (std::int32_t by = 0; by < kBlocks; ++by) {
        const std::uint32_t row_number = std::uint32_t(by) | (std::uint32_t(bz) << kRowShift);
        if (rows_used != nullptr && (rows_used[row_number >> 6] >> (row_number & 63) & 1) == 0)
          continue;
        std::uint64_t* rows[kBlockEdge][kBlockEdge];
        std::uint64_t any[kUsedWords] = {};
        for (int z = 0; z < kBlockEdge; ++z) {
          for (int y = 0; y < kBlockEdge; ++y) {
            std::uint64_t* row = &bitmap[bitOf(0, std::uint32_t(by * kBlockEdge + y),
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
            std::uint64_t* out = (marks.at({base_.x + bx, base_.y + by, base_.z + bz}).*mask).words;
            for (int z = 0; z < kBlockEdge; ++z) {
              std::uint64_t word = 0;
              for (int y = 0; y < kBlockEdge; ++y)
                word |= ((rows[z][y][w] >> (8 * byte)) & 0xff) << (8 * y);
              out[z] |= word;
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
  }

  BlockKey base_;
  VoxelKey base_cell_;
  ZeroedPages words_;
  /// The hit bitmap (markHit), laid out as words_.
  ZeroedPages hits_;
  /// The rows of blocks along x (by | bz << kRowShift) in which markHit set a bit.
  std::uint64_t hit_rows_[kBlocks * kBlocks / 64] = {};
  /// True from the first cursor() until the cube is flushed (the bitmap may hold marks).
  bool dirty_ = false;
};

}  // namespace pvgrid::detail
