#pragma once
/// \file RegistrationOptions.h
/// Every tunable of a RegistrationSession (docs/registration.md), defaults written once.

#include <cstddef>
#include <string>
#include <vector>

#include "pvgrid/analysis/Metrics.h"
#include "pvgrid/map/OccupancyOptions.h"
#include "pvgrid/pose/FilterOptions.h"
#include "pvgrid/registration/ScanMatcher.h"
#include "pvgrid/sweep/SweepConversion.h"

namespace pvgrid {

/// One stage of the coarse-to-fine matching schedule: the matcher runs each stage in turn,
/// seeded with the result of the previous one; only the last stage gives z_k and R_k.
struct MatchStage {
  /// Voxel downsampling leaf of source and target (metres).
  double voxel_leaf_size = 0.05;
  /// Largest correspondence distance (metres).
  double max_correspondence_distance = 0.5;
  /// Iteration limit of this stage.
  int max_iterations = 50;
  /// The downsampled source is thinned to at most this many points (an even stride); 0 = all.
  std::size_t max_source_points = 0;
};

/// What the sweep of stop k is matched against.
enum class MatchTarget : unsigned char {
  /// The registered clouds of stops 0..k-1 (world frame, downsampled to target_leaf_size).
  RegisteredClouds,
  /// The centres of the grid's occupied cells after stop k-1.
  OccupiedCells,
};

/// "clouds" or "cells".
const char* matchTargetName(MatchTarget target);

/// Options of a RegistrationSession. Metres and radians.
struct RegistrationOptions {
  /// The pose filter: "rbf", "brf", "odometry" or "matching" (poseFilterNames()).
  std::string filter = "rbf";
  /// Options of the pose filter (epsilon, floors, brf sigmas, initial pose).
  FilterOptions filter_options;
  /// The matcher: method, epsilons, acceptance limits (min_inlier_share, max_fitness). Its
  /// leaf, correspondence distance and iteration limit are overridden by each stage of
  /// `schedule`.
  ScanMatcherOptions matcher;
  /// Coarse-to-fine schedule (at least one stage). The defaults recover 20 cm / 5 degree
  /// errors of the odometry on the sample data and the 3DTK scans.
  std::vector<MatchStage> schedule = {
      {0.20, 1.00, 40, 0}, {0.10, 0.40, 40, 8000}, {0.05, 0.15, 60, 15000}};
  /// What the sweep is matched against.
  MatchTarget target = MatchTarget::RegisteredClouds;
  /// RegisteredClouds: each registered stop's hits are kept downsampled to this leaf (metres).
  double target_leaf_size = 0.02;
  /// Hits farther than this from the sensor are not matched (metres; 0 = all). Far regions are
  /// sparse and noisy (beam spacing and range noise grow with the range), yet after the voxel
  /// downsampling each of their points weighs as much as a near one: on the 3DTK scans, matching
  /// every hit puts stop 1 58 mm / 1.42 deg from the .frames pose, 15 m 35 mm / 0.76 deg
  /// (docs/registration.md). Rooms are far smaller, so indoors this cuts nothing.
  double match_max_range = 15.0;
  /// Options of the grid (resolution, mode; relaxed by default). occupancy.sigma_pose (0 by
  /// default) is a fixed extra uncertainty of every sweep; see pose_sigma_of_map.
  OccupancyOptions occupancy = defaultOccupancy();
  /// Relaxed mode: each sweep is integrated with sigma^2 = sigma_range(r)^2 + sigma_post^2 +
  /// occupancy.sigma_pose^2, sigma_post^2 the mean of the posterior's x, y, z variances (true),
  /// or without sigma_post (false).
  bool pose_sigma_of_map = true;
  /// sigma_pose used in the map is at most this (metres): a stop whose match failed and whose
  /// prior is wide would otherwise smear the whole sweep.
  double max_map_sigma_pose = 0.05;
  /// The first stop defines the map frame: its pose is U_0 with the initial sigmas of
  /// filter_options (true), or the filter's prior from U_0 with the odometry noise (false).
  bool anchor_first_stop = true;
  /// Sweep to cloud conversion.
  SweepConversionOptions conversion;
  /// Compute the gradient of the probability field around each sweep (the "gradient" part of
  /// the runtime); the field itself is not kept.
  bool compute_gradient = true;
  /// The gradient is computed over the sweep's hit bounds, cut to this distance (metres) around
  /// the robot on each axis.
  double gradient_radius = 5.0;
  /// Keep the transform of every matcher iteration in the StepRecord (replay).
  bool keep_iterations = true;
  /// Evaluate accuracy against the dataset's ground-truth scene after every step (when it has
  /// one); the final figures are always cheap to get with evaluateAccuracy.
  bool evaluate_accuracy = true;
  /// G of the accuracy: true (default) = the visible surfaces, the true surface cells that the
  /// beams of stops 0..k hit when cast from their true poses without noise (what a perfect
  /// registration can see; box faces resting on the floor or against each other, tops above
  /// the sensor's view do not count); false = every surface cell in the map's bounds
  /// (evaluateAccuracy with `accuracy`). Needs Stop::truth for the visible surfaces.
  bool accuracy_visible_surfaces = true;
  /// Occupied threshold and tolerance of the accuracy (region: only when
  /// accuracy_visible_surfaces is false).
  AccuracyOptions accuracy;

  /// The relaxed 5 cm grid the session builds by default: hits spread over 2 sigma (not the
  /// grid's default 3, whose faint tails behind a surface end up occupied: F1 0.95 instead of
  /// 0.99 on the sample data, docs/registration.md).
  static OccupancyOptions defaultOccupancy() {
    OccupancyOptions o;
    o.mode = OccupancyMode::Relaxed;
    o.spread_sigmas = 2.0;
    return o;
  }
  /// Throws InvalidArgument naming the first option out of range.
  void validate() const;
};

}  // namespace pvgrid
