#include "pvgrid/io/DatasetReader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>

#include "pvgrid/Error.h"
#include "pvgrid/io/DatasetManifest.h"
#include "pvgrid/io/PointCloudFile.h"
#include "pvgrid/io/SweepCsv.h"
#include "pvgrid/io/ThreeDtk.h"

namespace pvgrid {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSupportedInputs =
    "a dataset folder, dataset.json, a 3DTK scan folder, a sweep CSV or a PCD/PLY/XYZ cloud";

bool hasThreeDtkScans(const fs::path& folder) {
  static const std::regex pattern(R"(scan\d+\.3d)");
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (std::regex_match(entry.path().filename().string(), pattern))
      return true;
  }
  return false;
}

/// The first bytes of a file (up to 256).
std::string fileStart(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw FileError(path.string(), "open", "not readable");
  std::string start(256, '\0');
  in.read(start.data(), static_cast<std::streamsize>(start.size()));
  start.resize(static_cast<std::size_t>(in.gcount()));
  return start;
}

std::string lowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

[[noreturn]] void notAnInput(const std::string& path, const std::string& why) {
  throw ParseError(path, 0, 0, kSupportedInputs, why + ": not a pvgrid input");
}

Dataset loadSingleSweep(const std::string& path) {
  Dataset dataset;
  dataset.sensor = SensorModel::hokuyoUtm30lx();
  Stop stop;
  stop.name = fs::path(path).stem().string();
  stop.source = path;
  stop.data = readSweepCsv(path, dataset.sensor);
  dataset.stops.push_back(std::move(stop));
  return dataset;
}

Dataset loadSingleCloud(const std::string& path) {
  Dataset dataset;
  Stop stop;
  stop.name = fs::path(path).stem().string();
  stop.source = path;
  stop.data = readPointCloud(path);
  dataset.stops.push_back(std::move(stop));
  return dataset;
}

}  // namespace

DatasetKind detectInputKind(const std::string& path) {
  const fs::path p(path);
  std::error_code ec;
  if (!fs::exists(p, ec))
    throw FileError(path, "open", "no such file or folder");
  if (fs::is_directory(p, ec)) {
    if (fs::is_regular_file(p / "dataset.json", ec))
      return DatasetKind::Manifest;
    if (hasThreeDtkScans(p))
      return DatasetKind::ThreeDtk;
    notAnInput(path, "a folder with neither dataset.json nor scanNNN.3d files");
  }
  const std::string start = fileStart(p);
  if (start.rfind("# pvgrid-sweep", 0) == 0 || start.rfind("\xEF\xBB\xBF# pvgrid-sweep", 0) == 0) {
    return DatasetKind::Sweep;
  }
  const std::string ext = lowerExtension(p);
  if (p.filename() == "dataset.json")
    return DatasetKind::Manifest;
  if (ext == ".json") {
    if (start.find("pvgrid-dataset") != std::string::npos)
      return DatasetKind::Manifest;
    notAnInput(path, "a JSON file that is no dataset manifest (\"format\": \"pvgrid-dataset\")");
  }
  if (ext == ".pcd" || ext == ".ply" || ext == ".xyz" || ext == ".txt" || ext == ".csv") {
    return DatasetKind::Cloud;
  }
  if (start.empty())
    notAnInput(path, "an empty file");
  notAnInput(path, "'" + p.filename().string() + "'");
}

Dataset loadDataset(const std::string& path, Progress& progress) {
  const DatasetKind kind = detectInputKind(path);
  throwIfCancelled(progress);
  Dataset dataset;
  switch (kind) {
    case DatasetKind::Manifest:
      dataset = readDatasetManifest(path, progress);
      break;
    case DatasetKind::ThreeDtk:
      dataset = readThreeDtkFolder(path, progress);
      break;
    case DatasetKind::Sweep:
      progress.update(0.0, "reading " + fs::path(path).filename().string());
      dataset = loadSingleSweep(path);
      break;
    case DatasetKind::Cloud:
      progress.update(0.0, "reading " + fs::path(path).filename().string());
      dataset = loadSingleCloud(path);
      break;
  }
  throwIfCancelled(progress);
  progress.update(1.0, "loaded");
  dataset.kind = kind;
  dataset.source = path;
  if (dataset.name.empty()) {
    const fs::path p = fs::absolute(path).lexically_normal();
    dataset.name = (p.has_filename() ? p : p.parent_path()).stem().string();
  }
  return dataset;
}

}  // namespace pvgrid
