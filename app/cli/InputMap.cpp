#include "InputMap.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "MapInput.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/map/MapFile.h"
#include "pvgrid/map/OctomapFile.h"

namespace pvgrid::cli {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

bool isMapFile(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".pvg" || ext == ".bt" || ext == ".ot";
}

VoxelGrid readMapFile(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".pvg")
    return loadMap(path);
  if (ext == ".bt" || ext == ".ot")
    return readOctomap(path);
  throw InvalidArgument("'" + path + "' is no map file (expected .pvg, .bt or .ot)");
}

VoxelGrid buildGridFromDataset(const Dataset& dataset, double resolution, OccupancyMode mode,
                               Progress& progress) {
  OccupancyOptions options;
  options.resolution = resolution;
  options.mode = mode;
  VoxelGrid grid(options);
  const PoseSource poses = odometryPoseSource(dataset);
  const std::size_t n = dataset.stops.size();
  for (std::size_t k = 0; k < n; ++k) {
    throwIfCancelled(progress);
    progress.update(static_cast<double>(k) / static_cast<double>(n),
                    "integrating stop " + std::to_string(k + 1) + "/" + std::to_string(n));
    grid.integrate(worldCloud(dataset, k, poses, std::nullopt), static_cast<int>(k),
                   dataset.sensor);
  }
  progress.update(1.0, "integrating");
  return grid;
}

LoadedInput loadInputMap(const std::string& path, double resolution, OccupancyMode mode,
                         Progress& progress, bool build_grid) {
  LoadedInput input;
  if (isMapFile(path)) {
    input.grid.emplace(readMapFile(path));
    return input;
  }
  input.dataset.emplace(loadDataset(path, progress));
  if (build_grid)
    input.grid.emplace(buildGridFromDataset(*input.dataset, resolution, mode, progress));
  return input;
}

OccupancyMode parseOccupancyMode(const std::string& name) {
  if (name == "crisp")
    return OccupancyMode::Crisp;
  if (name == "relaxed")
    return OccupancyMode::Relaxed;
  throw InvalidArgument("unknown mode '" + name + "' (valid: crisp, relaxed)");
}

}  // namespace pvgrid::cli
