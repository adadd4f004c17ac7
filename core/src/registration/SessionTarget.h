#pragma once
// Private to core/src/registration: the match target of a session made of the registered clouds
// of the previous stops, kept as one centroid per voxel of target_leaf_size, and the source
// cloud of a stop (its Hit points, cut to match_max_range).

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "VoxelIdTable.h"
#include "pvgrid/map/VoxelKey.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid::detail {

class StageTargets;

/// The Hit points of `cloud` with their distance from the beam's origin at most `max_range`
/// (0 = all), as a cloud of hits.
Cloud matchableHits(const Cloud& cloud, double max_range);

/// Sums of points per voxel of a leaf (in double, so a centroid is exact), voxels numbered in
/// the order they first get a point.
class VoxelSums {
 public:
  /// Voxels of `leaf` metres (> 0).
  explicit VoxelSums(double leaf) : inv_leaf_(1.0 / leaf) {}
  /// Room for `voxels` voxels without growing.
  void reserve(std::size_t voxels);
  /// Adds the finite point `p` to its voxel: the voxel's id, and true when it is new.
  std::pair<std::uint32_t, bool> add(const Eigen::Vector3f& p);
  /// Number of voxels.
  std::size_t size() const { return sums_.size(); }
  /// The centroid of voxel `v`.
  Eigen::Vector3f centroid(std::uint32_t v) const { return (sums_[v] / counts_[v]).cast<float>(); }
  /// Forgets every voxel.
  void clear();

 private:
  double inv_leaf_;
  VoxelIdTable ids_;
  std::vector<Eigen::Vector3d> sums_;
  std::vector<std::uint32_t> counts_;
};

/// One centroid per voxel of `leaf` of `points` (all points when leaf <= 0), in first-met order.
std::vector<Eigen::Vector3f> voxelCentroids(const std::vector<Eigen::Vector3f>& points,
                                            double leaf);

/// Points of many stops merged into one centroid per voxel.
class TargetAccumulator {
 public:
  /// Voxels of `leaf` metres (<= 0: every point is kept).
  explicit TargetAccumulator(double leaf = 0.02);
  ~TargetAccumulator();
  /// Adds points (world frame).
  void add(const std::vector<Eigen::Vector3f>& points);
  /// Forgets everything.
  void clear();
  /// The centroids as a cloud of hits (origins at 0).
  Cloud cloud() const;
  /// Number of voxels.
  std::size_t size() const { return voxels_.size(); }
  /// The leaf (<= 0: every point is kept).
  double leaf() const { return leaf_; }
  /// The matching targets of `leaves` (ascending, unique, all > 0; needs leaf() > 0): one
  /// centroid per voxel of each leaf of the next finer one's centroids, the finest of the
  /// centroids of cloud(). Kept across calls and updated where add() changed the centroids.
  StageTargets& stageTargets(const std::vector<double>& leaves);

 private:
  double leaf_;
  VoxelSums voxels_;
  std::vector<Eigen::Vector3f> raw_;  // leaf <= 0
  // Centroids changed since the stage targets were last updated.
  std::vector<std::uint32_t> pending_;
  std::vector<std::uint8_t> is_pending_;
  std::unique_ptr<StageTargets> stages_;
};

}  // namespace pvgrid::detail
