#include "pvgrid/pose/OdometryModel.h"

#include <algorithm>
#include <cmath>

#include "pvgrid/Error.h"
#include "pvgrid/pose/PoseTangent.h"

namespace pvgrid {

OdometryModel::OdometryModel(const FilterOptions& options)
    : epsilon_(options.odometry_epsilon),
      floor_translation_(options.odometry_floor_translation),
      floor_rotation_(options.odometry_floor_rotation) {
  if (!(epsilon_ >= 0.0) || !(floor_translation_ >= 0.0) || !(floor_rotation_ >= 0.0)) {
    throw InvalidArgument("odometry epsilon and floors must be >= 0");
  }
}

Vector6d OdometryModel::sigmas(const Pose& motion) const {
  Vector6d u;
  u.head<3>() = motion.position;
  u.tail<3>() = so3Log(motion.orientation);
  Vector6d sigma;
  for (int i = 0; i < 6; ++i) {
    sigma[i] = std::max(epsilon_ * std::abs(u[i]), i < 3 ? floor_translation_ : floor_rotation_);
  }
  return sigma;
}

Matrix6d OdometryModel::covariance(const Pose& motion) const {
  const Vector6d sigma = sigmas(motion);
  return sigma.cwiseProduct(sigma).asDiagonal();
}

PoseWithCovariance OdometryModel::predict(const PoseWithCovariance& previous,
                                          const Pose& motion) const {
  const Matrix6d f = compositionJacobian(motion);
  PoseWithCovariance prior;
  prior.mean = previous.mean.compose(motion);
  prior.covariance = symmetrized(f * previous.covariance * f.transpose() + covariance(motion));
  return prior;
}

}  // namespace pvgrid
