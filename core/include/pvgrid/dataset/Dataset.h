#pragma once
/// \file Dataset.h
/// The stops of a recording in order: each stop's sweep (or already converted cloud), the
/// odometry command U_k, optional ground-truth and reference poses; optional ground-truth scene.

#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "pvgrid/pose/Pose.h"
#include "pvgrid/sim/Scene.h"
#include "pvgrid/sweep/Cloud.h"
#include "pvgrid/sweep/SensorModel.h"
#include "pvgrid/sweep/Sweep.h"

namespace pvgrid {

/// One predetermined stop of the robot.
struct Stop {
  /// A short name ("stop 3", "scan002").
  std::string name;
  /// The file the stop's data came from.
  std::string source;
  /// The raw sweep, or a cloud already in the robot frame (3DTK scans, PCD/PLY/XYZ files).
  std::variant<Sweep, Cloud> data;
  /// U_k: the commanded motion from stop k-1 to stop k, in stop k-1's frame
  /// (for stop 0: from the world origin to stop 0).
  Pose odometry;
  /// Ground-truth pose in the world frame, when known (simulated data).
  std::optional<Pose> truth;
  /// A reference registration's pose (for example 3DTK's .frames), not ground truth.
  std::optional<Pose> reference;

  /// True when the stop holds a raw sweep.
  bool hasSweep() const { return std::holds_alternative<Sweep>(data); }
};

/// Kinds of input pvgrid reads as a dataset.
enum class DatasetKind { Manifest, ThreeDtk, Sweep, Cloud };

/// Name of a dataset kind, as printed by `pvgrid info` ("dataset", "3dtk", "sweep", "cloud").
const char* datasetKindName(DatasetKind kind);

/// A recording: the sensor and the stops, in order.
struct Dataset {
  /// Where it came from.
  DatasetKind kind = DatasetKind::Manifest;
  /// Path it was loaded from.
  std::string source;
  /// Free-text name.
  std::string name;
  /// The sensor model of all sweeps.
  SensorModel sensor;
  /// The stops in order.
  std::vector<Stop> stops;
  /// Ground-truth scene, when known.
  std::optional<Scene> scene;

  /// Odometry pose of stop k in the world frame: U_0 (+) U_1 (+) ... (+) U_k.
  Pose odometryPose(std::size_t k) const;
  /// Stop k's beams in its robot frame (sweeps are converted with `sensor`).
  Cloud stopCloud(std::size_t k) const;
  /// True when every stop has a ground-truth pose.
  bool hasTruth() const;
};

}  // namespace pvgrid
