#pragma once
/// \file SweepConversion.h
/// Sweep to point cloud: per-beam timing, tilt interpolation, optional de-skew (method.md).

#include "pvgrid/sweep/Cloud.h"
#include "pvgrid/sweep/SensorModel.h"
#include "pvgrid/sweep/Sweep.h"

namespace pvgrid {

/// How a sweep becomes a cloud.
struct SweepConversionOptions {
  /// Interpolate the robot pose per beam between pose_initial and pose_final (when both exist).
  bool deskew = true;
  /// Keep no-return beams as free-space rays (NoReturn) instead of dropping them.
  bool keep_no_return = true;
};

/// Converts a sweep into a cloud in the robot frame at t_initial:
/// p = T_mount * R_tilt(phi(t')) * (o + s), s = r (cos theta_j, sin theta_j, 0);
/// the ray origin of each beam is T_mount * R_tilt(phi(t')) * o. With de-skew, each beam is first
/// moved by the robot's motion between t_initial and its own time t'.
Cloud sweepToCloud(const Sweep& sweep, const SensorModel& sensor,
                   const SweepConversionOptions& options = {});

}  // namespace pvgrid
