#pragma once
/// \file GaussianFusion.h
/// Fusion of two Gaussian estimates of the same quantity: the thesis's per-component formula and
/// its matrix form, a Kalman update of a 6-DoF pose carried out on the manifold.

#include "pvgrid/pose/PoseWithCovariance.h"

namespace pvgrid {

/// A scalar Gaussian N(mean, variance).
struct Gaussian1d {
  /// mu.
  double mean = 0.0;
  /// sigma^2.
  double variance = 1.0;
};

/// The thesis's fusion of N(mu_1, sigma_1^2) and N(mu_2, sigma_2^2):
/// mu_new = (sigma_2^2 mu_1 + sigma_1^2 mu_2) / (sigma_1^2 + sigma_2^2),
/// sigma_new^2 = sigma_1^2 sigma_2^2 / (sigma_1^2 + sigma_2^2).
/// Throws InvalidArgument when a variance is negative or both are zero.
Gaussian1d fuseGaussians(const Gaussian1d& first, const Gaussian1d& second);

/// The result of fusing a prior pose with a pose measurement.
struct PoseFusion {
  /// The fused estimate, covariance in the posterior mean's tangent (see fusePoses).
  PoseWithCovariance posterior;
  /// The residual localDifference(prior.mean, measurement.mean) ("innovation").
  Vector6d innovation = Vector6d::Zero();
  /// Kalman gain K = Sigma_1 (Sigma_1 + R')^-1.
  Matrix6d gain = Matrix6d::Zero();
  /// Squared Mahalanobis distance innovation^T (Sigma_1 + R')^-1 innovation (chi^2, 6 dof).
  double mahalanobis_squared = 0.0;
};

/// Kalman update of `prior` with a direct measurement of the pose, on the manifold:
/// r = localDifference(prior.mean, measurement.mean) = log(prior^-1 * measurement);
/// R' = H R H^T (the measurement covariance moved into the prior's tangent, differenceJacobian);
/// K = Sigma_1 (Sigma_1 + R')^-1; mu_new = retract(mu_1, K r);
/// Sigma_new = (I - K) Sigma_1 (I - K)^T + K R' K^T (Joseph form, symmetric).
/// Sigma_new is kept in the tangent of mu_new without the second-order re-linearisation from
/// mu_1 to mu_new (the usual error-state approximation). With diagonal covariances and a
/// residual along one axis, each component reduces to fuseGaussians.
/// Throws InvalidArgument when Sigma_1 + R' is not positive definite.
PoseFusion fusePoses(const PoseWithCovariance& prior, const PoseWithCovariance& measurement);

}  // namespace pvgrid
