#pragma once
/// \file SensorModel.h
/// The parameters of a tilted 2D laser, Hokuyo UTM-30LX by default (method.md, "Sensor").

#include <string>

#include <Eigen/Core>

#include "pvgrid/pose/Pose.h"

namespace pvgrid {

/// What a single measured range means.
enum class BeamKind : unsigned char {
  Hit,       ///< A return within [range_min, range_max]: free space up to it, a hit at it.
  NoReturn,  ///< 0, NaN, +inf or above range_max: free space only, never a hit.
  Invalid,   ///< Below range_min (near-field garbage): ignored entirely.
};

/// A 2D laser scanner on a tilt unit. All angles in radians, lengths in metres, times in seconds.
struct SensorModel {
  /// Human-readable model name.
  std::string name = "Hokuyo UTM-30LX";
  /// Number of steps (beams) per scan line.
  int beams = 1081;
  /// Angle of step 0 in the scan plane (step 540 of 1081 points straight ahead).
  double angle_min = -2.356194490192345;  // -135 deg
  /// Angle between consecutive steps.
  double angle_increment = 0.004363323129985824;  // 0.25 deg
  /// Shortest valid range.
  double range_min = 0.1;
  /// Longest valid range; beyond it a reading is "no return".
  double range_max = 30.0;
  /// Time between the starts of two scan lines (40 Hz).
  double line_period = 0.025;
  /// Time between two consecutive steps of one line (25 ms / 1440 steps per revolution).
  double beam_time_increment = 0.025 / 1440.0;
  /// Range up to which the near-range figures below apply.
  double near_limit = 10.0;
  /// Accuracy (bound of the systematic error) up to near_limit.
  double accuracy_near = 0.030;
  /// Accuracy beyond near_limit.
  double accuracy_far = 0.050;
  /// Repeatability (one sigma) up to near_limit.
  double sigma_near = 0.010;
  /// Repeatability (one sigma) beyond near_limit.
  double sigma_far = 0.030;
  /// Offset `o` of the optical centre from the tilt axis, in the scan frame.
  Eigen::Vector3d optical_offset = Eigen::Vector3d::Zero();
  /// Axis of the tilt rotation R_tilt(phi), in the tilt unit's frame (unit vector).
  Eigen::Vector3d tilt_axis = Eigen::Vector3d::UnitY();
  /// T_mount: places the tilt unit on the robot.
  Pose mount;

  /// The Hokuyo UTM-30LX defaults.
  static SensorModel hokuyoUtm30lx() { return {}; }
  /// A SICK LMS-style 180 degree, 0.5 degree scanner (361 steps, 80 m).
  static SensorModel sickLms();

  /// In-plane angle theta_j of step j.
  double angleOf(int step) const { return angle_min + step * angle_increment; }
  /// Angle of the last step.
  double angleMax() const { return angleOf(beams - 1); }
  /// One-sigma range noise sigma_range(r) of the sensor model at range r.
  double rangeSigma(double range) const { return range <= near_limit ? sigma_near : sigma_far; }
  /// Classifies one reading.
  BeamKind classify(double range) const;
  /// Throws InvalidArgument naming the first inconsistent parameter.
  void validate() const;
};

}  // namespace pvgrid
