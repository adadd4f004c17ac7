#pragma once
/// \file FilterOptions.h
/// Every tunable of the pose filters, with the defaults written once.

#include <string>

#include "pvgrid/Units.h"
#include "pvgrid/pose/Pose.h"

namespace pvgrid {

/// Options of the pose filters (rbf, brf, odometry, matching). Metres and radians.
struct FilterOptions {
  /// epsilon: odometry noise grows with the motion, sigma_U = epsilon * |U_k| per component.
  double odometry_epsilon = 0.05;
  /// Smallest odometry sigma of x, y, z (metres), also for a zero motion.
  double odometry_floor_translation = 0.005;
  /// Smallest odometry sigma of the rotations (radians).
  double odometry_floor_rotation = degToRad(0.2);

  /// Added in quadrature to every measurement's sigmas of x, y, z: a scan matcher's Hessian
  /// covariance ignores correlated errors (wrong associations, sensor bias) and is far too small.
  double measurement_floor_translation = 0.005;
  /// Added in quadrature to every measurement's rotation sigmas (radians).
  double measurement_floor_rotation = degToRad(0.1);
  /// A measurement whose squared Mahalanobis distance from the prior exceeds this is ignored
  /// (rbf, brf); 0 disables the gate. 22.46 is the 99.9 % quantile of chi^2 with 6 dof.
  double measurement_gate = 0.0;

  /// brf: fixed sigma of x, y, z of the prior around the commanded pose (metres).
  double brf_sigma_translation = 0.10;
  /// brf: fixed sigma of the rotations of that prior (radians).
  double brf_sigma_rotation = degToRad(3.0);

  /// Pose before stop 0 (stop 0's U_0 is applied to it); the world origin by default.
  Pose initial_pose;
  /// Sigma of x, y, z of the initial pose (metres).
  double initial_sigma_translation = 0.001;
  /// Sigma of the rotations of the initial pose (radians).
  double initial_sigma_rotation = degToRad(0.05);
};

}  // namespace pvgrid
