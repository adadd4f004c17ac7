// RegistrationSession: one step per stop (conversion, prior, matching, fusion, integration,
// gradient), with records, a map history and rerun from any step.

#include "pvgrid/registration/RegistrationSession.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>

#include "SessionAccuracy.h"
#include "SessionFilter.h"
#include "SessionMatching.h"
#include "SessionTarget.h"
#include "pvgrid/Error.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/analysis/Gradient.h"
#include "pvgrid/sweep/SweepConversion.h"

namespace pvgrid {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// The centres of the occupied cells of `grid`, as a cloud of hits.
Cloud occupiedCentres(const VoxelGrid& grid) {
  Cloud cloud;
  const Eigen::Vector3f zero = Eigen::Vector3f::Zero();
  grid.forEachCell([&](const VoxelKey& key, float l) {
    if (grid.stateOfLogOdds(l) == CellState::Occupied)
      cloud.add(grid.centerOf(key).cast<float>(), zero, BeamKind::Hit);
  });
  return cloud;
}

/// Cells of z per slab of gradientOfRegion.
constexpr std::int32_t kGradientSlabCells = 16;

/// The gradient of the probability field over the cells of `region` (the field is not kept).
/// Computed in slabs of z, each exported with one more cell on both sides so that every cell
/// gets the differences it has in the whole box: a few megabytes of arrays at a time (reused
/// by the allocator) instead of the whole box's, whose fresh pages cost more than the
/// differences.
void gradientOfRegion(const VoxelGrid& grid, const Aabb& region) {
  const CellBox box = cellBoxOf(region, grid.resolution());
  if (box.isEmpty())
    return;
  for (std::int32_t z = box.min.z; z <= box.max.z; z += kGradientSlabCells) {
    CellBox slab = box;
    slab.min.z = std::max(box.min.z, z - 1);
    slab.max.z = static_cast<std::int32_t>(
        std::min<std::int64_t>(box.max.z, std::int64_t(z) + kGradientSlabCells));
    const GradientField field = computeGradient(exportDenseVolume(grid, slab));
    (void)field;
  }
}

/// Reports progress of step `k` of the run from `first` to `last`, part `part` of 6.
void report(Progress& progress, int first, int last, int k, int part, const char* stage) {
  const double steps = static_cast<double>(last - first + 1);
  const double fraction = (static_cast<double>(k - first) + part / 6.0) / steps;
  progress.update(std::clamp(fraction, 0.0, 1.0), "stop " + std::to_string(k) + ": " + stage);
}

}  // namespace

RegistrationSession::RegistrationSession(std::shared_ptr<const Dataset> dataset,
                                         RegistrationOptions options)
    : dataset_(std::move(dataset)),
      options_(std::move(options)),
      target_(std::make_unique<detail::TargetAccumulator>(options_.target_leaf_size)),
      map_(options_.occupancy),
      history_(options_.occupancy) {
  if (!dataset_)
    throw InvalidArgument("registration session: no dataset");
  options_.validate();
}

RegistrationSession::~RegistrationSession() = default;

const StepRecord& RegistrationSession::record(int k) const {
  if (k < 0 || k >= completedSteps()) {
    throw InvalidArgument("registration session: step " + std::to_string(k) +
                          " has not been run (completed " + std::to_string(completedSteps()) + ")");
  }
  return records_[static_cast<std::size_t>(k)];
}

Cloud RegistrationSession::robotCloud(int k) const {
  if (k < 0 || k >= stepCount())
    throw InvalidArgument("registration session: no stop " + std::to_string(k));
  const Stop& stop = dataset_->stops[static_cast<std::size_t>(k)];
  if (const auto* sweep = std::get_if<Sweep>(&stop.data))
    return sweepToCloud(*sweep, dataset_->sensor, options_.conversion);
  return std::get<Cloud>(stop.data);
}

Cloud RegistrationSession::worldCloud(int k) const {
  return robotCloud(k).transformed(poseOf(k));
}

VoxelGrid RegistrationSession::mapAfter(int k) const {
  return history_.mapAfter(k);
}

void RegistrationSession::runAll(Progress& progress) {
  runTo(stepCount() - 1, progress);
}

void RegistrationSession::runTo(int k, Progress& progress) {
  if (k >= stepCount()) {
    throw InvalidArgument("registration session: no stop " + std::to_string(k) + " (have " +
                          std::to_string(stepCount()) + ")");
  }
  const int first = completedSteps();
  for (int s = first; s <= k; ++s) {
    report(progress, first, k, s, 0, "conversion");
    runStep(s, first, k, progress);
  }
  if (k >= first)
    progress.update(1.0, "registered stop " + std::to_string(k));
}

void RegistrationSession::resetAfter(int k, const RegistrationOptions& options) {
  if (k < -1 || k >= completedSteps()) {
    throw InvalidArgument("registration session: cannot rerun after step " + std::to_string(k) +
                          " (completed " + std::to_string(completedSteps()) + ")");
  }
  options.validate();
  // The grid options of the kept steps stay: their map is part of the history.
  RegistrationOptions next = options;
  next.occupancy = options_.occupancy;
  const double old_leaf = options_.target_leaf_size;
  options_ = next;
  records_.resize(static_cast<std::size_t>(k + 1));
  registered_points_.resize(static_cast<std::size_t>(k + 1));
  history_.truncateAfter(k);
  map_ = history_.mapAfter(k);
  if (old_leaf != options_.target_leaf_size)
    target_ = std::make_unique<detail::TargetAccumulator>(options_.target_leaf_size);
  rebuildTarget();
}

void RegistrationSession::rerunFrom(int k, const RegistrationOptions& options, Progress& progress) {
  resetAfter(k, options);
  runAll(progress);
}

void RegistrationSession::rebuildTarget() {
  target_->clear();
  for (const auto& points : registered_points_)
    target_->add(points);
}

std::optional<AccuracyMetrics> RegistrationSession::accuracyAfter(int k, const Cloud& robot_cloud) {
  if (!dataset_->scene)
    return std::nullopt;
  if (!options_.accuracy_visible_surfaces)
    return evaluateAccuracy(map_, *dataset_->scene, options_.accuracy);
  const Stop& stop = dataset_->stops[static_cast<std::size_t>(k)];
  if (!stop.truth)
    return std::nullopt;
  visible_truth_.resize(static_cast<std::size_t>(stepCount()));
  auto& mine = visible_truth_[static_cast<std::size_t>(k)];
  if (mine.empty())
    mine =
        detail::visibleSurfaceCells(*dataset_->scene, robot_cloud, *stop.truth, map_.resolution());
  std::vector<VoxelKey> truth;
  for (int s = 0; s <= k; ++s) {
    const auto& cells = visible_truth_[static_cast<std::size_t>(s)];
    truth.insert(truth.end(), cells.begin(), cells.end());
  }
  const double threshold = options_.accuracy.occupied_threshold >= 0.0
                               ? options_.accuracy.occupied_threshold
                               : map_.options().occupancy_threshold;
  return compareCellSets(map_.cellsInProbabilityRange(std::nextafter(threshold, 2.0), 1.0), truth,
                         options_.accuracy.tolerance_cells);
}

void RegistrationSession::runStep(int k, int first, int last, Progress& progress) {
  const Stop& stop = dataset_->stops[static_cast<std::size_t>(k)];
  StepRecord rec;
  rec.stop = k;
  rec.stop_name = stop.name;
  rec.filter = options_.filter;

  // 1. Sweep -> cloud (robot frame).
  Clock::time_point t = Clock::now();
  const Cloud cloud = robotCloud(k);
  rec.beams = cloud.size();
  rec.points = cloud.hitCount();
  rec.timings.conversion_ms = msSince(t);
  throwIfCancelled(progress);

  // 2. Prior from U_k (needed as the matcher's seed), 3. scan matching against the map so far.
  const PoseWithCovariance previous = k == 0 ? initialEstimate(options_.filter_options)
                                             : records_[static_cast<std::size_t>(k - 1)].posterior;
  const Pose commanded_pose = dataset_->odometryPose(static_cast<std::size_t>(k));
  t = Clock::now();
  const FilterStep predicted = detail::filterStep(options_.filter, options_.filter_options,
                                                  previous, stop.odometry, commanded_pose, {});
  std::optional<PoseWithCovariance> measurement;
  const bool has_map =
      k > 0 && (options_.target == MatchTarget::RegisteredClouds ? target_->size() > 0
                                                                 : map_.counts().occupied > 0);
  if (options_.filter != "odometry" && has_map) {
    report(progress, first, last, k, 1, "matching");
    const Cloud source = detail::matchableHits(cloud, options_.match_max_range);
    try {
      // The registered clouds' stage targets are kept by target_ across steps.
      detail::ScheduledMatch match =
          options_.target == MatchTarget::RegisteredClouds
              ? detail::matchWithSchedule(source, *target_, predicted.prior.mean, options_,
                                          progress)
              : detail::matchWithSchedule(source, occupiedCentres(map_), predicted.prior.mean,
                                          options_, progress);
      rec.match = std::move(match.summary);
      if (match.result.accepted)
        measurement = PoseWithCovariance{match.result.transform, match.result.covariance};
    } catch (const Cancelled&) {
      throw;
    } catch (const InvalidArgument& e) {
      // Too few points to match (e.g. an empty sweep): reported, the prior stands.
      rec.match.attempted = true;
      rec.match.accepted = false;
      rec.match.reason = e.what();
    }
  }
  rec.timings.matching_ms = msSince(t);
  throwIfCancelled(progress);

  // 4. Fusion.
  t = Clock::now();
  FilterStep fused = detail::filterStep(options_.filter, options_.filter_options, previous,
                                        stop.odometry, commanded_pose, measurement);
  if (k == 0 && options_.anchor_first_stop) {
    // Stop 0 defines the map's frame: U_0 with the initial sigmas, no odometry noise.
    fused.prior = initialEstimate(options_.filter_options);
    fused.prior.mean = fused.prior.mean.compose(stop.odometry);
    fused.posterior = fused.prior;
    fused.measurement_used = false;
  }
  rec.prior = fused.prior;
  rec.posterior = fused.posterior;
  rec.measurement = measurement;
  rec.measurement_used = fused.measurement_used;
  rec.timings.fusion_ms = msSince(t);
  throwIfCancelled(progress);

  // 5. Integration in relaxed mode with the posterior's uncertainty. From here on the step is
  // committed: no cancellation point until the record is stored.
  report(progress, first, last, k, 3, "integration");
  t = Clock::now();
  const Cloud world = cloud.transformed(rec.posterior.mean);
  // sigma^2 = sigma_range(r)^2 + sigma_pose^2: the step's sigma_pose is folded into the
  // sensor's range sigmas (the grid's own occupancy.sigma_pose, 0 by default, is a fixed option
  // of the grid and applies on top).
  SensorModel sensor = dataset_->sensor;
  double extra_variance = 0.0;
  if (options_.pose_sigma_of_map) {
    const double variance = rec.posterior.covariance.diagonal().head<3>().mean();
    const double sigma = std::min(std::sqrt(std::max(variance, 0.0)), options_.max_map_sigma_pose);
    extra_variance = sigma * sigma;
  }
  rec.map_sigma_pose =
      std::sqrt(extra_variance + options_.occupancy.sigma_pose * options_.occupancy.sigma_pose);
  sensor.sigma_near = std::sqrt(sensor.sigma_near * sensor.sigma_near + extra_variance);
  sensor.sigma_far = std::sqrt(sensor.sigma_far * sensor.sigma_far + extra_variance);
  rec.integration = map_.integrate(world, k, sensor);
  rec.timings.integration_ms = msSince(t);

  // 6. Gradient of the probability field around the sweep.
  t = Clock::now();
  if (options_.compute_gradient) {
    Aabb region = world.hitBounds();
    const Eigen::Vector3d centre = rec.posterior.mean.position;
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(options_.gradient_radius);
    region.min = region.min.cwiseMax(centre - r);
    region.max = region.max.cwiseMin(centre + r);
    if (!region.isEmpty())
      gradientOfRegion(map_, region);
  }
  rec.timings.gradient_ms = msSince(t);

  // 7. The registered sweep joins the matching targets of the next stops.
  t = Clock::now();
  const Cloud matchable = detail::matchableHits(world, 0.0);
  registered_points_.push_back(detail::voxelCentroids(matchable.points, options_.target_leaf_size));
  target_->add(registered_points_.back());
  rec.timings.target_ms = msSince(t);
  rec.timings.step_ms = rec.timings.conversion_ms + rec.timings.matching_ms +
                        rec.timings.fusion_ms + rec.timings.integration_ms +
                        rec.timings.gradient_ms + rec.timings.target_ms;

  // Bookkeeping and evaluation.
  t = Clock::now();
  rec.total_points =
      rec.points + (k > 0 ? records_[static_cast<std::size_t>(k - 1)].total_points : 0);
  rec.cells = map_.counts();
  rec.compression = compressionOf(rec.total_points, map_);
  if (stop.truth)
    rec.pose_error = poseError(rec.posterior.mean, *stop.truth);
  if (stop.reference)
    rec.reference_error = poseError(rec.posterior.mean, *stop.reference);
  if (options_.evaluate_accuracy)
    rec.accuracy = accuracyAfter(k, cloud);
  history_.record(map_);
  rec.timings.evaluation_ms = msSince(t);
  records_.push_back(std::move(rec));
}

}  // namespace pvgrid
