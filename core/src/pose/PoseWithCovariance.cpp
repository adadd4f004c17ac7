#include "pvgrid/pose/PoseWithCovariance.h"

namespace pvgrid {

PoseWithCovariance PoseWithCovariance::fromSigmas(const Pose& mean, const Vector6d& sigmas) {
  PoseWithCovariance estimate;
  estimate.mean = mean;
  estimate.covariance = sigmas.cwiseProduct(sigmas).asDiagonal();
  return estimate;
}

Matrix6d isotropicCovariance(double sigma_translation, double sigma_rotation) {
  Vector6d variances;
  variances.head<3>().setConstant(sigma_translation * sigma_translation);
  variances.tail<3>().setConstant(sigma_rotation * sigma_rotation);
  return variances.asDiagonal();
}

Matrix6d symmetrized(const Matrix6d& covariance) {
  return 0.5 * (covariance + covariance.transpose());
}

}  // namespace pvgrid
