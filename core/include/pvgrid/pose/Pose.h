#pragma once
/// \file Pose.h
/// A rigid 6-DoF pose (position and orientation) in pvgrid's right-handed metre frame, z up.
/// Euler angles follow R = Rz(yaw) * Ry(pitch) * Rx(roll).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pvgrid {

/// A 6-vector (x, y, z, roll, pitch, yaw): metres and radians.
using Vector6d = Eigen::Matrix<double, 6, 1>;
/// A 6x6 covariance over (x, y, z, roll, pitch, yaw).
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// A rigid transform from a local frame into a parent frame: p_parent = R * p_local + t.
struct Pose {
  /// Translation t, metres.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// Rotation R, unit quaternion.
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  /// The identity pose.
  static Pose identity() { return {}; }
  /// From x, y, z (metres) and roll, pitch, yaw (radians), R = Rz(yaw) Ry(pitch) Rx(roll).
  static Pose fromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw);
  /// From a 6-vector (x, y, z, roll, pitch, yaw) in metres and radians.
  static Pose fromVector(const Vector6d& v);
  /// From an isometry (its linear part must be a rotation).
  static Pose fromIsometry(const Eigen::Isometry3d& transform);

  /// (x, y, z, roll, pitch, yaw), metres and radians; pitch in [-pi/2, pi/2].
  Vector6d toVector() const;
  /// As an isometry.
  Eigen::Isometry3d isometry() const;
  /// The 4x4 homogeneous matrix.
  Eigen::Matrix4d matrix() const { return isometry().matrix(); }

  /// This pose followed by a motion expressed in this pose's frame: the "(+)" of method.md.
  Pose compose(const Pose& motion) const;
  /// The inverse transform.
  Pose inverse() const;
  /// The motion from `from` to `to`, in `from`'s frame: from.compose(between(from, to)) == to.
  static Pose between(const Pose& from, const Pose& to);

  /// Applies the transform to a point.
  Eigen::Vector3d transformPoint(const Eigen::Vector3d& p) const {
    return orientation * p + position;
  }
  /// Rotates a direction (no translation).
  Eigen::Vector3d rotate(const Eigen::Vector3d& v) const { return orientation * v; }

  /// Euclidean distance between the positions, metres.
  double translationDistance(const Pose& other) const;
  /// Angle of the relative rotation, radians, in [0, pi].
  double rotationDistance(const Pose& other) const;
};

/// Interpolates between `a` (s = 0) and `b` (s = 1): linear translation, slerp rotation.
Pose interpolate(const Pose& a, const Pose& b, double s);

}  // namespace pvgrid
