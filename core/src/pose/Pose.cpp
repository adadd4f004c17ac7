#include "pvgrid/pose/Pose.h"

#include <algorithm>
#include <cmath>

namespace pvgrid {

Pose Pose::fromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw) {
  Pose pose;
  pose.position = Eigen::Vector3d(x, y, z);
  pose.orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  pose.orientation.normalize();
  return pose;
}

Pose Pose::fromVector(const Vector6d& v) {
  return fromXyzRpy(v[0], v[1], v[2], v[3], v[4], v[5]);
}

Pose Pose::fromIsometry(const Eigen::Isometry3d& transform) {
  Pose pose;
  pose.position = transform.translation();
  pose.orientation = Eigen::Quaterniond(transform.linear());
  pose.orientation.normalize();
  return pose;
}

Vector6d Pose::toVector() const {
  const Eigen::Matrix3d r = orientation.toRotationMatrix();
  Vector6d v;
  v.head<3>() = position;
  // R = Rz(yaw) Ry(pitch) Rx(roll): r(2,0) = -sin(pitch).
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  double roll = 0.0;
  double yaw = 0.0;
  if (std::abs(r(2, 0)) < 1.0 - 1e-12) {
    roll = std::atan2(r(2, 1), r(2, 2));
    yaw = std::atan2(r(1, 0), r(0, 0));
  } else {
    // Gimbal lock: only roll - yaw (or roll + yaw) is defined; put it all into yaw.
    yaw = std::atan2(-r(0, 1), r(1, 1));
  }
  v[3] = roll;
  v[4] = pitch;
  v[5] = yaw;
  return v;
}

Eigen::Isometry3d Pose::isometry() const {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = orientation.toRotationMatrix();
  transform.translation() = position;
  return transform;
}

Pose Pose::compose(const Pose& motion) const {
  Pose result;
  result.position = position + orientation * motion.position;
  result.orientation = (orientation * motion.orientation).normalized();
  return result;
}

Pose Pose::inverse() const {
  Pose result;
  result.orientation = orientation.conjugate();
  result.position = -(result.orientation * position);
  return result;
}

Pose Pose::between(const Pose& from, const Pose& to) {
  return from.inverse().compose(to);
}

double Pose::translationDistance(const Pose& other) const {
  return (position - other.position).norm();
}

double Pose::rotationDistance(const Pose& other) const {
  return orientation.angularDistance(other.orientation);
}

Pose interpolate(const Pose& a, const Pose& b, double s) {
  Pose result;
  result.position = (1.0 - s) * a.position + s * b.position;
  result.orientation = a.orientation.slerp(s, b.orientation).normalized();
  return result;
}

}  // namespace pvgrid
