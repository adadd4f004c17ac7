#pragma once
/// \file Sweep.h
/// One 3D sweep of a tilted 2D laser: scan lines with their time and tilt (method.md symbols).

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "pvgrid/pose/Pose.h"

namespace pvgrid {

/// One scan line: the ranges of one revolution of the 2D laser at one tilt.
struct SweepLine {
  /// t'_initial(i): time of the line's step 0, seconds.
  double time = 0.0;
  /// Recorded tilt phi of the line, radians; NaN means "interpolate from the sweep's timing".
  double tilt = std::numeric_limits<double>::quiet_NaN();
  /// One range per step, metres; 0, NaN, inf or > range_max are no-return readings.
  std::vector<float> ranges;
  /// Optional intensities, one per step (empty when not recorded).
  std::vector<float> intensities;

  /// True when the tilt was recorded for this line.
  bool hasTilt() const { return !std::isnan(tilt); }
};

/// A whole sweep, from t_initial to t_final while the tilt goes from phi_start to phi_end.
struct Sweep {
  /// Start time of the sweep, seconds.
  double t_initial = 0.0;
  /// End time of the sweep, seconds.
  double t_final = 0.0;
  /// Tilt at t_initial, radians.
  double phi_start = 0.0;
  /// Tilt at t_final, radians.
  double phi_end = 0.0;
  /// The scan lines in time order.
  std::vector<SweepLine> lines;
  /// Robot pose at t_initial and t_final (for de-skewing), when the robot moved during the sweep.
  std::optional<Pose> pose_initial;
  /// See pose_initial.
  std::optional<Pose> pose_final;

  /// phi(t') by linear interpolation between (t_initial, phi_start) and (t_final, phi_end).
  double interpolatedTilt(double t) const;
  /// The tilt that applies to line i at time t: recorded if present, else interpolated.
  double tiltAt(std::size_t line, double t) const;
  /// Total number of readings over all lines.
  std::size_t readingCount() const;
};

}  // namespace pvgrid
