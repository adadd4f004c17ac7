// matchClouds: downsample, align with PCL, then judge the result and compute its covariance.

#include "pvgrid/registration/ScanMatcher.h"

#include <cmath>
#include <sstream>

#include "ScanMatcherDetail.h"
#include "pvgrid/Error.h"

namespace pvgrid {
namespace {

/// Fewest points a cloud needs after downsampling to be matched at all.
constexpr std::size_t kMinPoints = 10;

void validate(const ScanMatcherOptions& o) {
  if (!(o.max_correspondence_distance > 0.0)) {
    throw InvalidArgument("scan matcher: max correspondence distance must be > 0");
  }
  if (o.max_iterations < 1)
    throw InvalidArgument("scan matcher: max iterations must be >= 1");
  if (!(o.transformation_epsilon > 0.0) || !(o.rotation_epsilon > 0.0)) {
    throw InvalidArgument("scan matcher: epsilons must be > 0");
  }
  if (!(o.voxel_leaf_size >= 0.0))
    throw InvalidArgument("scan matcher: leaf size must be >= 0");
  if (o.normal_neighbours < 5)
    throw InvalidArgument("scan matcher: normal neighbours must be >= 5");
}

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

const char* matchMethodName(MatchMethod method) {
  switch (method) {
    case MatchMethod::Gicp:
      return "gicp";
    case MatchMethod::PointToPlane:
      return "point-to-plane";
    case MatchMethod::PointToPoint:
      return "point-to-point";
  }
  return "?";
}

MatchMethod parseMatchMethod(const std::string& name) {
  for (MatchMethod m : {MatchMethod::Gicp, MatchMethod::PointToPlane, MatchMethod::PointToPoint}) {
    if (name == matchMethodName(m))
      return m;
  }
  throw InvalidArgument("unknown match method '" + name +
                        "' (expected gicp, point-to-plane or point-to-point)");
}

MatchResult matchClouds(const Cloud& source, const Cloud& target, const Pose& initial_guess,
                        const ScanMatcherOptions& options) {
  validate(options);
  const detail::PclCloud::Ptr src = detail::downsampledHits(source, options.voxel_leaf_size);
  const detail::PclCloud::Ptr tgt = detail::downsampledHits(target, options.voxel_leaf_size);
  if (src->size() < kMinPoints || tgt->size() < kMinPoints) {
    throw InvalidArgument("scan matcher: source and target need at least " +
                          std::to_string(kMinPoints) + " points after downsampling (have " +
                          std::to_string(src->size()) + " and " + std::to_string(tgt->size()) +
                          ")");
  }
  detail::PclTree target_tree;
  target_tree.setInputCloud(tgt);
  std::vector<Eigen::Vector3f> target_normals;
  std::vector<Eigen::Vector3f> source_normals;
  if (options.method != MatchMethod::PointToPoint) {
    target_normals = detail::estimateNormals(*tgt, target_tree, options.normal_neighbours);
  }
  if (options.method == MatchMethod::PointToPlane) {
    detail::PclTree source_tree;
    source_tree.setInputCloud(src);
    source_normals = detail::estimateNormals(*src, source_tree, options.normal_neighbours);
  }

  const detail::Alignment alignment =
      detail::align(src, tgt, source_normals, target_normals, initial_guess.matrix(), options);

  MatchResult result;
  result.source_points = src->size();
  result.target_points = tgt->size();
  result.iterations = alignment.iterations;
  result.converged = alignment.converged;
  for (const Eigen::Matrix4d& m : alignment.iteration_transforms) {
    result.iteration_transforms.push_back(Pose::fromIsometry(Eigen::Isometry3d(m)));
  }
  if (!alignment.transform.allFinite()) {
    result.transform = initial_guess;
    result.covariance = 1e6 * Matrix6d::Identity();
    result.fitness = std::numeric_limits<double>::infinity();
    result.reason = "the alignment diverged (non-finite transform)";
    return result;
  }
  result.transform = Pose::fromIsometry(Eigen::Isometry3d(alignment.transform));
  const detail::MatchQuality quality = detail::evaluateMatch(
      *src, *tgt, target_tree, target_normals, result.transform.matrix(), options);
  result.fitness = quality.fitness;
  result.inlier_share = quality.inlier_share;
  result.covariance = quality.covariance;

  if (!result.converged) {
    result.reason =
        "not converged within " + std::to_string(options.max_iterations) + " iterations";
  } else if (result.inlier_share < options.min_inlier_share) {
    result.reason = "inlier share " + number(result.inlier_share) + " below " +
                    number(options.min_inlier_share);
  } else if (!(result.fitness <= options.max_fitness)) {
    result.reason =
        "fitness " + number(result.fitness) + " m^2 above " + number(options.max_fitness);
  }
  result.accepted = result.reason.empty();
  return result;
}

}  // namespace pvgrid
