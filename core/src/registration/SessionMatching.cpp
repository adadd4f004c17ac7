#include "SessionMatching.h"

#include <algorithm>

#include "ScanMatcherDetail.h"
#include "SessionTarget.h"
#include "StageTargets.h"

namespace pvgrid::detail {
namespace {

/// A coarse stage only seeds the next one: it stops once an iteration moves the transform by
/// less than this share of its leaf (and turns it by less than this share of the leaf over a
/// metre), instead of the matcher's epsilons: 2 mm at 0.20 m, 1 mm at 0.10 m.
constexpr double kCoarseStageEpsilonShare = 0.01;

/// One centroid per voxel of `leaf`, thinned by an even stride to at most `max_points` (0: all).
std::vector<Eigen::Vector3f> downsampled(const std::vector<Eigen::Vector3f>& points, double leaf,
                                         std::size_t max_points) {
  std::vector<Eigen::Vector3f> centroids = voxelCentroids(points, leaf);
  const std::size_t stride = max_points > 0 && centroids.size() > max_points
                                 ? (centroids.size() + max_points - 1) / max_points
                                 : 1;
  if (stride == 1)
    return centroids;
  std::vector<Eigen::Vector3f> out;
  out.reserve(centroids.size() / stride + 1);
  for (std::size_t i = 0; i < centroids.size(); i += stride)
    out.push_back(centroids[i]);
  return out;
}

/// The schedule's leaves, ascending and unique.
std::vector<double> stageLeaves(const RegistrationOptions& options) {
  std::vector<double> leaves;
  for (const MatchStage& stage : options.schedule)
    leaves.push_back(stage.voxel_leaf_size);
  std::sort(leaves.begin(), leaves.end());
  leaves.erase(std::unique(leaves.begin(), leaves.end()), leaves.end());
  return leaves;
}

/// Runs the schedule with targets[i] the target of leaves[i].
ScheduledMatch runSchedule(const Cloud& source, const std::vector<double>& leaves,
                           const std::vector<const std::vector<Eigen::Vector3f>*>& targets,
                           const Pose& guess, const RegistrationOptions& options,
                           const Progress& progress) {
  ScheduledMatch out;
  out.summary.attempted = true;
  Pose seed = guess;
  const auto stageTarget = [&](double leaf) -> const std::vector<Eigen::Vector3f>& {
    return *targets[static_cast<std::size_t>(std::lower_bound(leaves.begin(), leaves.end(), leaf) -
                                             leaves.begin())];
  };
  for (std::size_t s = 0; s < options.schedule.size(); ++s) {
    const MatchStage& stage = options.schedule[s];
    throwIfCancelled(progress);
    ScanMatcherOptions o = options.matcher;
    o.voxel_leaf_size = stage.voxel_leaf_size;
    o.max_correspondence_distance = stage.max_correspondence_distance;
    o.max_iterations = stage.max_iterations;
    o.keep_iterations = options.keep_iterations;
    if (s + 1 < options.schedule.size()) {
      o.transformation_epsilon =
          std::max(o.transformation_epsilon, kCoarseStageEpsilonShare * stage.voxel_leaf_size);
      o.rotation_epsilon =
          std::max(o.rotation_epsilon, kCoarseStageEpsilonShare * stage.voxel_leaf_size);
    }
    // Downsampled here once (not again by the matcher), so that the source can be thinned.
    PreparedCloud tgt(stageTarget(stage.voxel_leaf_size), o.normal_neighbours);
    PreparedCloud src(downsampled(source.points, stage.voxel_leaf_size, stage.max_source_points),
                      o.normal_neighbours);
    out.result = matchPrepared(src, tgt, seed, o, s + 1 == options.schedule.size());
    ++out.summary.stages;
    out.summary.iterations += out.result.iterations;
    out.summary.iteration_poses.insert(out.summary.iteration_poses.end(),
                                       out.result.iteration_transforms.begin(),
                                       out.result.iteration_transforms.end());
    // A coarse stage that stops at its iteration limit still moves the seed closer; only a
    // diverged one (the matcher then returns the guess) leaves it.
    seed = out.result.transform;
  }
  out.summary.accepted = out.result.accepted;
  out.summary.reason = out.result.reason;
  out.summary.fitness = out.result.fitness;
  out.summary.inlier_share = out.result.inlier_share;
  out.summary.source_points = out.result.source_points;
  out.summary.target_points = out.result.target_points;
  out.result.iteration_transforms.clear();
  return out;
}

}  // namespace

ScheduledMatch matchWithSchedule(const Cloud& source, const Cloud& target, const Pose& guess,
                                 const RegistrationOptions& options, const Progress& progress) {
  // The stages' targets, finest first, each from the previous one (centroids of centroids):
  // one pass over the whole target instead of one per stage.
  const std::vector<double> leaves = stageLeaves(options);
  std::vector<std::vector<Eigen::Vector3f>> targets;
  targets.reserve(leaves.size());
  for (std::size_t i = 0; i < leaves.size(); ++i)
    targets.push_back(voxelCentroids(i == 0 ? target.points : targets[i - 1], leaves[i]));
  std::vector<const std::vector<Eigen::Vector3f>*> pointers;
  for (const auto& t : targets)
    pointers.push_back(&t);
  return runSchedule(source, leaves, pointers, guess, options, progress);
}

ScheduledMatch matchWithSchedule(const Cloud& source, TargetAccumulator& target, const Pose& guess,
                                 const RegistrationOptions& options, const Progress& progress) {
  const std::vector<double> leaves = stageLeaves(options);
  if (target.leaf() <= 0.0 || leaves.front() <= 0.0)
    return matchWithSchedule(source, target.cloud(), guess, options, progress);
  StageTargets& stages = target.stageTargets(leaves);
  std::vector<const std::vector<Eigen::Vector3f>*> pointers;
  for (std::size_t i = 0; i < leaves.size(); ++i)
    pointers.push_back(&stages.points(i));
  return runSchedule(source, leaves, pointers, guess, options, progress);
}

}  // namespace pvgrid::detail
