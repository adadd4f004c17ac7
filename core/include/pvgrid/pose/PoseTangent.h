#pragma once
/// \file PoseTangent.h
/// The tangent parametrisation of pose uncertainty that every covariance in pvgrid uses.
///
/// A perturbation delta = (dt, dtheta) (metres, radians) acts on the RIGHT of a pose T = (R, t),
/// in T's own frame: retract(T, delta) = T (+) (dt, Exp(dtheta)), that is
///   position    t' = t + R * dt,
///   orientation R' = R * Exp(dtheta)   (dtheta a rotation vector about T's own x, y, z axes).
/// The inverse is localDifference(T, T') = (R^T (t' - t), Log(R^T R')). A 6x6 covariance over
/// (x, y, z, roll, pitch, yaw) in pvgrid is the covariance of this delta: rows 0-2 translation
/// in the robot frame, rows 3-5 small rotations about the robot's x (roll), y (pitch) and z (yaw)
/// axes. For small attitudes they equal the Euler-angle perturbations; they are not Euler angles.

#include <Eigen/Core>

#include "pvgrid/pose/Pose.h"

namespace pvgrid {

/// The skew-symmetric matrix [v]x with [v]x * w = v x w.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

/// Rotation of a rotation vector (axis times angle, radians).
Eigen::Quaterniond so3Exp(const Eigen::Vector3d& rotation_vector);

/// Rotation vector (angle in [0, pi]) of a rotation.
Eigen::Vector3d so3Log(const Eigen::Quaterniond& rotation);

/// Inverse right Jacobian of SO(3): Log(Exp(phi) Exp(e)) = phi + J_r^-1(phi) e + O(e^2).
Eigen::Matrix3d so3RightJacobianInverse(const Eigen::Vector3d& phi);

/// T (+) (dt, Exp(dtheta)): applies a right (local-frame) perturbation to `pose`.
Pose retract(const Pose& pose, const Vector6d& delta);

/// The perturbation that carries `from` into `to`: retract(from, localDifference(from, to)) == to.
Vector6d localDifference(const Pose& from, const Pose& to);

/// F of the prediction mu_1 = mu_{k-1} (+) U: the perturbation of mu_{k-1} seen in the frame of
/// mu_1 is F * delta_{k-1}, with F = [[R_U^T, -R_U^T [t_U]x], [0, R_U^T]] (the inverse adjoint
/// of U in this parametrisation). Exact to first order in delta.
Matrix6d compositionJacobian(const Pose& motion);

/// H with localDifference(A, B (+) n) = localDifference(A, B) + H n + O(n^2), where `difference`
/// = localDifference(A, B): H = blockdiag(R_D, J_r^-1(dtheta_D)) for D = A^-1 B. Maps a
/// covariance given in B's tangent into A's tangent.
Matrix6d differenceJacobian(const Pose& difference);

}  // namespace pvgrid
