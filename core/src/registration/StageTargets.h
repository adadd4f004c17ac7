#pragma once
// Private to core/src/registration: the matching schedule's targets (one centroid per voxel of
// each stage's leaf, of the centroids of the next finer level), kept across the steps of a
// session and updated where the accumulated target changed instead of made again.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "VoxelIdTable.h"

namespace pvgrid::detail {

/// One level: centroids per voxel of `leaf` of inputs that are added, moved and removed by id.
/// Sums are kept in double, in which sums of float coordinates are exact (away from
/// coordinates within a micrometre of 0), so a centroid is the one voxelCentroids computes from
/// scratch; voxels are numbered in the order they first get an input.
class CentroidLevel {
 public:
  /// Voxels of `leaf` metres (> 0).
  explicit CentroidLevel(double leaf);
  /// The leaf.
  double leaf() const { return leaf_; }
  /// Input `id` is at `p` (added when new, moved otherwise).
  void set(std::uint32_t id, const Eigen::Vector3f& p);
  /// Input `id` is gone (nothing when unknown).
  void remove(std::uint32_t id);
  /// Recomputes the centroids of the voxels changed since the last commit; appends to
  /// `changed` the voxels whose centroid moved, appeared or vanished (ascending).
  void commit(std::vector<std::uint32_t>& changed);
  /// Number of voxels ever made (alive or not).
  std::size_t voxelCount() const { return counts_.size(); }
  /// True when voxel `v` holds an input.
  bool alive(std::uint32_t v) const { return counts_[v] > 0; }
  /// Centroid of voxel `v` (alive).
  const Eigen::Vector3f& centroid(std::uint32_t v) const { return centroids_[v]; }
  /// The centroids of the live voxels, in voxel order (as of the last commit).
  const std::vector<Eigen::Vector3f>& points();

 private:
  std::uint32_t voxelOf(const VoxelKey& key);
  void touch(std::uint32_t v);

  double leaf_;
  double inv_leaf_;
  // Inputs by id.
  std::vector<Eigen::Vector3f> inputs_;
  std::vector<std::uint32_t> voxel_of_input_;
  // The voxel of each key.
  VoxelIdTable ids_;
  // Voxels.
  std::vector<Eigen::Vector3d> sums_;
  std::vector<std::uint32_t> counts_;
  std::vector<Eigen::Vector3f> centroids_;
  std::vector<std::uint8_t> was_alive_;
  std::vector<std::uint8_t> dirty_;
  std::vector<std::uint32_t> dirty_list_;
  std::vector<Eigen::Vector3f> points_;
  bool points_stale_ = true;
};

/// The levels of a schedule's leaves (ascending), the finest fed by a TargetAccumulator's
/// centroids.
class StageTargets {
 public:
  /// Levels for `leaves` (ascending, unique, all > 0).
  explicit StageTargets(std::vector<double> leaves);
  /// The leaves.
  const std::vector<double>& leaves() const { return leaves_; }
  /// Input `id` of the finest level is at `p`; call commit() after the last change.
  void set(std::uint32_t id, const Eigen::Vector3f& p) { levels_.front().set(id, p); }
  /// Passes the changes through every level.
  void commit();
  /// The target of level `i` (as voxelCentroids of the level below, or of the inputs for 0).
  const std::vector<Eigen::Vector3f>& points(std::size_t i) { return levels_[i].points(); }

 private:
  std::vector<double> leaves_;
  std::vector<CentroidLevel> levels_;
  std::vector<std::uint32_t> changed_;
  std::vector<std::uint32_t> next_;
};

}  // namespace pvgrid::detail
