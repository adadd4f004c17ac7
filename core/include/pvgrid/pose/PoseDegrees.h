#pragma once
/// \file PoseDegrees.h
/// A pose and its one-sigma as people read them: x, y, z in metres and roll, pitch, yaw in
/// degrees, R = Rz(yaw) Ry(pitch) Rx(roll). The one convention of `pvgrid build --json`'s
/// "pose" / "pose_sigma" and the workbench's poses table.

#include "pvgrid/Units.h"
#include "pvgrid/pose/Pose.h"
#include "pvgrid/pose/PoseWithCovariance.h"

namespace pvgrid {

/// (x, y, z, roll, pitch, yaw) of `pose`: metres and degrees, R = Rz(yaw) Ry(pitch) Rx(roll),
/// pitch in [-90, 90] (Pose::toVector with the angles in degrees).
inline Vector6d poseInDegrees(const Pose& pose) {
  Vector6d v = pose.toVector();
  for (int i = 3; i < 6; ++i)
    v[i] = radToDeg(v[i]);
  return v;
}

/// One sigma of (x, y, z, roll, pitch, yaw) of `estimate`: metres and degrees (the square roots
/// of the covariance's diagonal, a local perturbation; see PoseWithCovariance).
inline Vector6d sigmasInDegrees(const PoseWithCovariance& estimate) {
  Vector6d s = estimate.sigmas();
  for (int i = 3; i < 6; ++i)
    s[i] = radToDeg(s[i]);
  return s;
}

}  // namespace pvgrid
