// matchClouds: downsample, align with PCL, then judge the result and compute its covariance.

#include "pvgrid/registration/ScanMatcher.h"

#include <cmath>
#include <limits>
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
  if (o.threads < 0)
    throw InvalidArgument("scan matcher: threads must be >= 0 (0 = all cores)");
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

const char* matchSolverName(MatchSolver solver) {
  switch (solver) {
    case MatchSolver::GaussNewton:
      return "gauss-newton";
    case MatchSolver::Pcl:
      return "pcl";
  }
  return "?";
}

MatchSolver parseMatchSolver(const std::string& name) {
  for (MatchSolver s : {MatchSolver::GaussNewton, MatchSolver::Pcl}) {
    if (name == matchSolverName(s))
      return s;
  }
  throw InvalidArgument("unknown match solver '" + name + "' (expected gauss-newton or pcl)");
}

MatchResult matchClouds(const Cloud& source, const Cloud& target, const Pose& initial_guess,
                        const ScanMatcherOptions& options) {
  validate(options);
  detail::PreparedCloud src(detail::downsampledHits(source, options.voxel_leaf_size),
                            options.normal_neighbours);
  detail::PreparedCloud tgt(detail::downsampledHits(target, options.voxel_leaf_size),
                            options.normal_neighbours);
  return detail::matchPrepared(src, tgt, initial_guess, options);
}

namespace detail {

MatchResult matchPrepared(PreparedCloud& src, PreparedCloud& tgt, const Pose& initial_guess,
                          const ScanMatcherOptions& options, bool evaluate) {
  validate(options);
  if (src.size() < kMinPoints || tgt.size() < kMinPoints) {
    throw InvalidArgument("scan matcher: source and target need at least " +
                          std::to_string(kMinPoints) + " points after downsampling (have " +
                          std::to_string(src.size()) + " and " + std::to_string(tgt.size()) + ")");
  }
  const int threads = matchThreads(options, tgt.size());
  Alignment alignment;
  if (options.solver == MatchSolver::Pcl) {
    // PCL's registrations need every normal up front (point-to-plane drops the invalid ones).
    std::vector<Eigen::Vector3f> source_normals;
    if (options.method != MatchMethod::PointToPoint)
      tgt.ensureAllPlanes(threads);
    if (options.method == MatchMethod::PointToPlane) {
      src.ensureAllPlanes(threads);
      source_normals = src.normals();
    }
    alignment =
        align(src.pcl(), tgt.pcl(), source_normals, tgt.normals(), initial_guess.matrix(), options);
  } else {
    alignment = solveAlignment(src, tgt, initial_guess.matrix(), options);
  }

  MatchResult result;
  result.source_points = src.size();
  result.target_points = tgt.size();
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
  if (!evaluate) {
    result.reason = "not evaluated (a coarse stage)";
    return result;
  }
  if (options.method != MatchMethod::PointToPoint) {
    // The evaluation reads the normals of the nearest target points at the solution: compute
    // those (the same searches as the evaluation's, so the same points).
    const Eigen::Matrix4d m = result.transform.matrix();
    std::vector<int> nearest(src.size(), -1);
    float d = 0.0f;
    for (std::size_t i = 0; i < src.size(); ++i) {
      // The evaluation searches in float from the double product: so does this.
      const Eigen::Vector3f q =
          (m.topLeftCorner<3, 3>() * src.points()[i].cast<double>() + m.topRightCorner<3, 1>())
              .cast<float>();
      nearest[i] = tgt.tree().tree().nearest(q, std::numeric_limits<float>::infinity(), d);
    }
    tgt.ensurePlanes(nearest, threads);
  }
  const MatchQuality quality = evaluateMatch(*src.pcl(), *tgt.pcl(), tgt.tree(), tgt.normals(),
                                             result.transform.matrix(), options);
  result.fitness = quality.fitness;
  result.inlier_share = quality.inlier_share;
  result.covariance = quality.covariance;

  if (alignment.degenerate) {
    result.reason =
        "degenerate: the target's surfaces (one plane, or parallel planes) leave a motion "
        "unconstrained";
  } else if (!result.converged) {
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

}  // namespace detail

}  // namespace pvgrid
