#include <cmath>
#include <vector>

#include "pvgrid/sim/Simulator.h"

namespace pvgrid {
namespace {

/// A range as the CSV stores it: millimetre resolution, float.
float roundToMillimetre(double range) {
  const double mm = std::round(range * 1000.0);
  // A real sensor never reports exactly 0 for a return; keep it a (too near) reading.
  return static_cast<float>((mm < 1.0 ? 1.0 : mm) / 1000.0);
}

}  // namespace

Sweep plannedSweep(const SweepPlan& plan, const SensorModel& sensor) {
  Sweep sweep;
  sweep.t_initial = 0.0;
  const int lines = plan.lines > 0 ? plan.lines : 0;
  sweep.t_final =
      lines > 0 ? (lines - 1) * sensor.line_period + (sensor.beams - 1) * sensor.beam_time_increment
                : 0.0;
  sweep.phi_start = plan.tilt_start;
  sweep.phi_end = plan.tilt_end;
  sweep.lines.resize(static_cast<std::size_t>(lines));
  for (int i = 0; i < lines; ++i)
    sweep.lines[i].time = i * sensor.line_period;
  return sweep;
}

Sweep simulateSweep(const SceneRayCaster& caster, const Pose& robot, const SweepPlan& plan,
                    const SceneNoise& noise, const SensorModel& sensor, Random& random) {
  Sweep sweep = plannedSweep(plan, sensor);
  const int beams = sensor.beams;
  std::vector<double> cos_theta(beams);
  std::vector<double> sin_theta(beams);
  for (int j = 0; j < beams; ++j) {
    cos_theta[j] = std::cos(sensor.angleOf(j));
    sin_theta[j] = std::sin(sensor.angleOf(j));
  }
  const Eigen::Isometry3d mount = sensor.mount.isometry();
  const Eigen::Vector3d& o = sensor.optical_offset;

  for (std::size_t i = 0; i < sweep.lines.size(); ++i) {
    SweepLine& line = sweep.lines[i];
    line.ranges.resize(beams);
    for (int j = 0; j < beams; ++j) {
      // The same geometry as sweepToCloud: p = T_mount * R_tilt(phi(t')) * (o + s).
      const double t = line.time + j * sensor.beam_time_increment;
      const double phi = sweep.tiltAt(i, t);
      const Eigen::Matrix3d tilt = Eigen::AngleAxisd(phi, sensor.tilt_axis).toRotationMatrix();
      const Eigen::Vector3d origin = robot.transformPoint(mount * (tilt * o));
      const Eigen::Vector3d direction =
          robot.rotate(mount.linear() * (tilt * Eigen::Vector3d(cos_theta[j], sin_theta[j], 0.0)))
              .normalized();

      // Always two draws per beam, so the stream does not depend on the geometry.
      const double dropout_draw = random.uniform();
      const double noise_draw = random.normal();

      const auto hit = caster.cast(origin, direction, sensor.range_max);
      if (!hit || dropout_draw < noise.dropout) {
        line.ranges[j] = 0.0f;
        continue;
      }
      const double sigma =
          noise.range_sigma >= 0.0 ? noise.range_sigma : sensor.rangeSigma(hit->distance);
      line.ranges[j] = roundToMillimetre(hit->distance + sigma * noise_draw);
    }
  }
  return sweep;
}

}  // namespace pvgrid
