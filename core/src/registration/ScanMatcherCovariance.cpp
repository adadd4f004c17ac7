// Fitness, inlier share and the Hessian covariance of a scan match at its solution.

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "ScanMatcherDetail.h"
#include "pvgrid/pose/PoseTangent.h"
#include "pvgrid/pose/PoseWithCovariance.h"

namespace pvgrid::detail {
namespace {

/// The variance given to a direction the correspondences do not constrain at all.
constexpr double kUnconstrainedVariance = 1e6;

}  // namespace

MatchQuality evaluateMatch(const PclCloud& source, const PclCloud& target, const PclTree& tree,
                           const std::vector<Eigen::Vector3f>& target_normals,
                           const Eigen::Matrix4d& transform, const ScanMatcherOptions& options) {
  const Eigen::Matrix3d r = transform.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = transform.topRightCorner<3, 1>();
  const bool planar = options.method != MatchMethod::PointToPoint && !target_normals.empty();
  const double max_d2 = options.max_correspondence_distance * options.max_correspondence_distance;

  MatchQuality quality;
  Matrix6d jtj = Matrix6d::Zero();
  double sum_r2 = 0.0;
  double sum_d2 = 0.0;
  std::size_t rows = 0;
  std::size_t inliers = 0;
  pcl::Indices index(1);
  std::vector<float> distance(1);
  for (const pcl::PointXYZ& point : source) {
    const Eigen::Vector3d p = point.getVector3fMap().cast<double>();
    const Eigen::Vector3d moved = r * p + t;
    pcl::PointXYZ query;
    query.getVector3fMap() = moved.cast<float>();
    if (tree.nearestKSearch(query, 1, index, distance) < 1 || distance[0] > max_d2)
      continue;
    ++inliers;
    sum_d2 += distance[0];
    const Eigen::Vector3d q = target[index[0]].getVector3fMap().cast<double>();
    // d(T retract(delta) p) / d delta = [R, -R [p]x] (PoseTangent.h).
    Eigen::Matrix<double, 3, 6> j;
    j.leftCols<3>() = r;
    j.rightCols<3>() = -r * skew(p);
    if (planar) {
      const Eigen::Vector3d n = target_normals[index[0]].cast<double>();
      if (n.isZero())
        continue;
      const Eigen::Matrix<double, 1, 6> row = n.transpose() * j;
      const double residual = n.dot(moved - q);
      jtj += row.transpose() * row;
      sum_r2 += residual * residual;
      rows += 1;
    } else {
      jtj += j.transpose() * j;
      sum_r2 += (moved - q).squaredNorm();
      rows += 3;
    }
  }
  quality.inlier_share = source.empty() ? 0.0 : static_cast<double>(inliers) / source.size();
  quality.fitness =
      inliers ? sum_d2 / static_cast<double>(inliers) : std::numeric_limits<double>::infinity();
  if (rows <= 6) {
    quality.covariance = kUnconstrainedVariance * Matrix6d::Identity();
    return quality;
  }
  const double sigma_r2 = sum_r2 / static_cast<double>(rows - 6);
  const Eigen::SelfAdjointEigenSolver<Matrix6d> solver(jtj);
  const Vector6d lambda = solver.eigenvalues();
  Vector6d variance;
  for (int i = 0; i < 6; ++i) {
    const double information = lambda[i] > 1e-12 * lambda[5] ? lambda[i] / sigma_r2 : 0.0;
    variance[i] =
        information > 1.0 / kUnconstrainedVariance ? 1.0 / information : kUnconstrainedVariance;
  }
  quality.covariance = symmetrized(solver.eigenvectors() * variance.asDiagonal() *
                                   solver.eigenvectors().transpose());
  return quality;
}

}  // namespace pvgrid::detail
