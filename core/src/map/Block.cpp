#include "pvgrid/map/Block.h"

#include <algorithm>

namespace pvgrid {

void Block::reserve(int cells) {
  if (cells <= capacity_)
    return;
  // Grow in steps of 16 cells (64 bytes): little slack, few reallocations per sweep.
  const int capacity = std::min(kBlockCells, (cells + 15) & ~15);
  std::unique_ptr<float[]> values(new float[capacity]);
  std::copy(values_.get(), values_.get() + count_, values.get());
  values_ = std::move(values);
  capacity_ = static_cast<std::uint16_t>(capacity);
}

void Block::refreshPrefix() {
  int sum = 0;
  for (int w = 0; w < kMaskWords; ++w) {
    prefix_[w] = static_cast<std::uint16_t>(sum);
    sum += __builtin_popcountll(observed_.words[w]);
  }
}

}  // namespace pvgrid
