#pragma once
/// \file StepRecord.h
/// What one step of a RegistrationSession did: prior, measurement and posterior, the match, the
/// time of each part, the map's cell counts, compression and accuracy.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "pvgrid/analysis/Metrics.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/pose/PoseWithCovariance.h"

namespace pvgrid {

/// Wall time of the parts of one step, milliseconds.
struct StepTimings {
  /// Sweep to cloud (sensor model, per-beam timing); copying a stored cloud for cloud inputs.
  double conversion_ms = 0.0;
  /// Building the target and running the matcher (all stages).
  double matching_ms = 0.0;
  /// The pose filter.
  double fusion_ms = 0.0;
  /// Integration of the sweep into the grid (relaxed mode with the posterior's sigma).
  double integration_ms = 0.0;
  /// Gradient of the probability field around the sweep.
  double gradient_ms = 0.0;
  /// Adding the registered sweep to the matching targets of the next stops (its 2 cm
  /// centroids into the per-stage voxel sums).
  double target_ms = 0.0;
  /// Accuracy evaluation and bookkeeping (cell counts, history); not part of the registration
  /// proper.
  double evaluation_ms = 0.0;
  /// conversion + matching + fusion + integration + gradient + target (what the thesis calls the
  /// runtime of one registration); evaluation_ms is not included.
  double step_ms = 0.0;
};

/// The scan match of one step.
struct MatchSummary {
  /// True when a match was run (not for stop 0, which has no map, nor for the odometry filter).
  bool attempted = false;
  /// True when the final stage converged and passed the fitness and inlier limits.
  bool accepted = false;
  /// Why it was not accepted (empty when accepted or not attempted).
  std::string reason;
  /// Mean squared correspondence distance of the final stage (m^2).
  double fitness = 0.0;
  /// Share of source points with a correspondence in the final stage.
  double inlier_share = 0.0;
  /// Iterations of all stages together.
  int iterations = 0;
  /// Stages run.
  int stages = 0;
  /// Downsampled source and target points of the final stage.
  std::size_t source_points = 0;
  /// See source_points.
  std::size_t target_points = 0;
  /// The robot's world pose after each iteration of each stage, in order (replay); empty unless
  /// RegistrationOptions::keep_iterations.
  std::vector<Pose> iteration_poses;
};

/// One step k of a registration session.
struct StepRecord {
  /// Stop index k.
  int stop = -1;
  /// Name of the stop.
  std::string stop_name;
  /// The filter that made this step ("rbf", ...).
  std::string filter;
  /// The prior at stop k (from U_k and epsilon, or brf's fixed prior).
  PoseWithCovariance prior;
  /// z_k and R_k (from the matcher, before the measurement floor), when the match was accepted.
  std::optional<PoseWithCovariance> measurement;
  /// The posterior: the pose the sweep was integrated with.
  PoseWithCovariance posterior;
  /// True when the measurement went into the posterior.
  bool measurement_used = false;
  /// The scan match.
  MatchSummary match;
  /// Time of each part.
  StepTimings timings;
  /// Beams and Hit points of the sweep.
  std::size_t beams = 0;
  /// See beams.
  std::size_t points = 0;
  /// Hits of all stops 0..k (the raw points the map was built from).
  std::size_t total_points = 0;
  /// sigma_pose the sweep was integrated with (metres).
  double map_sigma_pose = 0.0;
  /// What the integration did.
  IntegrationStats integration;
  /// Cells of the map after this step.
  CellCounts cells;
  /// Compression of the map after this step against total_points.
  CompressionMetrics compression;
  /// Accuracy of the map after this step, when the dataset has a ground-truth scene.
  std::optional<AccuracyMetrics> accuracy;
  /// Error of the posterior mean against Stop::truth, when known.
  std::optional<PoseError> pose_error;
  /// Difference of the posterior mean from Stop::reference (e.g. 3DTK .frames), when known.
  std::optional<PoseError> reference_error;
};

}  // namespace pvgrid
