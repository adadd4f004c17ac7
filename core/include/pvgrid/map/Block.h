#pragma once
/// \file Block.h
/// One 8x8x8 block of the voxel grid, stored compactly: a 512-bit "observed" mask and the float
/// log-odds of the observed cells only, in cell-offset order. Unknown cells cost one bit. The
/// cell arrays live in the grid's pools (chunks of 64-byte multiples, no malloc per block).

#include <cstddef>
#include <cstdint>

#include "pvgrid/map/VoxelKey.h"

namespace pvgrid {

namespace detail {
class CellArrayPool;
}  // namespace detail

/// Number of 64-bit words of a per-block cell mask.
inline constexpr int kMaskWords = kBlockCells / 64;

/// A 512-bit set of cells of one block (bit = cell offset, see cellOffsetInBlock).
struct BlockMask {
  /// The bits, word w holding offsets 64 w to 64 w + 63.
  std::uint64_t words[kMaskWords] = {};

  /// Sets the bit of `offset`.
  void set(int offset) { words[offset >> 6] |= std::uint64_t(1) << (offset & 63); }
  /// True when the bit of `offset` is set.
  bool test(int offset) const { return (words[offset >> 6] >> (offset & 63)) & 1u; }
  /// True when no bit is set.
  bool none() const {
    std::uint64_t any = 0;
    for (std::uint64_t w : words)
      any |= w;
    return any == 0;
  }
  /// Number of set bits.
  int count() const {
    int n = 0;
    for (std::uint64_t w : words)
      n += __builtin_popcountll(w);
    return n;
  }
  /// Adds all bits of `other`.
  void unite(const BlockMask& other) {
    for (int w = 0; w < kMaskWords; ++w)
      words[w] |= other.words[w];
  }
};

/// The cells of one block: which are observed, and the log-odds L of each observed cell.
class Block {
 public:
  /// An empty block (no cell observed) at `key`.
  explicit Block(const BlockKey& key = {}) : key_(key) {}
  Block(Block&&) noexcept = default;
  Block& operator=(Block&&) noexcept = default;
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;

  /// Index of the block (cell index / 8, rounded down).
  const BlockKey& key() const { return key_; }
  /// The observed-cell mask.
  const BlockMask& observed() const { return observed_; }
  /// True when the cell at `offset` has been observed at least once.
  bool isObserved(int offset) const { return observed_.test(offset); }
  /// Number of observed cells.
  int observedCount() const { return count_; }
  /// Log-odds of an observed cell (undefined for an unknown one).
  float logOdds(int offset) const { return values_[rankOf(offset)]; }
  /// Log-odds of the observed cells in offset order.
  const float* values() const { return values_; }
  /// Object bytes plus the bytes of its cell array (the array lives in the grid's pool).
  std::size_t memoryBytes() const { return sizeof(Block) + sizeof(float) * capacity_; }

  /// Calls f(offset, log_odds) for each observed cell in offset order.
  template <class F>
  void forEachObserved(F&& f) const {
    int rank = 0;
    for (int w = 0; w < kMaskWords; ++w) {
      for (std::uint64_t bits = observed_.words[w]; bits != 0; bits &= bits - 1) {
        f(w * 64 + __builtin_ctzll(bits), values_[rank++]);
      }
    }
  }

  /// Updates the cells of `touched`: each gets L' = update(offset, L), where L is its current
  /// log-odds or 0 when it was unknown; afterwards all of them are observed. A larger cell array
  /// is taken from `pool` (the old one is returned to it).
  template <class Update>
  void update(const BlockMask& touched, detail::CellArrayPool& pool, Update&& update);

 private:
  int rankOf(int offset) const {
    const int w = offset >> 6;
    const std::uint64_t below = (std::uint64_t(1) << (offset & 63)) - 1;
    return prefix_[w] + __builtin_popcountll(observed_.words[w] & below);
  }
  void reserve(int cells, detail::CellArrayPool& pool);
  void refreshPrefix();

  BlockKey key_;
  std::uint16_t count_ = 0;
  std::uint16_t capacity_ = 0;
  std::uint16_t prefix_[kMaskWords] = {};
  BlockMask observed_;
  float* values_ = nullptr;
};

template <class Update>
void Block::update(const BlockMask& touched, detail::CellArrayPool& pool, Update&& update) {
  BlockMask merged = observed_;
  merged.unite(touched);
  const int new_count = merged.count();
  reserve(new_count, pool);
  // Merge in place from the back: a cell's new position is never before its old one.
  int src = count_ - 1;
  int dst = new_count - 1;
  float* v = values_;
  for (int w = kMaskWords - 1; w >= 0; --w) {
    const std::uint64_t old_bits = observed_.words[w];
    const std::uint64_t hit_bits = touched.words[w];
    for (std::uint64_t bits = merged.words[w]; bits != 0;) {
      const int bit = 63 - __builtin_clzll(bits);
      bits &= ~(std::uint64_t(1) << bit);
      const std::uint64_t one = std::uint64_t(1) << bit;
      float value = (old_bits & one) ? v[src--] : 0.0f;
      if (hit_bits & one)
        value = update(w * 64 + bit, value);
      v[dst--] = value;
    }
  }
  observed_ = merged;
  count_ = static_cast<std::uint16_t>(new_count);
  refreshPrefix();
}

}  // namespace pvgrid
