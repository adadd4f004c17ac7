#include "pvgrid/map/Block.h"

#include <algorithm>

#include "CellArrayPool.h"

namespace pvgrid {

void Block::reserve(int cells, detail::CellArrayPool& pool) {
  if (cells <= capacity_)
    return;
  // Grow in steps of 16 cells (64 bytes): little slack, and the pool recycles outgrown arrays.
  constexpr int kGranule = detail::CellArrayPool::kGranule;
  const int granules = (std::min(kBlockCells, cells) + kGranule - 1) / kGranule;
  float* values = pool.allocate(granules);
  if (values_ != nullptr) {
    std::copy(values_, values_ + count_, values);
    pool.release(values_, capacity_ / kGranule);
  }
  values_ = values;
  capacity_ = static_cast<std::uint16_t>(granules * kGranule);
}

void Block::refreshPrefix() {
  int sum = 0;
  for (int w = 0; w < kMaskWords; ++w) {
    prefix_[w] = static_cast<std::uint16_t>(sum);
    sum += __builtin_popcountll(observed_.words[w]);
  }
}

}  // namespace pvgrid
