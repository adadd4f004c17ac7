#pragma once
/// \file RenderInput.h
/// What `pvgrid render` draws from: a dataset (the map built on the fly, step by step) or a map
/// file alone. "The map after step k and the pose of stop k" come from advanceToStep, the one
/// place to swap for the RegistrationSession's registered poses and maps later.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pvgrid/Progress.h"
#include "pvgrid/dataset/Dataset.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/scene/TrajectoryLayer.h"

namespace pvgrid::cli {

/// The loaded INPUT of `pvgrid render`.
struct RenderInput {
  /// INPUT as given.
  std::string path;
  /// The dataset, when INPUT is one (the views needing sweeps use it).
  std::optional<Dataset> dataset;
  /// The grid of a map file (.pvg, .bt, .ot); null for datasets.
  std::shared_ptr<VoxelGrid> map_file;
};

/// Loads a map file by extension or any dataset loadDataset reads.
RenderInput loadRenderInput(const std::string& path, Progress& progress);

/// The state after a registration step: the map after step k and the poses of stops 0..k.
struct StepState {
  /// The last step integrated (-1: none).
  int step = -1;
  /// The map after `step`; every step adds to the same grid.
  std::shared_ptr<VoxelGrid> map;
  /// World pose of stops 0..step.
  std::vector<Pose> poses;
};

/// Advances `state` to step k (k >= state.step): integrates stops state.step + 1 .. k, each at its
/// odometry pose Dataset::odometryPose(k), crisp, into state.map (created with `options` on the
/// first call). A RegistrationSession plugs in here: runTo(k), mapAfter(k), poseOf(k).
void advanceToStep(const Dataset& dataset, int k, const OccupancyOptions& options, StepState& state,
                   Progress& progress);

/// The trajectory of stops 0..k for the trajectory view. For now (no registration session yet):
/// prior = the odometry pose with the covariance of the odometry model accumulated from the
/// initial pose (OdometryModel::predict with the default FilterOptions), no measurement,
/// posterior = the ground-truth pose, else the reference pose, with zero covariance (none when
/// the dataset has neither).
std::vector<TrajectoryStop> odometryTrajectory(const Dataset& dataset, int k);

}  // namespace pvgrid::cli
