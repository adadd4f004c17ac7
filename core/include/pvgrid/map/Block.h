#pragma once
/// \file Block.h
/// One 8x8x8 block of the voxel grid, stored compactly: a 512-bit "observed" mask and the log-odds
/// of the observed cells only, in cell-offset order. Unknown cells cost one bit. Crisp
/// integration gives each block only a handful of distinct log-odds values (sums of two
/// constants, clamped), so a block normally keeps a palette of its distinct floats and one byte
/// per observed cell (the index of its value): a quarter of the memory of one float per cell,
/// bit-exact. A block whose cells take more than 255 distinct values (relaxed integration's
/// spread hits) switches for good to one float per cell. The cell arrays live in the grid's pools
/// (chunks of 64-byte multiples, no malloc per block).

#include <cstddef>
#include <cstdint>
#include <cstring>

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
  float logOdds(int offset) const { return valueAtRank(rankOf(offset)); }
  /// Log-odds of the observed cell of rank `rank` (0 <= rank < observedCount(), offset order).
  float valueAtRank(int rank) const { return raw_ ? data_[rank] : data_[codes()[rank]]; }
  /// Copies the log-odds of the observed cells, in offset order, to out[0, observedCount()).
  void copyValues(float* out) const;
  /// True when the block stores one float per cell (it once held more than 255 distinct
  /// values), false while it stores a palette and one byte per cell.
  bool storesRawValues() const { return raw_; }
  /// Palette entries (the distinct values stored so far; 0 in raw mode).
  int paletteSize() const { return raw_ ? 0 : palette_size_; }
  /// Object bytes plus the bytes of its cell array (the array lives in the grid's pool).
  std::size_t memoryBytes() const { return sizeof(Block) + sizeof(float) * capacity_; }

  /// Calls f(offset, log_odds) for each observed cell in offset order.
  template <class F>
  void forEachObserved(F&& f) const {
    int rank = 0;
    for (int w = 0; w < kMaskWords; ++w) {
      for (std::uint64_t bits = observed_.words[w]; bits != 0; bits &= bits - 1) {
        f(w * 64 + __builtin_ctzll(bits), valueAtRank(rank++));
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
  /// Palette mode: the cell codes, after the palette_size_ palette floats of data_.
  const std::uint8_t* codes() const {
    return reinterpret_cast<const std::uint8_t*>(data_ + palette_size_);
  }
  template <class Update>
  bool updateCoded(const BlockMask& touched, const BlockMask& merged, int new_count,
                   detail::CellArrayPool& pool, Update& update);
  template <class Update>
  void updateRaw(const BlockMask& touched, const BlockMask& merged, int new_count,
                 detail::CellArrayPool& pool, Update& update);
  /// Makes data_ hold at least `floats` floats; keeps the first `keep` floats.
  void reserve(int floats, int keep, detail::CellArrayPool& pool);
  /// Palette mode to raw mode, same values.
  void makeRaw(detail::CellArrayPool& pool);
  void refreshPrefix();

  BlockKey key_;
  std::uint16_t count_ = 0;
  /// Floats in data_'s chunk.
  std::uint16_t capacity_ = 0;
  std::uint16_t prefix_[kMaskWords] = {};
  /// Palette mode: entries at the front of data_ (codes follow); raw mode: unused.
  std::uint8_t palette_size_ = 0;
  bool raw_ = false;
  BlockMask observed_;
  /// Palette mode: palette_size_ floats, then count_ one-byte codes; raw mode: count_ floats.
  float* data_ = nullptr;
};

template <class Update>
void Block::update(const BlockMask& touched, detail::CellArrayPool& pool, Update&& update) {
  BlockMask merged = observed_;
  merged.unite(touched);
  const int new_count = merged.count();
  if (!raw_) {
    if (updateCoded(touched, merged, new_count, pool, update))
      return;
    makeRaw(pool);  // more than 255 distinct values: nothing was changed, redo it raw
  }
  updateRaw(touched, merged, new_count, pool, update);
}

template <class Update>
bool Block::updateCoded(const BlockMask& touched, const BlockMask& merged, int new_count,
                        detail::CellArrayPool& pool, Update& update) {
  float palette[256];
  int n_palette = palette_size_;
  if (n_palette > 0)
    std::memcpy(palette, data_, sizeof(float) * static_cast<std::size_t>(n_palette));
  std::uint8_t codes_out[kBlockCells];
  const std::uint8_t* codes_in = n_palette > 0 ? codes() : nullptr;
  // Most updated cells of a block get the same few values: remember the last one's code.
  std::uint32_t last_bits = 0;
  int last_code = -1;
  int src = 0;
  int dst = 0;
  for (int w = 0; w < kMaskWords; ++w) {
    const std::uint64_t old_bits = observed_.words[w];
    const std::uint64_t hit_bits = touched.words[w];
    for (std::uint64_t bits = merged.words[w]; bits != 0; bits &= bits - 1) {
      const int bit = __builtin_ctzll(bits);
      const std::uint64_t one = std::uint64_t(1) << bit;
      if (!(hit_bits & one)) {
        codes_out[dst++] = codes_in[src++];
        continue;
      }
      const float before = (old_bits & one) ? palette[codes_in[src++]] : 0.0f;
      const float after = update(w * 64 + bit, before);
      std::uint32_t after_bits;
      std::memcpy(&after_bits, &after, sizeof after_bits);
      if (after_bits != last_bits || last_code < 0) {
        // Values are compared by their bits: the stored float is exactly the computed one.
        last_code = -1;
        for (int i = 0; i < n_palette; ++i) {
          std::uint32_t entry;
          std::memcpy(&entry, &palette[i], sizeof entry);
          if (entry == after_bits) {
            last_code = i;
            break;
          }
        }
        if (last_code < 0) {
          if (n_palette == 255)
            return false;
          palette[n_palette] = after;
          last_code = n_palette++;
        }
        last_bits = after_bits;
      }
      codes_out[dst++] = static_cast<std::uint8_t>(last_code);
    }
  }
  reserve(n_palette + (new_count + 3) / 4, 0, pool);
  std::memcpy(data_, palette, sizeof(float) * static_cast<std::size_t>(n_palette));
  palette_size_ = static_cast<std::uint8_t>(n_palette);
  std::memcpy(reinterpret_cast<std::uint8_t*>(data_ + n_palette), codes_out,
              static_cast<std::size_t>(new_count));
  observed_ = merged;
  count_ = static_cast<std::uint16_t>(new_count);
  refreshPrefix();
  return true;
}

template <class Update>
void Block::updateRaw(const BlockMask& touched, const BlockMask& merged, int new_count,
                      detail::CellArrayPool& pool, Update& update) {
  reserve(new_count, count_, pool);
  // Merge in place from the back: a cell's new position is never before its old one.
  int src = count_ - 1;
  int dst = new_count - 1;
  float* v = data_;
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
