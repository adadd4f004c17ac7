#include "pvgrid/sweep/SensorModel.h"

#include <cmath>

#include "pvgrid/Error.h"
#include "pvgrid/Units.h"

namespace pvgrid {

SensorModel SensorModel::sickLms() {
  SensorModel sensor;
  sensor.name = "SICK LMS 1xx (180 deg, 0.5 deg)";
  sensor.beams = 361;
  sensor.angle_min = degToRad(-90.0);
  sensor.angle_increment = degToRad(0.5);
  sensor.range_min = 0.5;
  sensor.range_max = 80.0;
  sensor.line_period = 1.0 / 75.0;
  sensor.beam_time_increment = sensor.line_period / 720.0;
  sensor.near_limit = 20.0;
  sensor.accuracy_near = 0.035;
  sensor.accuracy_far = 0.050;
  sensor.sigma_near = 0.012;
  sensor.sigma_far = 0.030;
  return sensor;
}

BeamKind SensorModel::classify(double range) const {
  if (!std::isfinite(range) || range == 0.0 || range > range_max)
    return BeamKind::NoReturn;
  if (range < range_min)
    return BeamKind::Invalid;
  return BeamKind::Hit;
}

void SensorModel::validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok)
      throw InvalidArgument(std::string("invalid sensor model: ") + what);
  };
  require(beams > 0, "beams must be positive");
  require(std::isfinite(angle_min), "angle_min must be finite");
  require(std::isfinite(angle_increment) && angle_increment > 0.0,
          "angle_increment must be positive");
  require(std::isfinite(range_min) && range_min >= 0.0, "range_min must be >= 0");
  require(std::isfinite(range_max) && range_max > range_min, "range_max must exceed range_min");
  require(std::isfinite(line_period) && line_period >= 0.0, "line_period must be >= 0");
  require(std::isfinite(beam_time_increment) && beam_time_increment >= 0.0,
          "beam_time_increment must be >= 0");
  require(sigma_near >= 0.0 && sigma_far >= 0.0, "range sigmas must be >= 0");
  require(std::abs(tilt_axis.norm() - 1.0) < 1e-6, "tilt_axis must be a unit vector");
}

}  // namespace pvgrid
