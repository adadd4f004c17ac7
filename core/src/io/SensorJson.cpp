#include "SensorJson.h"

#include "pvgrid/Error.h"

namespace pvgrid::io {
namespace {

/// The scalar fields of SensorModel with their JSON keys (metres, radians, seconds).
struct ScalarKey {
  const char* name;
  double SensorModel::*field;
};

constexpr ScalarKey kScalars[] = {
    {"angle_min", &SensorModel::angle_min},
    {"angle_increment", &SensorModel::angle_increment},
    {"range_min", &SensorModel::range_min},
    {"range_max", &SensorModel::range_max},
    {"line_period", &SensorModel::line_period},
    {"beam_time_increment", &SensorModel::beam_time_increment},
    {"near_limit", &SensorModel::near_limit},
    {"sigma_near", &SensorModel::sigma_near},
    {"sigma_far", &SensorModel::sigma_far},
    {"accuracy_near", &SensorModel::accuracy_near},
    {"accuracy_far", &SensorModel::accuracy_far},
};

}  // namespace

SensorModel sensorFromJson(const JsonReader& r, const nlohmann::json& value) {
  r.requireObject(value, "sensor",
                  {"model", "beams", "angle_min", "angle_increment", "range_min", "range_max",
                   "line_period", "beam_time_increment", "near_limit", "sigma_near", "sigma_far",
                   "accuracy_near", "accuracy_far", "optical_offset", "tilt_axis", "mount"});
  SensorModel sensor;
  if (const auto* v = r.find(value, "model"))
    sensor.name = r.string(*v, "sensor.model");
  if (const auto* v = r.find(value, "beams")) {
    sensor.beams = static_cast<int>(r.integer(*v, "sensor.beams", 1, 10000000));
  }
  for (const ScalarKey& key : kScalars) {
    if (const auto* v = r.find(value, key.name)) {
      sensor.*key.field = r.number(*v, std::string("sensor.") + key.name);
    }
  }
  if (const auto* v = r.find(value, "optical_offset")) {
    sensor.optical_offset = r.vector3(*v, "sensor.optical_offset");
  }
  if (const auto* v = r.find(value, "tilt_axis"))
    sensor.tilt_axis = r.vector3(*v, "sensor.tilt_axis");
  if (const auto* v = r.find(value, "mount"))
    sensor.mount = r.pose(*v, "sensor.mount");
  try {
    sensor.validate();
  } catch (const InvalidArgument& e) {
    r.fail("sensor", "a consistent sensor model", e.what());
  }
  return sensor;
}

nlohmann::ordered_json sensorToJson(const SensorModel& sensor) {
  nlohmann::ordered_json j;
  j["model"] = sensor.name;
  j["beams"] = sensor.beams;
  for (const ScalarKey& key : kScalars)
    j[key.name] = sensor.*key.field;
  j["optical_offset"] = vectorToJson(sensor.optical_offset);
  j["tilt_axis"] = vectorToJson(sensor.tilt_axis);
  j["mount"] = poseToJson(sensor.mount);
  return j;
}

}  // namespace pvgrid::io
