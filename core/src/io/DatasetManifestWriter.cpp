#include <cstdio>
#include <filesystem>
#include <string>

#include "JsonSupport.h"
#include "SensorJson.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"
#include "pvgrid/io/DatasetManifest.h"
#include "pvgrid/io/SceneJson.h"
#include "pvgrid/io/SweepCsv.h"

namespace pvgrid {
namespace {

namespace fs = std::filesystem;

std::string stopFileName(std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "stop_%02zu.csv", k);
  return name;
}

}  // namespace

void writeDataset(const std::string& folder, const Dataset& dataset) {
  if (dataset.stops.empty()) {
    throw InvalidArgument("cannot write dataset '" + folder + "': it has no stops");
  }
  for (std::size_t k = 0; k < dataset.stops.size(); ++k) {
    if (!dataset.stops[k].hasSweep()) {
      throw InvalidArgument("cannot write dataset '" + folder + "': stop " + std::to_string(k) +
                            " holds a cloud, not a sweep");
    }
  }
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (!fs::is_directory(folder))
    throw FileError(folder, "create folder", ec.message());

  nlohmann::ordered_json root;
  root["format"] = "pvgrid-dataset";
  root["version"] = 1;
  root["name"] = dataset.name;
  root["sensor"] = io::sensorToJson(dataset.sensor);
  if (dataset.scene) {
    writeSceneJson((fs::path(folder) / "scene.json").string(), *dataset.scene);
    root["scene"] = "scene.json";
  }
  root["stops"] = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < dataset.stops.size(); ++k) {
    const Stop& stop = dataset.stops[k];
    const Sweep& sweep = std::get<Sweep>(stop.data);
    const std::string file = stopFileName(k);
    writeSweepCsv((fs::path(folder) / file).string(), sweep, dataset.sensor);
    nlohmann::ordered_json j;
    j["name"] = stop.name;
    j["sweep"] = file;
    j["odometry"] = io::poseToJson(stop.odometry);
    if (stop.truth)
      j["truth"] = io::poseToJson(*stop.truth);
    if (stop.reference)
      j["reference"] = io::poseToJson(*stop.reference);
    if (sweep.pose_initial)
      j["pose_initial"] = io::poseToJson(*sweep.pose_initial);
    if (sweep.pose_final)
      j["pose_final"] = io::poseToJson(*sweep.pose_final);
    root["stops"].push_back(std::move(j));
  }
  // The manifest goes last: a reader never sees it naming files that are not written yet.
  const std::string text = root.dump(2) + "\n";
  writeFileAtomically((fs::path(folder) / "dataset.json").string(),
                      [&](std::ostream& out) { out.write(text.data(), text.size()); }, true);
}

}  // namespace pvgrid
