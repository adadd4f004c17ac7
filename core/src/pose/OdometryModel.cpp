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

namespace {

/// G = d localDifference(U(v), U(v + dv)) / d dv at dv = 0, for the command vector v = (x, y, z,
/// roll, pitch, yaw) of U (Pose::toVector): how noise added to the command's components (in
/// stop k-1's frame, as the simulator and method.md define it) appears in the tangent of the
/// pose reached. Translation: R_U^T; rotation: the body-frame rates of the Euler angles of
/// R = Rz(yaw) Ry(pitch) Rx(roll).
Matrix6d commandNoiseJacobian(const Pose& motion) {
  const Vector6d v = motion.toVector();
  const double sr = std::sin(v[3]), cr = std::cos(v[3]);
  const double sp = std::sin(v[4]), cp = std::cos(v[4]);
  Matrix6d g = Matrix6d::Zero();
  g.topLeftCorner<3, 3>() = motion.orientation.toRotationMatrix().transpose();
  g.bottomRightCorner<3, 3>() << 1.0, 0.0, -sp, 0.0, cr, sr * cp, 0.0, -sr, cr * cp;
  return g;
}

}  // namespace

Vector6d OdometryModel::sigmas(const Pose& motion) const {
  const Vector6d u = motion.toVector();
  Vector6d sigma;
  for (int i = 0; i < 6; ++i) {
    sigma[i] = std::max(epsilon_ * std::abs(u[i]), i < 3 ? floor_translation_ : floor_rotation_);
  }
  return sigma;
}

Matrix6d OdometryModel::covariance(const Pose& motion) const {
  const Vector6d sigma = sigmas(motion);
  const Matrix6d g = commandNoiseJacobian(motion);
  return symmetrized(g * sigma.cwiseProduct(sigma).asDiagonal() * g.transpose());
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
