#pragma once
/// \file RenderInput.h
/// What `pvgrid render` draws from: a dataset (the map built on the fly, step by step: at the
/// odometry poses, or registered by a RegistrationSession with --filter) or a map file alone.
/// "The map after step k and the pose of stop k" come from advanceToStep.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pvgrid/Progress.h"
#include "pvgrid/dataset/Dataset.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/registration/RegistrationOptions.h"
#include "pvgrid/scene/TrajectoryLayer.h"

namespace pvgrid {
class RegistrationSession;
}

namespace pvgrid::cli {

/// The loaded INPUT of `pvgrid render`.
struct RenderInput {
  /// INPUT as given.
  std::string path;
  /// The dataset, when INPUT is one (the views needing sweeps use it).
  std::shared_ptr<const Dataset> dataset;
  /// The grid of a map file (.pvg, .bt, .ot); null for datasets.
  std::shared_ptr<VoxelGrid> map_file;
};

/// Loads a map file by extension or any dataset loadDataset reads.
RenderInput loadRenderInput(const std::string& path, Progress& progress);

/// Where the map after each step comes from.
struct StepSource {
  /// Grid options (resolution, mode) of the map.
  OccupancyOptions occupancy;
  /// A pose filter ("rbf", "brf", "odometry", "matching"): a RegistrationSession registers each
  /// stop and builds the map, as the workbench does. None: every stop at its odometry pose.
  std::optional<std::string> filter;
  /// The session's options with `filter` (registrationOptionsOf and the command line's session
  /// options, SessionArgs.h).
  RegistrationOptions session;
};

/// The state after a registration step: the map after step k and the poses of stops 0..k.
struct StepState {
  /// The last step integrated (-1: none).
  int step = -1;
  /// The map after `step`.
  std::shared_ptr<const VoxelGrid> map;
  /// World pose of stops 0..step.
  std::vector<Pose> poses;
  /// The registration session (with StepSource::filter), else null.
  std::shared_ptr<RegistrationSession> session;
  /// The grid built at odometry poses (without a filter), else null.
  std::shared_ptr<VoxelGrid> odometry_map;
};

/// Advances `state` to step k (k >= state.step): registers stops state.step + 1 .. k with the
/// session of `source.filter`, or integrates them at their odometry poses
/// Dataset::odometryPose(k) into one grid (created with `source.occupancy` on the first call).
void advanceToStep(const std::shared_ptr<const Dataset>& dataset, int k, const StepSource& source,
                   StepState& state, Progress& progress);

/// The trajectory of stops 0..k of `state`'s session (prior, measurement, posterior of each
/// step), or odometryTrajectory() without one.
std::vector<TrajectoryStop> trajectoryOf(const Dataset& dataset, const StepState& state, int k);

/// The trajectory of stops 0..k for the trajectory view. For now (no registration session yet):
/// prior = the odometry pose with the covariance of the odometry model accumulated from the
/// initial pose (OdometryModel::predict with the default FilterOptions), no measurement,
/// posterior = the ground-truth pose, else the reference pose, with zero covariance (none when
/// the dataset has neither).
std::vector<TrajectoryStop> odometryTrajectory(const Dataset& dataset, int k);

}  // namespace pvgrid::cli
