#include "SessionTarget.h"

#include "StageTargets.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pvgrid::detail {
namespace {

VoxelKey voxelOf(const Eigen::Vector3f& p, double inv_leaf) {
  return {static_cast<std::int32_t>(std::floor(p.x() * inv_leaf)),
          static_cast<std::int32_t>(std::floor(p.y() * inv_leaf)),
          static_cast<std::int32_t>(std::floor(p.z() * inv_leaf))};
}

}  // namespace

Cloud matchableHits(const Cloud& cloud, double max_range) {
  Cloud hits;
  hits.reserve(cloud.size());
  const double max_squared = max_range * max_range;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kinds[i] != BeamKind::Hit)
      continue;
    if (max_range > 0.0 && (cloud.points[i] - cloud.origins[i]).squaredNorm() > max_squared)
      continue;
    hits.add(cloud.points[i], cloud.origins[i], BeamKind::Hit);
  }
  return hits;
}

std::vector<Eigen::Vector3f> voxelCentroids(const std::vector<Eigen::Vector3f>& points,
                                            double leaf) {
  if (leaf <= 0.0)
    return points;
  // Open addressing on the packed voxel key (21 bits per axis: +-1e6 voxels, far beyond any
  // laser's range): several times faster than std::unordered_map on the matcher's clouds.
  std::size_t capacity = 64;
  while (capacity < 2 * points.size())
    capacity *= 2;
  const std::size_t mask = capacity - 1;
  constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  std::vector<std::uint64_t> keys(capacity, kEmpty);
  std::vector<std::uint32_t> slots(capacity);
  std::vector<Eigen::Vector3d> sums;
  std::vector<std::uint32_t> counts;
  sums.reserve(points.size() / 4 + 16);
  counts.reserve(points.size() / 4 + 16);
  const double inv_leaf = 1.0 / leaf;
  const auto axis = [&](float v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v * inv_leaf)) +
                                      (1 << 20)) &
           0x1FFFFF;
  };
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite())
      continue;
    const std::uint64_t key = axis(p.x()) | (axis(p.y()) << 21) | (axis(p.z()) << 42);
    std::size_t h = (key * 0x9E3779B97F4A7C15ull) >> 20 & mask;
    while (keys[h] != kEmpty && keys[h] != key)
      h = (h + 1) & mask;
    if (keys[h] == kEmpty) {
      keys[h] = key;
      slots[h] = static_cast<std::uint32_t>(sums.size());
      sums.push_back(p.cast<double>());
      counts.push_back(1);
    } else {
      sums[slots[h]] += p.cast<double>();
      ++counts[slots[h]];
    }
  }
  std::vector<Eigen::Vector3f> out(sums.size());
  for (std::size_t i = 0; i < sums.size(); ++i)
    out[i] = (sums[i] / counts[i]).cast<float>();
  return out;
}

TargetAccumulator::TargetAccumulator(double leaf) : leaf_(leaf) {}

TargetAccumulator::~TargetAccumulator() = default;

void TargetAccumulator::add(const std::vector<Eigen::Vector3f>& points) {
  if (leaf_ <= 0.0) {
    raw_.insert(raw_.end(), points.begin(), points.end());
    return;
  }
  const double inv_leaf = 1.0 / leaf_;
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite())
      continue;
    const auto [it, inserted] = index_.emplace(voxelOf(p, inv_leaf), sums_.size());
    if (inserted) {
      sums_.push_back(p.cast<double>());
      counts_.push_back(1);
      is_pending_.push_back(0);
    } else {
      sums_[it->second] += p.cast<double>();
      ++counts_[it->second];
    }
    if (stages_ && !is_pending_[it->second]) {
      is_pending_[it->second] = 1;
      pending_.push_back(static_cast<std::uint32_t>(it->second));
    }
  }
}

StageTargets& TargetAccumulator::stageTargets(const std::vector<double>& leaves) {
  if (!stages_ || stages_->leaves() != leaves) {
    stages_ = std::make_unique<StageTargets>(leaves);
    pending_.clear();
    std::fill(is_pending_.begin(), is_pending_.end(), std::uint8_t{0});
    for (std::size_t i = 0; i < sums_.size(); ++i)
      stages_->set(static_cast<std::uint32_t>(i), (sums_[i] / counts_[i]).cast<float>());
  } else {
    // In id order: voxels appear in the order voxelCentroids would meet them.
    std::sort(pending_.begin(), pending_.end());
    for (const std::uint32_t i : pending_) {
      is_pending_[i] = 0;
      stages_->set(i, (sums_[i] / counts_[i]).cast<float>());
    }
    pending_.clear();
  }
  stages_->commit();
  return *stages_;
}

void TargetAccumulator::clear() {
  index_.clear();
  sums_.clear();
  counts_.clear();
  raw_.clear();
  pending_.clear();
  is_pending_.clear();
  stages_.reset();
}

Cloud TargetAccumulator::cloud() const {
  Cloud out;
  const Eigen::Vector3f zero = Eigen::Vector3f::Zero();
  if (leaf_ <= 0.0) {
    out.reserve(raw_.size());
    for (const Eigen::Vector3f& p : raw_)
      out.add(p, zero, BeamKind::Hit);
    return out;
  }
  out.reserve(sums_.size());
  for (std::size_t i = 0; i < sums_.size(); ++i)
    out.add((sums_[i] / counts_[i]).cast<float>(), zero, BeamKind::Hit);
  return out;
}

}  // namespace pvgrid::detail
