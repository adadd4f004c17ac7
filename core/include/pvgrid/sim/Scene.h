#pragma once
/// \file Scene.h
/// A ground-truth scene: an enclosed room with boxes, the stops of the robot, and how the virtual
/// laser sweeps (the scene JSON of docs/formats.md). Metres, right-handed, z up.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "pvgrid/pose/Pose.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid {

/// An oriented box standing upright: rotated by yaw about z around its centre.
struct SceneBox {
  /// Centre, metres.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  /// Edge lengths along its own x, y, z, metres.
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  /// Rotation about z, radians.
  double yaw = 0.0;
};

/// How the virtual tilt unit sweeps.
struct SweepPlan {
  /// Tilt at the first line, radians.
  double tilt_start = -0.7853981633974483;  // -45 deg
  /// Tilt at the last line, radians.
  double tilt_end = 0.7853981633974483;  // +45 deg
  /// Number of scan lines per sweep.
  int lines = 181;
};

/// Noise of the virtual sensor and of the robot's odometry.
struct SceneNoise {
  /// One-sigma range noise, metres (negative: use the sensor model's sigma_range(r)).
  double range_sigma = -1.0;
  /// Odometry error coefficient epsilon: sigma_U = epsilon * |U_k| per component.
  double odometry_epsilon = 0.02;
  /// Share of beams that randomly give no return.
  double dropout = 0.002;
};

/// A complete scene description.
struct Scene {
  /// The enclosing room (inner faces are walls, floor and ceiling); none means open space.
  std::optional<Aabb> room;
  /// Obstacles.
  std::vector<SceneBox> boxes;
  /// Predetermined stops (true poses of the robot).
  std::vector<Pose> stops;
  /// Sweep plan.
  SweepPlan sweep;
  /// Noise model.
  SceneNoise noise;
};

}  // namespace pvgrid
