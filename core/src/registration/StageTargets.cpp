#include "StageTargets.h"

#include <algorithm>
#include <utility>

namespace pvgrid::detail {
namespace {

constexpr std::uint32_t kNoVoxel = ~std::uint32_t{0};

}  // namespace

CentroidLevel::CentroidLevel(double leaf) : leaf_(leaf), inv_leaf_(1.0 / leaf) {}

std::uint32_t CentroidLevel::voxelOf(const VoxelKey& key) {
  const auto [v, inserted] = ids_.findOrInsert(key);
  if (inserted) {
    sums_.push_back(Eigen::Vector3d::Zero());
    counts_.push_back(0);
    centroids_.push_back(Eigen::Vector3f::Zero());
    was_alive_.push_back(0);
    dirty_.push_back(0);
  }
  return v;
}

void CentroidLevel::touch(std::uint32_t v) {
  if (!dirty_[v]) {
    dirty_[v] = 1;
    dirty_list_.push_back(v);
  }
}

void CentroidLevel::set(std::uint32_t id, const Eigen::Vector3f& p) {
  if (id >= inputs_.size()) {
    inputs_.resize(id + 1, Eigen::Vector3f::Zero());
    voxel_of_input_.resize(id + 1, kNoVoxel);
  }
  remove(id);
  if (!p.allFinite())
    return;
  const std::uint32_t v = voxelOf(leafVoxelOf(p, inv_leaf_));
  sums_[v] += p.cast<double>();
  ++counts_[v];
  inputs_[id] = p;
  voxel_of_input_[id] = v;
  touch(v);
}

void CentroidLevel::remove(std::uint32_t id) {
  if (id >= voxel_of_input_.size() || voxel_of_input_[id] == kNoVoxel)
    return;
  const std::uint32_t v = voxel_of_input_[id];
  voxel_of_input_[id] = kNoVoxel;
  if (--counts_[v] == 0)
    sums_[v].setZero();
  else
    sums_[v] -= inputs_[id].cast<double>();
  touch(v);
}

void CentroidLevel::commit(std::vector<std::uint32_t>& changed) {
  std::sort(dirty_list_.begin(), dirty_list_.end());
  for (const std::uint32_t v : dirty_list_) {
    dirty_[v] = 0;
    const bool alive = counts_[v] > 0;
    Eigen::Vector3f c = Eigen::Vector3f::Zero();
    if (alive)
      c = (sums_[v] / static_cast<double>(counts_[v])).cast<float>();
    if (alive != (was_alive_[v] != 0) || (alive && c != centroids_[v])) {
      changed.push_back(v);
      points_stale_ = true;
    }
    centroids_[v] = c;
    was_alive_[v] = alive ? 1 : 0;
  }
  dirty_list_.clear();
}

const std::vector<Eigen::Vector3f>& CentroidLevel::points() {
  if (points_stale_) {
    points_.clear();
    for (std::uint32_t v = 0; v < counts_.size(); ++v)
      if (was_alive_[v])
        points_.push_back(centroids_[v]);
    points_stale_ = false;
  }
  return points_;
}

StageTargets::StageTargets(std::vector<double> leaves) : leaves_(std::move(leaves)) {
  for (const double leaf : leaves_)
    levels_.emplace_back(leaf);
}

void StageTargets::commit() {
  changed_.clear();
  levels_.front().commit(changed_);
  for (std::size_t i = 1; i < levels_.size(); ++i) {
    const CentroidLevel& below = levels_[i - 1];
    CentroidLevel& level = levels_[i];
    for (const std::uint32_t v : changed_) {
      if (below.alive(v))
        level.set(v, below.centroid(v));
      else
        level.remove(v);
    }
    next_.clear();
    level.commit(next_);
    std::swap(changed_, next_);
  }
}

}  // namespace pvgrid::detail
