#pragma once
// Private to core/src/registration: the PCL side of ScanMatcher.h. Only the ScanMatcher*.cpp
// files include this header; it must never reach a public header.

#include <cstddef>
#include <vector>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "pvgrid/registration/ScanMatcher.h"

namespace pvgrid::detail {

using PclCloud = pcl::PointCloud<pcl::PointXYZ>;
using PclNormalCloud = pcl::PointCloud<pcl::PointNormal>;
using PclTree = pcl::KdTreeFLANN<pcl::PointXYZ>;

/// The Hit points of `cloud`, downsampled to one centroid per voxel of `leaf` metres (every
/// point when leaf <= 0). Voxels are emitted in the order they are first met: deterministic.
PclCloud::Ptr downsampledHits(const Cloud& cloud, double leaf);

/// Unit normal of each point from the PCA of its `neighbours` nearest points; the zero vector
/// where the neighbourhood is too small or degenerate (a line).
std::vector<Eigen::Vector3f> estimateNormals(const PclCloud& cloud, const PclTree& tree,
                                             int neighbours);

/// Points with their normals; points whose normal is zero are dropped when `valid_only`.
PclNormalCloud::Ptr withNormals(const PclCloud& cloud, const std::vector<Eigen::Vector3f>& normals,
                                bool valid_only);

/// What the PCL registration returned.
struct Alignment {
  /// Source into target.
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
  /// Iterations run.
  int iterations = 0;
  /// Stopped on the epsilons before max_iterations.
  bool converged = false;
  /// The transform after each iteration (only with options.keep_iterations).
  std::vector<Eigen::Matrix4d> iteration_transforms;
};

/// Runs the method of `options` (GICP, point-to-plane or point-to-point ICP) from `guess`.
/// `source_normals` / `target_normals` are used by point-to-plane only.
Alignment align(const PclCloud::Ptr& source, const PclCloud::Ptr& target,
                const std::vector<Eigen::Vector3f>& source_normals,
                const std::vector<Eigen::Vector3f>& target_normals, const Eigen::Matrix4d& guess,
                const ScanMatcherOptions& options);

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
