#include "pvgrid/io/SceneJson.h"

#include <string>

#include "FileBytes.h"
#include "JsonSupport.h"
#include "pvgrid/Error.h"
#include "pvgrid/Units.h"
#include "pvgrid/io/AtomicFile.h"

namespace pvgrid {
namespace {

using nlohmann::json;

Aabb readRoom(const io::JsonReader& r, const json& room) {
  r.requireObject(room, "room", {"min", "max"});
  Aabb box;
  box.min = r.vector3(r.require(room, "min", "room.min", "[x, y, z] in metres"), "room.min");
  box.max = r.vector3(r.require(room, "max", "room.max", "[x, y, z] in metres"), "room.max");
  for (int a = 0; a < 3; ++a) {
    if (!(box.min[a] < box.max[a])) {
      r.fail("room", "min < max on every axis",
             "min " + io::describeJson(room["min"][a]) + " >= max " +
                 io::describeJson(room["max"][a]) + " on axis " + "xyz"[a]);
    }
  }
  return box;
}

SceneBox readBox(const io::JsonReader& r, const json& value, const std::string& key) {
  r.requireObject(value, key, {"center", "size", "yaw_deg"});
  SceneBox box;
  box.center = r.vector3(r.require(value, "center", key + ".center", "[x, y, z] in metres"),
                         key + ".center");
  box.size =
      r.vector3(r.require(value, "size", key + ".size", "[sx, sy, sz] in metres"), key + ".size");
  for (int a = 0; a < 3; ++a) {
    if (!(box.size[a] > 0.0)) {
      r.fail(key + ".size[" + std::to_string(a) + "]", "a size > 0 (metres)",
             io::describeJson(value["size"][a]));
    }
  }
  if (const json* yaw = r.find(value, "yaw_deg"))
    box.yaw = degToRad(r.number(*yaw, key + ".yaw_deg"));
  return box;
}

const json& requireArray(const io::JsonReader& r, const json& root, const char* name,
                         const std::string& what) {
  const json& value = r.require(root, name, name, "an array of " + what);
  if (!value.is_array())
    r.fail(name, "an array of " + what, io::describeJson(value));
  return value;
}

void readSweepPlan(const io::JsonReader& r, const json& value, SweepPlan& plan) {
  r.requireObject(value, "sweep", {"tilt_start_deg", "tilt_end_deg", "lines"});
  if (const json* v = r.find(value, "tilt_start_deg")) {
    plan.tilt_start = degToRad(r.number(*v, "sweep.tilt_start_deg"));
  }
  if (const json* v = r.find(value, "tilt_end_deg")) {
    plan.tilt_end = degToRad(r.number(*v, "sweep.tilt_end_deg"));
  }
  if (const json* v = r.find(value, "lines")) {
    plan.lines = static_cast<int>(r.integer(*v, "sweep.lines", 2, 1000000));
  }
}

void readNoise(const io::JsonReader& r, const json& value, SceneNoise& noise) {
  r.requireObject(value, "noise", {"range_sigma_m", "odometry_epsilon", "dropout"});
  if (const json* v = r.find(value, "range_sigma_m"))
    noise.range_sigma = r.number(*v, "noise.range_sigma_m");
  if (const json* v = r.find(value, "odometry_epsilon")) {
    noise.odometry_epsilon = r.number(*v, "noise.odometry_epsilon");
    if (noise.odometry_epsilon < 0.0) {
      r.fail("noise.odometry_epsilon", "a value >= 0", io::describeJson(*v));
    }
  }
  if (const json* v = r.find(value, "dropout")) {
    noise.dropout = r.number(*v, "noise.dropout");
    if (noise.dropout < 0.0 || noise.dropout > 1.0) {
      r.fail("noise.dropout", "a share in [0, 1]", io::describeJson(*v));
    }
  }
}

}  // namespace

Scene parseSceneJson(const std::string& text, const std::string& path) {
  const json root = io::parseJson(text, path);
  const io::JsonReader r(path);
  r.requireObject(root, "", {"room", "boxes", "stops", "sweep", "noise"});
  Scene scene;
  if (const json* room = r.find(root, "room"))
    scene.room = readRoom(r, *room);
  const json& boxes = requireArray(r, root, "boxes", "boxes (may be empty)");
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    scene.boxes.push_back(readBox(r, boxes[i], "boxes[" + std::to_string(i) + "]"));
  }
  const json& stops = requireArray(r, root, "stops", "stops {\"pose\": [...]}");
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const std::string key = "stops[" + std::to_string(i) + "]";
    r.requireObject(stops[i], key, {"pose"});
    scene.stops.push_back(r.pose(
        r.require(stops[i], "pose", key + ".pose", "[x, y, z, roll_deg, pitch_deg, yaw_deg]"),
        key + ".pose"));
  }
  if (const json* sweep = r.find(root, "sweep"))
    readSweepPlan(r, *sweep, scene.sweep);
  if (const json* noise = r.find(root, "noise"))
    readNoise(r, *noise, scene.noise);
  return scene;
}

Scene readSceneJson(const std::string& path) {
  return parseSceneJson(io::readFileBytes(path), path);
}

std::string sceneJsonText(const Scene& scene) {
  nlohmann::ordered_json root;
  if (scene.room) {
    root["room"] = {{"min", io::vectorToJson(scene.room->min)},
                    {"max", io::vectorToJson(scene.room->max)}};
  }
  root["boxes"] = nlohmann::ordered_json::array();
  for (const SceneBox& box : scene.boxes) {
    root["boxes"].push_back({{"center", io::vectorToJson(box.center)},
                             {"size", io::vectorToJson(box.size)},
                             {"yaw_deg", radToDeg(box.yaw)}});
  }
  root["stops"] = nlohmann::ordered_json::array();
  for (const Pose& stop : scene.stops)
    root["stops"].push_back({{"pose", io::poseToJson(stop)}});
  root["sweep"] = {{"tilt_start_deg", radToDeg(scene.sweep.tilt_start)},
                   {"tilt_end_deg", radToDeg(scene.sweep.tilt_end)},
                   {"lines", scene.sweep.lines}};
  root["noise"] = {{"range_sigma_m", scene.noise.range_sigma},
                   {"odometry_epsilon", scene.noise.odometry_epsilon},
                   {"dropout", scene.noise.dropout}};
  return root.dump(2) + "\n";
}

void writeSceneJson(const std::string& path, const Scene& scene) {
  const std::string text = sceneJsonText(scene);
  writeFileAtomically(
      path, [&](std::ostream& out) { out.write(text.data(), text.size()); }, true);
}

}  // namespace pvgrid
