#include "pvgrid/pose/PoseTangent.h"

#include <cmath>

namespace pvgrid {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Quaterniond so3Exp(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  // sin(angle / 2) / angle, with its series near zero.
  const double half_sinc =
      angle < 1e-8 ? 0.5 - angle * angle / 48.0 : std::sin(0.5 * angle) / angle;
  Eigen::Quaterniond q;
  q.w() = std::cos(0.5 * angle);
  q.vec() = half_sinc * rotation_vector;
  return q.normalized();
}

Eigen::Vector3d so3Log(const Eigen::Quaterniond& rotation) {
  Eigen::Quaterniond q = rotation.normalized();
  if (q.w() < 0.0)
    q.coeffs() = -q.coeffs();  // the same rotation, angle in [0, pi]
  const double n = q.vec().norm();
  if (n < 1e-10)
    return (2.0 / q.w()) * q.vec();
  return (2.0 * std::atan2(n, q.w()) / n) * q.vec();
}

Eigen::Matrix3d so3RightJacobianInverse(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  const Eigen::Matrix3d k = skew(phi);
  double c = 1.0 / 12.0;  // limit of the coefficient below for angle -> 0
  if (angle > 1e-5) {
    c = 1.0 / (angle * angle) - (1.0 + std::cos(angle)) / (2.0 * angle * std::sin(angle));
  }
  return Eigen::Matrix3d::Identity() + 0.5 * k + c * k * k;
}

Pose retract(const Pose& pose, const Vector6d& delta) {
  Pose result;
  result.position = pose.position + pose.orientation * delta.head<3>();
  result.orientation = (pose.orientation * so3Exp(delta.tail<3>())).normalized();
  return result;
}

Vector6d localDifference(const Pose& from, const Pose& to) {
  const Eigen::Quaterniond inverse = from.orientation.conjugate();
  Vector6d delta;
  delta.head<3>() = inverse * (to.position - from.position);
  delta.tail<3>() = so3Log(inverse * to.orientation);
  return delta;
}

Matrix6d compositionJacobian(const Pose& motion) {
  const Eigen::Matrix3d rt = motion.orientation.toRotationMatrix().transpose();
  Matrix6d f = Matrix6d::Zero();
  f.topLeftCorner<3, 3>() = rt;
  f.topRightCorner<3, 3>() = -rt * skew(motion.position);
  f.bottomRightCorner<3, 3>() = rt;
  return f;
}

Matrix6d differenceJacobian(const Pose& difference) {
  Matrix6d h = Matrix6d::Zero();
  h.topLeftCorner<3, 3>() = difference.orientation.toRotationMatrix();
  h.bottomRightCorner<3, 3>() = so3RightJacobianInverse(so3Log(difference.orientation));
  return h;
}

}  // namespace pvgrid
