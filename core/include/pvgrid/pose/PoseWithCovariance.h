#pragma once
/// \file PoseWithCovariance.h
/// A Gaussian over poses: a mean pose and a 6x6 covariance of a right (local-frame) perturbation
/// (dt, dtheta) of that mean, see PoseTangent.h for the exact parametrisation.

#include "pvgrid/pose/Pose.h"

namespace pvgrid {

/// A pose estimate: mean and covariance over (x, y, z, roll, pitch, yaw) as a local perturbation:
/// the true pose is retract(mean, delta) with delta ~ N(0, covariance); metres and radians.
struct PoseWithCovariance {
  /// The mean pose.
  Pose mean;
  /// Covariance of delta = (dt, dtheta), metres^2 and radians^2; symmetric positive
  /// semi-definite.
  Matrix6d covariance = Matrix6d::Zero();

  /// Standard deviations: the square roots of the covariance's diagonal.
  Vector6d sigmas() const { return covariance.diagonal().cwiseMax(0.0).cwiseSqrt(); }
  /// A pose with independent per-component standard deviations.
  static PoseWithCovariance fromSigmas(const Pose& mean, const Vector6d& sigmas);
};

/// A diagonal covariance with one sigma for x, y, z (metres) and one for the rotations (radians).
Matrix6d isotropicCovariance(double sigma_translation, double sigma_rotation);

/// The covariance made exactly symmetric: (C + C^T) / 2.
Matrix6d symmetrized(const Matrix6d& covariance);

}  // namespace pvgrid
