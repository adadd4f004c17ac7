#pragma once
/// \file OdometryModel.h
/// The odometry (command) model: U_k with error coefficient epsilon, its covariance Q(U_k), and
/// the prediction mu_1 = mu_{k-1} (+) U_k with its covariance.

#include "pvgrid/pose/FilterOptions.h"
#include "pvgrid/pose/PoseWithCovariance.h"

namespace pvgrid {

/// Noise of a commanded motion U_k, growing with the motion.
class OdometryModel {
 public:
  /// Takes epsilon and the floors from `options`; throws InvalidArgument when one is negative.
  explicit OdometryModel(const FilterOptions& options = {});

  /// sigma_U per component of the command vector U_k = (x, y, z, roll, pitch, yaw)
  /// (Pose::toVector, the components the odometry reports and the simulator perturbs):
  /// max(epsilon * |U_k,i|, floor), floors of translation and rotation from the options.
  Vector6d sigmas(const Pose& motion) const;
  /// Q(U_k) = G diag(sigma_U^2) G^T: the noise of the command's components (translation in the
  /// frame of stop k-1, Euler angles) carried into the tangent of the pose reached after the
  /// motion (PoseTangent.h), G = d localDifference(U, U(v + dv)) / d dv. G rotates the
  /// translation noise by R_U^T: a turn of 6 degrees moves 10 % of the forward sigma into y.
  Matrix6d covariance(const Pose& motion) const;
  /// mu_1 = mu_{k-1} (+) U_k and Sigma_1 = F Sigma_{k-1} F^T + Q(U_k), F =
  /// compositionJacobian(U_k): the covariance is carried through the composition exactly to first
  /// order.
  PoseWithCovariance predict(const PoseWithCovariance& previous, const Pose& motion) const;

 private:
  double epsilon_;
  double floor_translation_;
  double floor_rotation_;
};

}  // namespace pvgrid
