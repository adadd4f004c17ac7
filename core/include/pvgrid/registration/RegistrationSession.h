#pragma once
/// \file RegistrationSession.h
/// Registration of a dataset stop by stop (docs/registration.md): sweep -> cloud -> prior from
/// U_k -> scan match against the map built so far -> fusion by the chosen filter -> relaxed
/// integration with the posterior's uncertainty -> a StepRecord; with a history of the map.
///
/// A session is not thread-safe: one thread (e.g. the workbench's worker) drives it; other
/// threads may read records and maps only while it is not running.

#include <memory>
#include <optional>
#include <vector>

#include "pvgrid/Progress.h"
#include "pvgrid/dataset/Dataset.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/registration/MapHistory.h"
#include "pvgrid/registration/RegistrationOptions.h"
#include "pvgrid/registration/StepRecord.h"

namespace pvgrid {

namespace detail {
class TargetAccumulator;
}  // namespace detail

/// Runs the registration pipeline of method.md over the stops of one dataset.
class RegistrationSession {
 public:
  /// A session over `dataset` (which must not be null) with `options` (validated; throws
  /// InvalidArgument). No step is run yet.
  RegistrationSession(std::shared_ptr<const Dataset> dataset, RegistrationOptions options = {});
  ~RegistrationSession();
  RegistrationSession(const RegistrationSession&) = delete;
  RegistrationSession& operator=(const RegistrationSession&) = delete;

  /// The dataset.
  const Dataset& dataset() const { return *dataset_; }
  /// The options the next steps run with.
  const RegistrationOptions& options() const { return options_; }
  /// Number of stops (steps to run in all).
  int stepCount() const { return static_cast<int>(dataset_->stops.size()); }
  /// Steps completed so far (steps 0..completedSteps()-1 have records).
  int completedSteps() const { return static_cast<int>(records_.size()); }
  /// True when every stop has been registered.
  bool finished() const { return completedSteps() == stepCount(); }

  /// Runs the steps completedSteps()..k (k < stepCount(); nothing when k < completedSteps()),
  /// reporting progress per part. On cancellation (Progress::isCancelled) throws Cancelled
  /// after the current part; the completed steps stay and the map is the map after the last
  /// of them.
  void runTo(int k, Progress& progress = nullProgress());
  /// runTo(stepCount() - 1, progress).
  void runAll(Progress& progress = nullProgress());
  /// Keeps steps 0..k (k = -1: none), forgets the later ones, restores the map after step k and
  /// takes `options` for the steps that follow; cheap (no step is run).
  void resetAfter(int k, const RegistrationOptions& options);
  /// resetAfter(k, options), then runs to the last stop: the steps after k are replaced.
  void rerunFrom(int k, const RegistrationOptions& options, Progress& progress = nullProgress());

  /// The record of step k (0 <= k < completedSteps(); throws InvalidArgument otherwise).
  const StepRecord& record(int k) const;
  /// All records, in order.
  const std::vector<StepRecord>& records() const { return records_; }
  /// Posterior mean of stop k (a completed step).
  Pose poseOf(int k) const { return record(k).posterior.mean; }
  /// Posterior of stop k (a completed step).
  const PoseWithCovariance& estimateOf(int k) const { return record(k).posterior; }
  /// The beams of stop k in the world frame at its posterior pose (a completed step).
  Cloud worldCloud(int k) const;
  /// Stop k's beams in its robot frame (the sweep converted with the dataset's sensor).
  Cloud robotCloud(int k) const;

  /// The map after the last completed step.
  const VoxelGrid& currentMap() const { return map_; }
  /// The map as it stood after step k (-1 <= k < completedSteps()), from the history; a
  /// fraction of the time of recomputing it.
  VoxelGrid mapAfter(int k) const;
  /// The per-step log of changed blocks.
  const MapHistory& history() const { return history_; }

 private:
  void runStep(int k, int first, int last, Progress& progress);
  void rebuildTarget();
  std::optional<AccuracyMetrics> accuracyAfter(int k, const Cloud& robot_cloud);

  std::shared_ptr<const Dataset> dataset_;
  RegistrationOptions options_;
  std::vector<StepRecord> records_;
  /// Per completed step: its Hit points in the world frame, downsampled (the match target).
  std::vector<std::vector<Eigen::Vector3f>> registered_points_;
  /// The centroids of registered_points_ of all completed steps.
  std::unique_ptr<detail::TargetAccumulator> target_;
  VoxelGrid map_;
  MapHistory history_;
  /// Per stop: its visible true surface cells (filled as steps run; see
  /// RegistrationOptions::accuracy_visible_surfaces).
  std::vector<std::vector<VoxelKey>> visible_truth_;
};

}  // namespace pvgrid
