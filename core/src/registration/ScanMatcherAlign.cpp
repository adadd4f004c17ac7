// The PCL registrations behind matchClouds: GICP, point-to-plane ICP and point-to-point ICP.
// The only file besides the other ScanMatcher*.cpp that sees PCL's registration headers.

// GCC 12 reports a false -Warray-bounds inside PCL's TransformationEstimationSVD (an Eigen
// packet load of a 3-vector, inlined from PCL's template). The pragma must precede every include
// because the warning is located in the SSE intrinsics header.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Warray-bounds"
#endif

#include <algorithm>
#include <cmath>
#include <functional>

#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "ScanMatcherDetail.h"

namespace pvgrid::detail {
namespace {

/// Recovers the transform PCL applied to `original` from the moved copy it reports after each
/// iteration (the registration API exposes the cloud, not the transform).
template <typename PointT>
class IterationRecorder {
 public:
  IterationRecorder(const pcl::PointCloud<PointT>& original, bool keep)
      : original_(original), keep_(keep) {
    const std::size_t n = original.size();
    const std::size_t step = std::max<std::size_t>(1, n / 256);
    for (std::size_t i = 0; i < n; i += step)
      samples_.push_back(i);
  }

  void record(const pcl::PointCloud<PointT>& moved) {
    ++iterations;
    if (!keep_ || moved.size() != original_.size() || samples_.size() < 3)
      return;
    Eigen::Matrix3Xd from(3, samples_.size());
    Eigen::Matrix3Xd to(3, samples_.size());
    for (std::size_t j = 0; j < samples_.size(); ++j) {
      from.col(j) = original_[samples_[j]].getVector3fMap().template cast<double>();
      to.col(j) = moved[samples_[j]].getVector3fMap().template cast<double>();
    }
    transforms.push_back(Eigen::umeyama(from, to, false));
  }

  int iterations = 0;
  std::vector<Eigen::Matrix4d> transforms;

 private:
  const pcl::PointCloud<PointT>& original_;
  bool keep_;
  std::vector<std::size_t> samples_;
};

template <typename Registration, typename PointT>
Alignment run(Registration& registration, const pcl::PointCloud<PointT>& source,
              const Eigen::Matrix4d& guess, const ScanMatcherOptions& options) {
  registration.setMaxCorrespondenceDistance(options.max_correspondence_distance);
  registration.setMaximumIterations(options.max_iterations);
  IterationRecorder<PointT> recorder(source, options.keep_iterations);
  std::function<typename Registration::UpdateVisualizerCallbackSignature> callback =
      [&recorder](const pcl::PointCloud<PointT>& moved, const pcl::Indices&,
                  const pcl::PointCloud<PointT>&, const pcl::Indices&) { recorder.record(moved); };
  registration.registerVisualizationCallback(callback);
  // Registering calls the callback once with the unmoved source: not an iteration.
  recorder.iterations = 0;
  recorder.transforms.clear();

  pcl::PointCloud<PointT> aligned;
  registration.align(aligned, guess.cast<float>());
  Alignment result;
  result.transform = registration.getFinalTransformation().template cast<double>();
  result.iterations = recorder.iterations;
  result.converged = registration.hasConverged() && recorder.iterations < options.max_iterations &&
                     result.transform.allFinite();
  result.iteration_transforms = std::move(recorder.transforms);
  return result;
}

/// True when the target's planes leave a direction of motion unconstrained (one plane, or
/// parallel planes only: its 6x6 point-to-plane information matrix is singular). PCL's
/// linear least-squares step then produces a non-finite transform and its k-d tree aborts the
/// process on the moved points, so such a match is not started.
bool pointToPlaneIsDegenerate(const PclNormalCloud& target) {
  if (target.empty())
    return true;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const pcl::PointNormal& p : target)
    centroid += p.getVector3fMap().cast<double>();
  centroid /= static_cast<double>(target.size());
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
  for (const pcl::PointNormal& p : target) {
    const Eigen::Vector3d n = p.getNormalVector3fMap().cast<double>();
    Eigen::Matrix<double, 6, 1> row;
    row << (p.getVector3fMap().cast<double>() - centroid).cross(n), n;
    information.noalias() += row * row.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(information);
  const Eigen::Matrix<double, 6, 1> values = eigen.eigenvalues();
  return !(values(0) > 1e-9 * values(5));
}

template <typename Icp>
void setIcpEpsilons(Icp& icp, const ScanMatcherOptions& options) {
  // PCL's ICP compares the squared translation of an iteration and the cosine of its angle.
  icp.setTransformationEpsilon(options.transformation_epsilon * options.transformation_epsilon);
  icp.setTransformationRotationEpsilon(std::cos(options.rotation_epsilon));
}

}  // namespace

Alignment align(const PclCloud::Ptr& source, const PclCloud::Ptr& target,
                const std::vector<Eigen::Vector3f>& source_normals,
                const std::vector<Eigen::Vector3f>& target_normals, const Eigen::Matrix4d& guess,
                const ScanMatcherOptions& options) {
  switch (options.method) {
    case MatchMethod::Gicp: {
      pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
      gicp.setInputSource(source);
      gicp.setInputTarget(target);
      gicp.setCorrespondenceRandomness(options.normal_neighbours);
      // GICP compares every entry of an iteration's change: translation and rotation part.
      gicp.setTransformationEpsilon(options.transformation_epsilon);
      gicp.setRotationEpsilon(options.rotation_epsilon);
      return run(gicp, *source, guess, options);
    }
    case MatchMethod::PointToPlane: {
      const PclNormalCloud::Ptr source_with = withNormals(*source, source_normals, false);
      const PclNormalCloud::Ptr target_with = withNormals(*target, target_normals, true);
      if (pointToPlaneIsDegenerate(*target_with)) {
        Alignment degenerate;  // not converged: the caller keeps the guess
        degenerate.transform = guess;
        degenerate.degenerate = true;
        return degenerate;
      }
      pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal> icp;
      icp.setInputSource(source_with);
      icp.setInputTarget(target_with);
      setIcpEpsilons(icp, options);
      return run(icp, *source_with, guess, options);
    }
    case MatchMethod::PointToPoint: {
      pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
      icp.setInputSource(source);
      icp.setInputTarget(target);
      setIcpEpsilons(icp, options);
      return run(icp, *source, guess, options);
    }
  }
  return {};
}

}  // namespace pvgrid::detail
