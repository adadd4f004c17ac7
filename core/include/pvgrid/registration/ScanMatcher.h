#pragma once
/// \file ScanMatcher.h
/// Scan matching of two clouds (GICP, point-to-plane or point-to-point ICP, through PCL) with a
/// covariance of the result: the measurement z_k and R_k of the pose filters.
/// PCL stays in core/src/registration/ScanMatcher*.cpp.

#include <string>
#include <vector>

#include "pvgrid/Units.h"
#include "pvgrid/pose/Pose.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid {

/// The cost a scan matcher minimises.
enum class MatchMethod {
  /// Generalized ICP (plane-to-plane, PCL's GeneralizedIterativeClosestPoint).
  Gicp,
  /// Point-to-plane ICP (PCL's IterativeClosestPointWithNormals, target normals by PCA).
  PointToPlane,
  /// Point-to-point ICP (PCL's IterativeClosestPoint, SVD).
  PointToPoint,
};

/// Which implementation runs the iterations of a match.
enum class MatchSolver {
  /// The matcher's own: one Gauss-Newton step of the linearised cost per iteration, its own
  /// k-d tree, the local planes computed only where a correspondence needs them, parallel over
  /// the source points (docs/registration.md: 10-20 times faster than PCL's on the sample data).
  GaussNewton,
  /// PCL's GeneralizedIterativeClosestPoint, IterativeClosestPointWithNormals and
  /// IterativeClosestPoint (single-threaded; kept for comparison).
  Pcl,
};

/// "gauss-newton" or "pcl".
const char* matchSolverName(MatchSolver solver);
/// Parses a matchSolverName; throws InvalidArgument for anything else.
MatchSolver parseMatchSolver(const std::string& name);

/// "gicp", "point-to-plane" or "point-to-point".
const char* matchMethodName(MatchMethod method);
/// Parses a matchMethodName; throws InvalidArgument for anything else.
MatchMethod parseMatchMethod(const std::string& name);

/// Options of matchClouds. Metres and radians.
struct ScanMatcherOptions {
  /// The cost function.
  MatchMethod method = MatchMethod::Gicp;
  /// Pairs farther apart than this are no correspondences (metres).
  double max_correspondence_distance = 0.5;
  /// Upper bound of ICP iterations; reaching it counts as not converged.
  int max_iterations = 50;
  /// Converged when one iteration moves the transform by less than this (metres).
  double transformation_epsilon = 1e-5;
  /// Converged when one iteration turns the transform by less than this (radians).
  double rotation_epsilon = 1e-5;
  /// Leaf size of the voxel-grid downsampling of both clouds (metres); 0 keeps every point.
  double voxel_leaf_size = 0.05;
  /// Neighbours used for the local plane of a point (normals, GICP covariances).
  int normal_neighbours = 15;
  /// A match is accepted only when at least this share of the source points have a target
  /// point within max_correspondence_distance at the solution.
  double min_inlier_share = 0.3;
  /// A match is accepted only when its fitness (mean squared correspondence distance, m^2) is
  /// at most this (0.04: an RMS distance of 20 cm; real scans with sparse far regions reach
  /// 0.01-0.03 at a 0.5 m correspondence distance).
  double max_fitness = 0.04;
  /// Keep the transform after every iteration in MatchResult::iteration_transforms (replay).
  bool keep_iterations = false;
  /// The implementation of the iterations.
  MatchSolver solver = MatchSolver::GaussNewton;
  /// Threads of the own solver's searches and sums (0: every core, at most 8). Results depend
  /// on the thread count only in the last bits of the sums.
  int threads = 0;
};

/// The outcome of one scan match.
struct MatchResult {
  /// The transform that maps source points into the target frame: p_target = T p_source.
  Pose transform;
  /// Covariance of `transform` as a right perturbation (PoseTangent.h), from the Hessian of the
  /// point-to-plane (gicp, point-to-plane) or point-to-point cost at the solution:
  /// Sigma = sigma_r^2 (J^T J)^-1, sigma_r^2 = sum(r_i^2) / (n - 6) over the correspondences.
  /// Directions the geometry does not constrain get a very large variance.
  Matrix6d covariance = Matrix6d::Identity();
  /// Mean squared distance of the source points (downsampled, at the solution) to their nearest
  /// target points, over those within max_correspondence_distance (PCL's getFitnessScore).
  double fitness = 0.0;
  /// Share of the downsampled source points with a target point within the correspondence
  /// distance at the solution.
  double inlier_share = 0.0;
  /// ICP iterations run.
  int iterations = 0;
  /// True when the iteration stopped before max_iterations: on the epsilons, or (pvgrid's own
  /// solver) on coming back to a transform of 2-4 iterations before, within 1 % of the leaf
  /// and 1e-3 rad all along (correspondences flipping between a few sets).
  bool converged = false;
  /// True when converged and the fitness and inlier share pass the options' limits; callers
  /// fall back to the prior otherwise.
  bool accepted = false;
  /// Why the match was not accepted (empty when accepted).
  std::string reason;
  /// Hit points used after downsampling: source and target.
  std::size_t source_points = 0;
  /// See source_points.
  std::size_t target_points = 0;
  /// The transform after each iteration, when keep_iterations (for replay).
  std::vector<Pose> iteration_transforms;
};

/// Aligns the Hit points of `source` to those of `target`, starting from `initial_guess`
/// (source into target). Both clouds are downsampled first. Throws InvalidArgument for invalid
/// options or when a cloud has fewer than 10 points after downsampling; an alignment that fails
/// is reported through converged / accepted / reason, never thrown.
MatchResult matchClouds(const Cloud& source, const Cloud& target, const Pose& initial_guess,
                        const ScanMatcherOptions& options = {});

}  // namespace pvgrid
