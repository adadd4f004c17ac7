#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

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

void checkDatasetWritable(const std::string& folder, std::size_t stops) {
  checkWritableFolder(folder);
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    return;  // created by writeDataset: nothing can be in the way
  std::vector<std::string> names = {"dataset.json", "scene.json"};
  for (std::size_t k = 0; k < stops; ++k)
    names.push_back(stopFileName(k));
  for (const std::string& name : names)
    checkWritableFile((fs::path(folder) / name).string());
}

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
  checkDatasetWritable(folder, dataset.stops.size());
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (!fs::is_directory(folder))
    throw FileError(folder, "create folder", ec.message());

  nlohmann::ordered_json root;
  root["format"] = "pvgrid-dataset";
  root["version"] = 1;
  root["name"] = dataset.name;
  root["sensor"] = io::sensorToJson(dataset.sensor);
  // The files are written as one set: until all of them are written, none of an existing
  // dataset in the folder is replaced (a failed write leaves it as it was).
  AtomicFileSet files;
  const auto stageText = [&files](const std::string& path, const std::string& text) {
    files.stage(
        path, [&](std::ostream& out) { out.write(text.data(), text.size()); }, true);
  };
  if (dataset.scene) {
    stageText((fs::path(folder) / "scene.json").string(), sceneJsonText(*dataset.scene));
    root["scene"] = "scene.json";
  }
  root["stops"] = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < dataset.stops.size(); ++k) {
    const Stop& stop = dataset.stops[k];
    const Sweep& sweep = std::get<Sweep>(stop.data);
    const std::string file = stopFileName(k);
    const std::string path = (fs::path(folder) / file).string();
    stageText(path, sweepCsvText(sweep, dataset.sensor, path));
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
  // The manifest is renamed last: a reader never sees it naming files that are not written yet.
  stageText((fs::path(folder) / "dataset.json").string(), root.dump(2) + "\n");
  files.commit();
}

}  // namespace pvgrid
