#include <cmath>
#include <filesystem>
#include <string>

#include "FileBytes.h"
#include "JsonSupport.h"
#include "SensorJson.h"
#include "TextFormat.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/DatasetManifest.h"
#include "pvgrid/io/SceneJson.h"
#include "pvgrid/io/SweepCsv.h"

namespace pvgrid {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path manifestPath(const std::string& path) {
  const fs::path p(path);
  std::error_code ec;
  if (fs::is_directory(p, ec))
    return p / "dataset.json";
  return p;
}

/// A file named by the manifest, relative to the manifest's folder unless absolute.
fs::path resolve(const fs::path& manifest, const std::string& name) {
  const fs::path p(name);
  return p.is_absolute() ? p : manifest.parent_path() / p;
}

void checkHeader(const io::JsonReader& r, const json& root) {
  r.requireObject(root, "", {"format", "version", "name", "sensor", "scene", "stops"});
  const std::string format =
      r.string(r.require(root, "format", "format", "\"pvgrid-dataset\""), "format");
  if (format != "pvgrid-dataset")
    r.fail("format", "\"pvgrid-dataset\"", io::describeJson(root["format"]));
  const json& version = r.require(root, "version", "version", "version 1");
  if (r.integer(version, "version", 0, 1000000) != 1) {
    r.fail("version", "version 1", io::describeJson(version) + " (a newer pvgrid wrote it?)");
  }
}

/// The sensor keys a sweep file may repeat must agree with the manifest's sensor.
void checkSweepSensor(const std::string& sweep_path, const std::string& manifest,
                      const SensorModel& expected, const SensorModel& found) {
  auto check = [&](const char* key, double a, double b) {
    if (std::abs(a - b) > 1e-9 * std::max(1.0, std::abs(a))) {
      throw ParseError(
          sweep_path, 0, 0,
          std::string(key) + "=" + io::shortest(a) + " as in " + manifest + "'s sensor",
          std::string(key) + "=" + io::shortest(b));
    }
  };
  check("beams", expected.beams, found.beams);
  check("angle_min", expected.angle_min, found.angle_min);
  check("angle_increment", expected.angle_increment, found.angle_increment);
  check("range_min", expected.range_min, found.range_min);
  check("range_max", expected.range_max, found.range_max);
}

Stop readStop(const io::JsonReader& r, const json& value, std::size_t k, const fs::path& manifest,
              const SensorModel& sensor) {
  const std::string key = "stops[" + std::to_string(k) + "]";
  r.requireObject(
      value, key,
      {"name", "sweep", "odometry", "truth", "reference", "pose_initial", "pose_final"});
  Stop stop;
  stop.name = "stop " + std::to_string(k);
  if (const json* v = r.find(value, "name"))
    stop.name = r.string(*v, key + ".name");
  const std::string sweep_name =
      r.string(r.require(value, "sweep", key + ".sweep", "the sweep file name"), key + ".sweep");
  stop.odometry = r.pose(r.require(value, "odometry", key + ".odometry",
                                   "the odometry U_k [x, y, z, roll_deg, pitch_deg, yaw_deg]"),
                         key + ".odometry");
  if (const json* v = r.find(value, "truth"))
    stop.truth = r.pose(*v, key + ".truth");
  if (const json* v = r.find(value, "reference"))
    stop.reference = r.pose(*v, key + ".reference");

  const fs::path sweep_path = resolve(manifest, sweep_name);
  std::error_code ec;
  if (!fs::is_regular_file(sweep_path, ec)) {
    throw FileError(sweep_path.string(), "open",
                    "the sweep file of " + key + " (\"" + stop.name + "\") named by '" +
                        manifest.string() +
                        (fs::exists(sweep_path, ec) ? "' is not a file" : "' does not exist"));
  }
  stop.source = sweep_path.string();
  SensorModel file_sensor = sensor;
  Sweep sweep = readSweepCsv(stop.source, file_sensor);
  checkSweepSensor(stop.source, manifest.string(), sensor, file_sensor);
  if (const json* v = r.find(value, "pose_initial"))
    sweep.pose_initial = r.pose(*v, key + ".pose_initial");
  if (const json* v = r.find(value, "pose_final"))
    sweep.pose_final = r.pose(*v, key + ".pose_final");
  stop.data = std::move(sweep);
  return stop;
}

}  // namespace

Dataset readDatasetManifest(const std::string& path, Progress& progress) {
  const fs::path manifest = manifestPath(path);
  const std::string manifest_name = manifest.string();
  const json root = io::parseJson(io::readFileBytes(manifest_name), manifest_name);
  const io::JsonReader r(manifest_name);
  checkHeader(r, root);

  Dataset dataset;
  dataset.kind = DatasetKind::Manifest;
  dataset.source = manifest_name;
  dataset.name = fs::absolute(manifest).parent_path().filename().string();
  if (const json* v = r.find(root, "name"))
    dataset.name = r.string(*v, "name");
  if (const json* v = r.find(root, "sensor"))
    dataset.sensor = io::sensorFromJson(r, *v);
  if (const json* v = r.find(root, "scene")) {
    const fs::path scene_path = resolve(manifest, r.string(*v, "scene"));
    std::error_code ec;
    if (!fs::is_regular_file(scene_path, ec)) {
      throw FileError(scene_path.string(), "open",
                      "the scene file named by '" + manifest_name +
                          (fs::exists(scene_path, ec) ? "' is not a file" : "' does not exist"));
    }
    dataset.scene = readSceneJson(scene_path.string());
  }

  const json& stops = r.require(root, "stops", "stops", "an array of stops");
  if (!stops.is_array() || stops.empty()) {
    r.fail("stops", "a non-empty array of stops", io::describeJson(stops));
  }
  for (std::size_t k = 0; k < stops.size(); ++k) {
    throwIfCancelled(progress);
    progress.update(
        static_cast<double>(k) / stops.size(),
        "reading sweep " + std::to_string(k + 1) + " of " + std::to_string(stops.size()));
    dataset.stops.push_back(readStop(r, stops[k], k, manifest, dataset.sensor));
  }
  progress.update(1.0, "dataset read");
  return dataset;
}

}  // namespace pvgrid
