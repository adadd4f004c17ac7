#include "StageTargets.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pvgrid::detail {
namespace {

constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};
constexpr std::uint32_t kNoVoxel = ~std::uint32_t{0};

}  // namespace

CentroidLevel::CentroidLevel(double leaf)
    : leaf_(leaf), inv_leaf_(1.0 / leaf), keys_(64, kEmptyKey), slots_(64, 0) {}

std::uint64_t CentroidLevel::keyOf(const Eigen::Vector3f& p) const {
  // As voxelCentroids: 21 bits per axis.
  const auto axis = [&](float v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v * inv_leaf_)) +
                                      (1 << 20)) &
           0x1FFFFF;
  };
  return axis(p.x()) | (axis(p.y()) << 21) | (axis(p.z()) << 42);
}

void CentroidLevel::grow() {
  std::vector<std::uint64_t> keys(keys_.size() * 2, kEmptyKey);
  std::vector<std::uint32_t> slots(keys.size(), 0);
  const std::size_t mask = keys.size() - 1;
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (keys_[i] == kEmptyKey)
      continue;
    std::size_t h = (keys_[i] * 0x9E3779B97F4A7C15ull) >> 20 & mask;
    while (keys[h] != kEmptyKey)
      h = (h + 1) & mask;
    keys[h] = keys_[i];
    slots[h] = slots_[i];
  }
  keys_ = std::move(keys);
  slots_ = std::move(slots);
}

std::uint32_t CentroidLevel::voxelOf(std::uint64_t key) {
  if (2 * (used_ + 1) > keys_.size())
    grow();
  const std::size_t mask = keys_.size() - 1;
  std::size_t h = (key * 0x9E3779B97F4A7C15ull) >> 20 & mask;
  while (keys_[h] != kEmptyKey && keys_[h] != key)
    h = (h + 1) & mask;
  if (keys_[h] == kEmptyKey) {
    keys_[h] = key;
    slots_[h] = static_cast<std::uint32_t>(counts_.size());
    ++used_;
    sums_.push_back(Eigen::Vector3d::Zero());
    counts_.push_back(0);
    centroids_.push_back(Eigen::Vector3f::Zero());
    was_alive_.push_back(0);
    dirty_.push_back(0);
  }
  return slots_[h];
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
  const std::uint32_t v = voxelOf(keyOf(p));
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
