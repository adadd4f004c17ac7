#include "SessionTarget.h"

#include <cmath>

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
  TargetAccumulator accumulator(leaf);
  accumulator.add(points);
  return accumulator.cloud().points;
}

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
    } else {
      sums_[it->second] += p.cast<double>();
      ++counts_[it->second];
    }
  }
}

void TargetAccumulator::clear() {
  index_.clear();
  sums_.clear();
  counts_.clear();
  raw_.clear();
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
