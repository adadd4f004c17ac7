#include "SessionTarget.h"

#include "StageTargets.h"
#include "VoxelIdTable.h"

#include <algorithm>
#include <cstdint>

namespace pvgrid::detail {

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

void VoxelSums::reserve(std::size_t voxels) {
  ids_.reserve(voxels);
  sums_.reserve(voxels);
  counts_.reserve(voxels);
}

std::pair<std::uint32_t, bool> VoxelSums::add(const Eigen::Vector3f& p) {
  const auto [id, inserted] = ids_.findOrInsert(leafVoxelOf(p, inv_leaf_));
  if (inserted) {
    sums_.push_back(p.cast<double>());
    counts_.push_back(1);
  } else {
    sums_[id] += p.cast<double>();
    ++counts_[id];
  }
  return {id, inserted};
}

void VoxelSums::clear() {
  ids_.clear();
  sums_.clear();
  counts_.clear();
}

std::vector<Eigen::Vector3f> voxelCentroids(const std::vector<Eigen::Vector3f>& points,
                                            double leaf) {
  if (leaf <= 0.0)
    return points;
  VoxelSums voxels(leaf);
  voxels.reserve(points.size() / 4 + 16);
  for (const Eigen::Vector3f& p : points) {
    if (p.allFinite())
      voxels.add(p);
  }
  std::vector<Eigen::Vector3f> out(voxels.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = voxels.centroid(static_cast<std::uint32_t>(i));
  return out;
}

TargetAccumulator::TargetAccumulator(double leaf) : leaf_(leaf), voxels_(leaf) {}

TargetAccumulator::~TargetAccumulator() = default;

void TargetAccumulator::add(const std::vector<Eigen::Vector3f>& points) {
  if (leaf_ <= 0.0) {
    raw_.insert(raw_.end(), points.begin(), points.end());
    return;
  }
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite())
      continue;
    const auto [id, inserted] = voxels_.add(p);
    if (inserted)
      is_pending_.push_back(0);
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
    for (std::size_t i = 0; i < voxels_.size(); ++i)
      stages_->set(static_cast<std::uint32_t>(i), voxels_.centroid(static_cast<std::uint32_t>(i)));
  } else {
    // In id order: voxels appear in the order voxelCentroids would meet them.
    std::sort(pending_.begin(), pending_.end());
    for (const std::uint32_t i : pending_) {
      is_pending_[i] = 0;
      stages_->set(i, voxels_.centroid(i));
    }
    pending_.clear();
  }
  stages_->commit();
  return *stages_;
}

void TargetAccumulator::clear() {
  voxels_.clear();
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
  out.reserve(voxels_.size());
  for (std::size_t i = 0; i < voxels_.size(); ++i)
    out.add(voxels_.centroid(static_cast<std::uint32_t>(i)), zero, BeamKind::Hit);
  return out;
}

}  // namespace pvgrid::detail
