#include "pvgrid/sweep/SweepConversion.h"

#include <cmath>
#include <vector>

namespace pvgrid {

Cloud sweepToCloud(const Sweep& sweep, const SensorModel& sensor,
                   const SweepConversionOptions& options) {
  const int beams = sensor.beams;
  std::vector<double> cos_theta(beams);
  std::vector<double> sin_theta(beams);
  for (int j = 0; j < beams; ++j) {
    cos_theta[j] = std::cos(sensor.angleOf(j));
    sin_theta[j] = std::sin(sensor.angleOf(j));
  }

  const bool deskew =
      options.deskew && sweep.pose_initial && sweep.pose_final && sweep.t_final > sweep.t_initial;
  const Pose start_inverse = deskew ? sweep.pose_initial->inverse() : Pose();
  const Eigen::Isometry3d mount = sensor.mount.isometry();
  const Eigen::Vector3d& o = sensor.optical_offset;

  Cloud cloud;
  cloud.reserve(sweep.readingCount());
  bool with_intensity = true;
  for (const SweepLine& line : sweep.lines) {
    with_intensity = with_intensity && line.intensities.size() == line.ranges.size();
  }

  for (std::size_t i = 0; i < sweep.lines.size(); ++i) {
    const SweepLine& line = sweep.lines[i];
    const int steps = std::min<int>(beams, static_cast<int>(line.ranges.size()));
    for (int j = 0; j < steps; ++j) {
      const double range = line.ranges[j];
      const BeamKind kind = sensor.classify(range);
      if (kind == BeamKind::Invalid)
        continue;
      if (kind == BeamKind::NoReturn && !options.keep_no_return)
        continue;
      const double r = kind == BeamKind::Hit ? range : sensor.range_max;

      const double t = line.time + j * sensor.beam_time_increment;
      const double phi = sweep.tiltAt(i, t);
      const Eigen::Matrix3d tilt = Eigen::AngleAxisd(phi, sensor.tilt_axis).toRotationMatrix();
      const Eigen::Vector3d s(r * cos_theta[j], r * sin_theta[j], 0.0);
      Eigen::Vector3d point = mount * (tilt * (o + s));
      Eigen::Vector3d origin = mount * (tilt * o);
      if (deskew) {
        const double u = (t - sweep.t_initial) / (sweep.t_final - sweep.t_initial);
        const Pose motion =
            start_inverse.compose(interpolate(*sweep.pose_initial, *sweep.pose_final, u));
        point = motion.transformPoint(point);
        origin = motion.transformPoint(origin);
      }
      cloud.add(point.cast<float>(), origin.cast<float>(), kind,
                with_intensity ? line.intensities[j] : 0.0f, with_intensity);
    }
  }
  return cloud;
}

}  // namespace pvgrid
