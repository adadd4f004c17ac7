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

  /// As update(), for an update that depends only on a cell's class (its bit in `classes`) and
  /// its current log-odds: L' = update(classes.test(offset), L). In palette mode each distinct
  /// (class, value) pair is computed and looked up in the palette once per block (crisp
  /// integration: hit or miss, and a handful of values); the values and the palette are those
  /// update() gives.
  template <class Update>
  void updateByClass(const BlockMask& touched, const BlockMask& classes,
                     detail::CellArrayPool& pool, Update&& update);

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
  bool updateCodedByClass(const BlockMask& touched, const BlockMask& classes,
                          const BlockMask& merged, int new_count, detail::CellArrayPool& pool,
                          Update& update);
  /// Copies the palette (palette mode) to `palette`; its size.
  int copyPalette(float* palette) const {
    if (palette_size_ > 0)
      std::memcpy(palette, data_, sizeof(float) * static_cast<std::size_t>(palette_size_));
    return palette_size_;
  }
  /// Appends `after` to the palette unless it is there (compared by bits: the stored float is
  /// exactly the computed one); its code, or -1 when the palette is full.
  static int paletteCodeOf(float after, float* palette, int& n_palette);
  /// Stores the codes and the palette of an update in palette mode.
  void storeCoded(const float* palette, int n_palette, const std::uint8_t* codes_out,
                  const BlockMask& merged, int new_count, detail::CellArrayPool& pool);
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
  int n_palette = copyPalette(palette);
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
        last_code = paletteCodeOf(after, palette, n_palette);
        if (last_code < 0)
          return false;
        last_bits = after_bits;
      }
      codes_out[dst++] = static_cast<std::uint8_t>(last_code);
    }
  }
  storeCoded(palette, n_palette, codes_out, merged, new_count, pool);
  return true;
}

template <class Update>
void Block::updateByClass(const BlockMask& touched, const BlockMask& classes,
                          detail::CellArrayPool& pool, Update&& update) {
  BlockMask merged = observed_;
  merged.unite(touched);
  const int new_count = merged.count();
  if (!raw_) {
    if (updateCodedByClass(touched, classes, merged, new_count, pool, update))
      return;
    makeRaw(pool);  // more than 255 distinct values: nothing was changed, redo it raw
  }
  auto per_cell = [&](int offset, float l) { return update(classes.test(offset), l); };
  updateRaw(touched, merged, new_count, pool, per_cell);
}

inline int Block::paletteCodeOf(float after, float* palette, int& n_palette) {
  std::uint32_t after_bits;
  std::memcpy(&after_bits, &after, sizeof after_bits);
  for (int i = 0; i < n_palette; ++i) {
    std::uint32_t entry;
    std::memcpy(&entry, &palette[i], sizeof entry);
    if (entry == after_bits)
      return i;
  }
  if (n_palette == 255)
    return -1;
  palette[n_palette] = after;
  return n_palette++;
}

template <class Update>
bool Block::updateCodedByClass(const BlockMask& touched, const BlockMask& classes,
                               const BlockMask& merged, int new_count, detail::CellArrayPool& pool,
                               Update& update) {
  float palette[256];
  int n_palette = copyPalette(palette);
  std::uint8_t codes_out[kBlockCells];
  const std::uint8_t* codes_in = n_palette > 0 ? codes() : nullptr;
  // The new code of each (class, old code) pair, -1 until first needed; old code 256 stands for
  // an unknown cell (L = 0). Palette entries are added as the cells first need them, in offset
  // order, so the palette is the one update() builds.
  constexpr int kUnknown = 256;
  std::int16_t new_code[2][kUnknown + 1];
  std::memset(new_code, 0xff, sizeof new_code);
  int src = 0;
  int dst = 0;
  for (int w = 0; w < kMaskWords; ++w) {
    const std::uint64_t old_bits = observed_.words[w];
    const std::uint64_t touched_bits = touched.words[w];
    const std::uint64_t class_bits = classes.words[w];
    if (touched_bits == 0) {
      // No cell of these 64 is updated: their codes are copied as they are.
      const int n = __builtin_popcountll(old_bits);
      if (n > 0)
        std::memcpy(codes_out + dst, codes_in + src, static_cast<std::size_t>(n));
      src += n;
      dst += n;
      continue;
    }
    for (std::uint64_t bits = merged.words[w]; bits != 0; bits &= bits - 1) {
      const int bit = __builtin_ctzll(bits);
      const bool old = (old_bits >> bit) & 1u;
      const int code = old ? codes_in[src] : kUnknown;
      src += old;
      if (!((touched_bits >> bit) & 1u)) {
        codes_out[dst++] = static_cast<std::uint8_t>(code);
        continue;
      }
      const int c = static_cast<int>((class_bits >> bit) & 1u);
      int out = new_code[c][code];
      if (out < 0) {
        const float before = code == kUnknown ? 0.0f : palette[code];
        out = paletteCodeOf(update(c != 0, before), palette, n_palette);
        if (out < 0)
          return false;
        new_code[c][code] = static_cast<std::int16_t>(out);
      }
      codes_out[dst++] = static_cast<std::uint8_t>(out);
    }
  }
  storeCoded(palette, n_palette, codes_out, merged, new_count, pool);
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
