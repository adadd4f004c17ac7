#pragma once
/// \file GridSampler.h
/// Private: reads cells of a VoxelGrid for interpolation, remembering the last block so that the
/// eight corners of one sample usually cost one hash lookup.

#include <cstdint>

#include "TrilinearStencil.h"
#include "pvgrid/analysis/Sampling.h"
#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid::detail {

/// Cell reader with a one-block cache; not thread-safe (one per thread).
class GridSampler {
 public:
  /// Reads `grid`, which must outlive the sampler and not change meanwhile.
  explicit GridSampler(const VoxelGrid& grid)
      : grid_(grid), inv_resolution_(1.0 / grid.resolution()), tau_(grid.options().tau) {}

  /// Probability of a cell (0.5 when unknown); `unknown` tells which.
  double cellProbability(const VoxelKey& key, bool& unknown) {
    const BlockKey bk = blockKeyOf(key);
    if (!has_block_ || bk != block_key_) {
      block_ = grid_.findBlock(bk);
      block_key_ = bk;
      has_block_ = true;
    }
    const int offset = cellOffsetInBlock(key);
    if (block_ == nullptr || !block_->isObserved(offset)) {
      unknown = true;
      return 0.5;
    }
    unknown = false;
    return probabilityOf(block_->logOdds(offset), tau_);
  }

  /// Trilinear sample at `p`, as sampleTrilinear(grid, p, mode).
  ProbabilitySample sample(const Eigen::Vector3d& p, UnknownHandling mode) {
    ProbabilitySample s;
    const Eigen::Vector3d f = p * inv_resolution_ - Eigen::Vector3d::Constant(0.5);
    if (!f.allFinite() || (f.array().abs() > kMaxCellIndex - 2).any()) {
      s.masked = mode == UnknownHandling::Masked;
      return s;
    }
    s.inside = true;
    s.probability = 0.0;
    s.unknown_weight = 0.0;
    forEachCorner(openAxis(f.x()), openAxis(f.y()), openAxis(f.z()),
                  [&](std::int64_t i, std::int64_t j, std::int64_t k, double w) {
                    bool unknown = false;
                    const VoxelKey key{static_cast<std::int32_t>(i), static_cast<std::int32_t>(j),
                                       static_cast<std::int32_t>(k)};
                    s.probability += w * cellProbability(key, unknown);
                    if (unknown)
                      s.unknown_weight += w;
                  });
    s.masked = mode == UnknownHandling::Masked && s.unknown_weight > 0.0;
    return s;
  }

 private:
  const VoxelGrid& grid_;
  double inv_resolution_;
  double tau_;
  const Block* block_ = nullptr;
  BlockKey block_key_;
  bool has_block_ = false;
};

}  // namespace pvgrid::detail
