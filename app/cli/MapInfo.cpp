#include "MapInfo.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "pvgrid/map/MapFiles.h"
#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid::cli {
namespace {

const char* modeName(OccupancyMode mode) {
  return mode == OccupancyMode::Crisp ? "crisp" : "relaxed";
}

nlohmann::ordered_json optionsJson(const OccupancyOptions& o) {
  return {{"mode", modeName(o.mode)},
          {"prob_hit", o.prob_hit},
          {"prob_miss", o.prob_miss},
          {"clamp_min", o.clamp_min},
          {"clamp_max", o.clamp_max},
          {"occupancy_threshold", o.occupancy_threshold},
          {"tau", o.tau},
          {"max_range", o.max_range},
          {"no_return_free_length", o.no_return_free_length},
          {"sigma_pose", o.sigma_pose},
          {"spread_sigmas", o.spread_sigmas},
          {"free_stop_sigmas", o.free_stop_sigmas}};
}

}  // namespace

int describeMapFile(const std::string& path, bool json) {
  const std::string format = mapFormatOf(path);
  // .pvg files keep the map's options; OctoMap files keep none (the grid then has pvgrid's
  // defaults, OctoMap's own probabilities, which classify the cells).
  const bool stored = format == "pvg";
  const VoxelGrid grid = readMapFile(path);
  const CellCounts counts = grid.counts();
  const CellBox box = grid.bounds();
  const double r = grid.resolution();
  const std::uintmax_t file_bytes = std::filesystem::file_size(path);
  // The box of the observed cells in metres: the lower corner of the first cell to the upper
  // corner of the last.
  const auto corner = [r](const VoxelKey& k, int add) {
    return nlohmann::ordered_json{(k.x + add) * r, (k.y + add) * r, (k.z + add) * r};
  };
  if (json) {
    nlohmann::ordered_json j;
    j["path"] = path;
    j["kind"] = "map";
    j["format"] = format;
    j["resolution"] = r;
    j["occupied"] = counts.occupied;
    j["free"] = counts.free;
    j["observed"] = counts.observed();
    j["bytes"] = grid.memoryBytes();
    j["file_bytes"] = file_bytes;
    j["blocks"] = grid.blockCount();
    if (!box.isEmpty()) {
      j["bounds"] = {{"min", corner(box.min, 0)}, {"max", corner(box.max, 1)}};
      j["cell_bounds"] = {{"min", {box.min.x, box.min.y, box.min.z}},
                          {"max", {box.max.x, box.max.y, box.max.z}}};
    } else {
      j["bounds"] = nullptr;
      j["cell_bounds"] = nullptr;
    }
    j["sweeps"] = grid.sweepCount();
    j["options_stored"] = stored;
    j["options"] = optionsJson(grid.options());
    if (!stored)
      j["options"]["mode"] = nullptr;  // OctoMap files do not say how the map was integrated
    std::cout << j.dump() << "\n";
    return 0;
  }
  const OccupancyOptions& o = grid.options();
  std::cout << path << ": map (" << format << ")\n"
            << "  resolution: " << r << " m\n"
            << "  occupied:   " << counts.occupied << " cells\n"
            << "  free:       " << counts.free << " cells\n"
            << "  blocks:     " << grid.blockCount() << "\n"
            << std::fixed << std::setprecision(1)
            << "  memory:     " << grid.memoryBytes() / (1024.0 * 1024.0) << " MiB\n"
            << "  file:       " << file_bytes / (1024.0 * 1024.0) << " MiB\n";
  if (!box.isEmpty()) {
    std::cout << std::setprecision(3) << "  bounds:     [" << box.min.x * r << ", " << box.min.y * r
              << ", " << box.min.z * r << "] .. [" << (box.max.x + 1) * r << ", "
              << (box.max.y + 1) * r << ", " << (box.max.z + 1) * r << "] m\n";
  }
  std::cout << std::defaultfloat << "  sweeps:     " << grid.sweepCount() << "\n"
            << "  options:    "
            << (stored ? std::string(modeName(o.mode)) + ", "
                       : std::string("not stored in OctoMap files; read with "))
            << "hit " << o.prob_hit << ", miss " << o.prob_miss << ", clamp " << o.clamp_min << "-"
            << o.clamp_max << ", threshold " << o.occupancy_threshold << "\n";
  return 0;
}

}  // namespace pvgrid::cli
