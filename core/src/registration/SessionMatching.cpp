#include "SessionMatching.h"

#include "SessionTarget.h"

namespace pvgrid::detail {
namespace {

/// One centroid per voxel of `leaf`, thinned by an even stride to at most `max_points` (0: all).
Cloud downsampled(const Cloud& cloud, double leaf, std::size_t max_points) {
  const std::vector<Eigen::Vector3f> centroids = voxelCentroids(cloud.points, leaf);
  const std::size_t stride = max_points > 0 && centroids.size() > max_points
                                 ? (centroids.size() + max_points - 1) / max_points
                                 : 1;
  Cloud out;
  out.reserve(centroids.size() / stride + 1);
  const Eigen::Vector3f zero = Eigen::Vector3f::Zero();
  for (std::size_t i = 0; i < centroids.size(); i += stride)
    out.add(centroids[i], zero, BeamKind::Hit);
  return out;
}

}  // namespace

ScheduledMatch matchWithSchedule(const Cloud& source, const Cloud& target, const Pose& guess,
                                 const RegistrationOptions& options, const Progress& progress) {
  ScheduledMatch out;
  out.summary.attempted = true;
  Pose seed = guess;
  for (const MatchStage& stage : options.schedule) {
    throwIfCancelled(progress);
    ScanMatcherOptions o = options.matcher;
    o.voxel_leaf_size = stage.voxel_leaf_size;
    o.max_correspondence_distance = stage.max_correspondence_distance;
    o.max_iterations = stage.max_iterations;
    o.keep_iterations = options.keep_iterations;
    // Downsampled here once (the matcher's own downsampling of a cloud with one centroid per
    // voxel changes nothing), so that the source can be thinned.
    const Cloud stage_target = downsampled(target, stage.voxel_leaf_size, 0);
    const Cloud stage_source = downsampled(source, stage.voxel_leaf_size, stage.max_source_points);
    out.result = matchClouds(stage_source, stage_target, seed, o);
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

}  // namespace pvgrid::detail
