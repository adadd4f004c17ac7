#pragma once
// Private to core/src/registration: the PCL side of ScanMatcher.h and the matcher's own
// Gauss-Newton solver. Only the ScanMatcher*.cpp and Session*.cpp files include this header; it
// must never reach a public header.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "PointKdTree.h"
#include "pvgrid/registration/ScanMatcher.h"

namespace pvgrid::detail {

using PclCloud = pcl::PointCloud<pcl::PointXYZ>;
using PclNormalCloud = pcl::PointCloud<pcl::PointNormal>;

/// The nearest-neighbour search of the matcher, with the part of PCL's KdTreeFLANN interface
/// that the match evaluation uses (PointKdTree underneath: no OpenMP region per query).
class SearchTree {
 public:
  /// Builds the tree over `cloud`.
  void setInputCloud(const PclCloud::ConstPtr& cloud);
  /// Builds the tree over `points`.
  void build(const std::vector<Eigen::Vector3f>& points) { tree_.build(points); }
  /// The k nearest points of `query`, nearest first; returns their number.
  int nearestKSearch(const pcl::PointXYZ& query, int k, pcl::Indices& indices,
                     std::vector<float>& squared) const;
  /// The tree itself.
  const PointKdTree& tree() const { return tree_; }

 private:
  PointKdTree tree_;
};

using PclTree = SearchTree;

/// Number of threads of a match: options.threads, or the hardware's (at most 8) when 0; one
/// for clouds too small to be worth a thread.
int matchThreads(const ScanMatcherOptions& options, std::size_t points);

/// A downsampled cloud ready for matching: its points, their k-d tree and, computed on demand,
/// the local plane of each point from the PCA of its nearest neighbours (the normal for
/// point-to-plane residuals and the GICP covariance).
class PreparedCloud {
 public:
  /// Takes `points` and builds the tree. `neighbours`: the points of a local plane.
  PreparedCloud(std::vector<Eigen::Vector3f> points, int neighbours);
  /// The points.
  const std::vector<Eigen::Vector3f>& points() const { return points_; }
  /// Number of points.
  std::size_t size() const { return points_.size(); }
  /// The tree over points().
  const SearchTree& tree() const { return tree_; }
  /// The points as a PCL cloud (made on first use).
  const PclCloud::Ptr& pcl() const;
  /// Computes the planes of `indices` that are not computed yet (duplicates allowed).
  void ensurePlanes(const std::vector<int>& indices, int threads);
  /// Computes every plane.
  void ensureAllPlanes(int threads);
  /// Unit normal of point i, or zero where its neighbourhood is too small or a line (planes of
  /// points not yet computed are zero too).
  const std::vector<Eigen::Vector3f>& normals() const { return normals_; }
  /// GICP covariance of point i (PCL's: the local covariance with its two largest eigenvalues
  /// set to 1 and the smallest to 0.001; identity where the neighbourhood is too small). Only
  /// for points whose plane is computed (ensurePlanes).
  const Eigen::Matrix3d& covariance(std::size_t i) const { return covariances_[i]; }

 private:
  void computePlane(std::size_t i, std::vector<int>& indices, std::vector<float>& squared);

  std::vector<Eigen::Vector3f> points_;
  int neighbours_;
  SearchTree tree_;
  mutable PclCloud::Ptr pcl_;
  std::vector<Eigen::Vector3f> normals_;
  std::vector<Eigen::Matrix3d> covariances_;
  std::vector<std::uint8_t> computed_;
};

/// The Hit points of `cloud`, downsampled to one centroid per voxel of `leaf` metres (every
/// point when leaf <= 0). Voxels are emitted in the order they are first met: deterministic.
std::vector<Eigen::Vector3f> downsampledHits(const Cloud& cloud, double leaf);

/// Points to a PCL cloud.
PclCloud::Ptr toPcl(const std::vector<Eigen::Vector3f>& points);

/// Points with their normals; points whose normal is zero are dropped when `valid_only`.
PclNormalCloud::Ptr withNormals(const PclCloud& cloud, const std::vector<Eigen::Vector3f>& normals,
                                bool valid_only);

/// What the registration returned.
struct Alignment {
  /// Source into target.
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
  /// Iterations run.
  int iterations = 0;
  /// Stopped on the epsilons before max_iterations.
  bool converged = false;
  /// Not run: the target's planes leave a direction of motion unconstrained.
  bool degenerate = false;
  /// The transform after each iteration (only with options.keep_iterations).
  std::vector<Eigen::Matrix4d> iteration_transforms;
};

/// Runs the method of `options` with PCL's registrations (GICP, point-to-plane or
/// point-to-point ICP) from `guess` (MatchSolver::Pcl). `source_normals` / `target_normals`
/// are used by point-to-plane only.
Alignment align(const PclCloud::Ptr& source, const PclCloud::Ptr& target,
                const std::vector<Eigen::Vector3f>& source_normals,
                const std::vector<Eigen::Vector3f>& target_normals, const Eigen::Matrix4d& guess,
                const ScanMatcherOptions& options);

/// Runs the method of `options` with the matcher's own Gauss-Newton iterations
/// (MatchSolver::GaussNewton): one linearised least-squares step per iteration on the nearest
/// neighbours within the correspondence distance, on options.threads threads. Computes the
/// planes it needs (GICP: every source plane).
Alignment solveAlignment(PreparedCloud& source, PreparedCloud& target, const Eigen::Matrix4d& guess,
                         const ScanMatcherOptions& options);

/// Aligns prepared clouds (already downsampled) and judges the result: matchClouds without its
/// downsampling. Without `evaluate` (a coarse stage that only seeds the next one) fitness,
/// inlier share and covariance are not computed (0, 0 and identity) and the result is not
/// accepted. Throws InvalidArgument when a cloud has fewer than 10 points.
MatchResult matchPrepared(PreparedCloud& source, PreparedCloud& target, const Pose& initial_guess,
                          const ScanMatcherOptions& options, bool evaluate = true);

/// Fitness, inlier share and Hessian covariance of the match at `transform`.
struct MatchQuality {
  /// Mean squared nearest-neighbour distance of the inliers (m^2), infinity without inliers.
  double fitness = 0.0;
  /// Share of source points with a target point within the correspondence distance.
  double inlier_share = 0.0;
  /// sigma_r^2 (J^T J)^-1 in the right-perturbation tangent of `transform`.
  Matrix6d covariance = Matrix6d::Identity();
};

/// Evaluates the match; point-to-plane residuals where the target normal is valid and the
/// method is not point-to-point, point-to-point residuals otherwise.
MatchQuality evaluateMatch(const PclCloud& source, const PclCloud& target, const PclTree& tree,
                           const std::vector<Eigen::Vector3f>& target_normals,
                           const Eigen::Matrix4d& transform, const ScanMatcherOptions& options);

}  // namespace pvgrid::detail
