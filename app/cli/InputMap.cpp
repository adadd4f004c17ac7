#include "InputMap.h"

#include "MapInput.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/map/MapFiles.h"

namespace pvgrid::cli {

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
