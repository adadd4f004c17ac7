#include "SessionTarget.h"

#include "StageTargets.h"
#include "VoxelIdTable.h"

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
  VoxelIdTable ids;
  ids.reserve(points.size() / 2);
  std::vector<Eigen::Vector3d> sums;
  std::vector<std::uint32_t> counts;
  sums.reserve(points.size() / 4 + 16);
  counts.reserve(points.size() / 4 + 16);
  const double inv_leaf = 1.0 / leaf;
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite())
      continue;
    const auto [id, inserted] = ids.findOrInsert(voxelOf(p, inv_leaf));
    if (inserted) {
      sums.push_back(p.cast<double>());
      counts.push_back(1);
    } else {
      sums[id] += p.cast<double>();
      ++counts[id];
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
    const auto [id, inserted] = index_.findOrInsert(voxelOf(p, inv_leaf));
    if (inserted) {
      sums_.push_back(p.cast<double>());
      counts_.push_back(1);
      is_pending_.push_back(0);
    } else {
      sums_[id] += p.cast<double>();
      ++counts_[id];
    }
    if (stages_ && !is_pending_[id]) {
      is_pending_[id] = 1;
      pending_.push_back(id);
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
