#include "pvgrid/map/Block.h"

#include <algorithm>

#include "CellArrayPool.h"

namespace pvgrid {

void Block::copyValues(float* out) const {
  if (raw_) {
    std::copy(data_, data_ + count_, out);
    return;
  }
  const std::uint8_t* c = codes();
  for (int i = 0; i < count_; ++i)
    out[i] = data_[c[i]];
}

void Block::reserve(int floats, int keep, detail::CellArrayPool& pool) {
  if (floats <= capacity_)
    return;
  // Grow in steps of 16 floats (64 bytes): little slack, and the pool recycles outgrown arrays.
  constexpr int kGranule = detail::CellArrayPool::kGranule;
  const int granules = (std::min(kBlockCells, floats) + kGranule - 1) / kGranule;
  float* data = pool.allocate(granules);
  if (data_ != nullptr) {
    std::copy(data_, data_ + keep, data);
    pool.release(data_, capacity_ / kGranule);
  }
  data_ = data;
  capacity_ = static_cast<std::uint16_t>(granules * kGranule);
}

void Block::makeRaw(detail::CellArrayPool& pool) {
  float values[kBlockCells];
  copyValues(values);
  reserve(count_, 0, pool);
  std::copy(values, values + count_, data_);
  raw_ = true;
  palette_size_ = 0;
}

void Block::storeCoded(const float* palette, int n_palette, const std::uint8_t* codes_out,
                       const BlockMask& merged, int new_count, detail::CellArrayPool& pool) {
  reserve(n_palette + (new_count + 3) / 4, 0, pool);
  std::memcpy(data_, palette, sizeof(float) * static_cast<std::size_t>(n_palette));
  palette_size_ = static_cast<std::uint8_t>(n_palette);
  std::memcpy(reinterpret_cast<std::uint8_t*>(data_ + n_palette), codes_out,
              static_cast<std::size_t>(new_count));
  observed_ = merged;
  count_ = static_cast<std::uint16_t>(new_count);
  refreshPrefix();
}

void Block::refreshPrefix() {
  int sum = 0;
  for (int w = 0; w < kMaskWords; ++w) {
    prefix_[w] = static_cast<std::uint16_t>(sum);
    sum += __builtin_popcountll(observed_.words[w]);
  }
}

}  // namespace pvgrid
