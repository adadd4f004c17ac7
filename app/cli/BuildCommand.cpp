// pvgrid build INPUT --out MAP.pvg [--resolution R] [--mode crisp|relaxed] [--threads N]
//              [--origin X,Y,Z] [--max-range M] [--json]
// Integrates every stop of an input into a voxel grid and saves it (.pvg, .bt or .ot).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "Commands.h"
#include "MapInput.h"
#include "SessionArgs.h"
#include "SessionJson.h"
#include "TerminalProgress.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/map/MapFile.h"
#include "pvgrid/map/OctomapFile.h"
#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid::cli {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// A number for JSON: null when not finite.
nlohmann::ordered_json finiteOrNull(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

/// log10(raw points so far / occupied cells); NaN when there are no occupied cells.
double compressionOf(std::size_t points, std::size_t occupied) {
  if (occupied == 0 || points == 0)
    return std::nan("");
  return std::log10(static_cast<double>(points) / static_cast<double>(occupied));
}

OccupancyOptions occupancyOptionsOf(const ParsedArgs& args) {
  OccupancyOptions options;
  if (const auto r = args.number("resolution"))
    options.resolution = *r;
  if (const auto mode = args.value("mode")) {
    if (*mode == "crisp") {
      options.mode = OccupancyMode::Crisp;
    } else if (*mode == "relaxed") {
      options.mode = OccupancyMode::Relaxed;
    } else {
      throw InvalidArgument("--mode: expected crisp or relaxed, found '" + *mode + "'");
    }
  }
  if (const auto threads = args.integer("threads")) {
    if (*threads < 0 || *threads > 256)
      throw InvalidArgument("--threads: expected 0 (all cores) to 256, found " +
                            std::to_string(*threads));
    options.threads = static_cast<int>(*threads);
  }
  if (const auto m = args.number("max-range")) {
    if (!(*m > 0.0))
      throw InvalidArgument("--max-range: expected a positive length in metres");
    options.max_range = *m;
  }
  options.validate();
  return options;
}

void saveGrid(const VoxelGrid& grid, const std::string& path, const std::string& format) {
  if (format == "pvg") {
    saveMap(grid, path);
  } else if (format == "bt") {
    writeOctomapBt(grid, path);
  } else {
    writeOctomapOt(grid, path);
  }
}

/// One line of the per-stop table (text output).
void printStopRow(const IntegrationStats& stats, std::size_t points, const CellCounts& counts,
                  double ms, double compression, std::size_t bytes) {
  char compression_text[16] = "-";
  if (std::isfinite(compression))
    std::snprintf(compression_text, sizeof compression_text, "%.2f", compression);
  std::printf("%5d %10zu %10zu %11zu %9.1f %8s %9.1f\n", stats.stop, points, counts.occupied,
              counts.free, ms, compression_text, static_cast<double>(bytes) / (1024.0 * 1024.0));
  std::fflush(stdout);
}

int runBuild(const ParsedArgs& args) {
  const std::string& input = args.positional.front();
  const std::optional<std::string> out_option = args.value("out");
  if (!out_option)
    throw InvalidArgument("missing --out MAP.pvg (see pvgrid build --help)");
  const std::string out = *out_option;
  const std::string format = requireMapFormat(out, "--out");
  if (format != "pvg" && !octomapSupported())
    throw InvalidArgument("--out: this pvgrid was built without OctoMap; write a .pvg");
  checkWritableFile(out);  // before the (possibly long) integration
  const OccupancyOptions options = occupancyOptionsOf(args);
  const bool json = args.has("json");

  TerminalProgress progress;
  const Dataset dataset = loadDataset(input, progress);
  if (dataset.stops.empty())
    throw InvalidArgument("'" + input + "' holds no stops");
  const std::optional<Eigen::Vector3f> cloud_origin = cloudOriginOption(args, dataset);
  // The one place poses come from: swap the source to build from another pose estimate.
  const PoseSource poses = odometryPoseSource(dataset);
  // --filter: the registration session estimates the poses (and builds the map) instead.
  std::unique_ptr<RegistrationSession> session;
  if (!args.value("filter"))
    refuseSessionArgs(args);
  if (const auto filter = args.value("filter")) {
    OccupancyOptions session_occupancy = options;
    if (!args.value("mode"))
      session_occupancy.mode = OccupancyMode::Relaxed;
    RegistrationOptions session_options = registrationOptionsOf(*filter, session_occupancy);
    applySessionArgs(args, session_options);
    session = std::make_unique<RegistrationSession>(std::make_shared<const Dataset>(dataset),
                                                    session_options);
  }

  VoxelGrid grid(options);
  if (!json) {
    std::printf("%s: %zu stops at %.3f m, %s\n", input.c_str(), dataset.stops.size(),
                options.resolution, options.mode == OccupancyMode::Crisp ? "crisp" : "relaxed");
    std::printf(" stop     points   occupied        free        ms   log10c      MiB\n");
  }
  std::size_t points_so_far = 0;
  double integrate_total_ms = 0.0;
  std::size_t ray_steps_total = 0;
  for (std::size_t k = 0; k < dataset.stops.size(); ++k) {
    progress.update(static_cast<double>(k) / dataset.stops.size(), "integrating stops");
    std::size_t points = 0;
    IntegrationStats stats;
    double ms = 0.0;
    if (session) {
      session->runTo(static_cast<int>(k), progress);
      const StepRecord& r = session->record(static_cast<int>(k));
      points = r.points;
      stats = r.integration;
      ms = r.timings.integration_ms;
    } else {
      const Cloud cloud = worldCloud(dataset, k, poses, cloud_origin);
      points = cloud.hitCount();
      const Clock::time_point start = Clock::now();
      stats = grid.integrate(cloud, static_cast<int>(k), dataset.sensor);
      ms = millisecondsSince(start);
    }
    points_so_far += points;
    const VoxelGrid& map = session ? session->currentMap() : grid;
    integrate_total_ms += ms;
    ray_steps_total += stats.ray_steps;
    const CellCounts counts = map.counts();
    const double compression = compressionOf(points_so_far, counts.occupied);
    progress.finish();
    if (json) {
      nlohmann::ordered_json j;
      j["stop"] = k;
      j["name"] = dataset.stops[k].name;
      j["points"] = points;
      j["beams"] = stats.beams;
      j["skipped_beams"] = stats.skipped_beams;
      j["occupied"] = counts.occupied;
      j["free"] = counts.free;
      j["integrate_ms"] = ms;
      j["compression"] = finiteOrNull(compression);
      j["ray_steps"] = stats.ray_steps;
      j["blocks"] = map.blockCount();
      j["bytes"] = map.memoryBytes();
      if (session)
        addStepFields(j, session->record(static_cast<int>(k)));
      std::cout << j.dump() << "\n" << std::flush;
    } else {
      printStopRow(stats, points, counts, ms, compression, map.memoryBytes());
    }
  }
  const VoxelGrid& final_grid = session ? session->currentMap() : grid;
  progress.update(1.0, "saving");
  const Clock::time_point save_start = Clock::now();
  saveGrid(final_grid, out, format);
  const double save_ms = millisecondsSince(save_start);
  progress.finish();

  const CellCounts counts = final_grid.counts();
  const std::uintmax_t file_bytes = std::filesystem::file_size(out);
  if (json) {
    nlohmann::ordered_json j;
    j["final"] = true;
    j["stops"] = dataset.stops.size();
    j["points"] = points_so_far;
    j["occupied"] = counts.occupied;
    j["free"] = counts.free;
    j["compression"] = finiteOrNull(compressionOf(points_so_far, counts.occupied));
    j["ray_steps"] = ray_steps_total;
    j["blocks"] = final_grid.blockCount();
    j["bytes"] = final_grid.memoryBytes();
    j["resolution"] = options.resolution;
    j["mode"] = final_grid.options().mode == OccupancyMode::Crisp ? "crisp" : "relaxed";
    if (session)
      j["filter"] = session->options().filter;
    j["integrate_ms"] = integrate_total_ms;
    j["save_ms"] = save_ms;
    j["out"] = out;
    j["format"] = format;
    j["file_bytes"] = file_bytes;
    std::cout << j.dump() << "\n";
  } else {
    std::printf(
        "wrote %s: %zu occupied, %zu free cells, %.1f MiB in memory, %.1f MiB on disk "
        "(%.0f ms integrating, %.0f ms saving)\n",
        out.c_str(), counts.occupied, counts.free,
        static_cast<double>(final_grid.memoryBytes()) / (1024.0 * 1024.0),
        static_cast<double>(file_bytes) / (1024.0 * 1024.0), integrate_total_ms, save_ms);
  }
  return 0;
}

}  // namespace

Command buildCommand() {
  Command c;
  c.name = "build";
  c.summary = "integrate an input into a probabilistic voxel grid and save it (.pvg, .bt, .ot)";
  c.usage =
      "INPUT --out MAP.pvg [--resolution R] [--mode crisp|relaxed] [--threads N]\n"
      "       [--origin X,Y,Z] [--max-range M] [--filter rbf|brf|odometry|matching] [--json]";
  c.description =
      "INPUT is anything 'pvgrid info' reads: a dataset folder, a 3DTK scan folder, a sweep CSV "
      "or\n"
      "a PCD/PLY/XYZ cloud. Every stop is placed at its odometry pose and integrated in order;\n"
      "a single cloud has its sensor at the origin unless --origin is given. The map is saved\n"
      "by the extension of --out: .pvg (pvgrid's own, lossless), .bt or .ot (OctoMap).\n"
      "Relaxed mode spreads each hit by the dataset's sensor model sigma_range(r).\n"
      "With --json one object per stop is printed (stop, name, points, beams, skipped_beams,\n"
      "occupied, free, integrate_ms, compression = log10(points so far / occupied cells) or\n"
      "null, ray_steps, blocks, bytes), then one with \"final\": true and the totals (stops,\n"
      "points, occupied, free, compression, ray_steps, blocks, bytes, resolution, mode,\n"
      "integrate_ms, save_ms, out, format, file_bytes).\n"
      "With --filter F the registration session (docs/registration.md) estimates each stop's\n"
      "pose (scan matching against the map so far, fused by filter F) and integrates it in\n"
      "relaxed mode with the posterior's uncertainty; the per-stop objects then add filter,\n"
      "pose ([x, y, z, roll, pitch, yaw], metres and degrees, R = Rz(yaw) Ry(pitch) Rx(roll),\n"
      "world frame), pose_sigma (the same six, one sigma), match_fitness (m^2, null without a\n"
      "match), match_accepted, step_ms and its parts (conversion_ms, matching_ms, fusion_ms,\n"
      "integrate_ms, gradient_ms, target_ms), and with ground truth f1, precision, recall, iou, "
      "pose_error_m,\n"
      "pose_error_deg; with a reference registration (3DTK .frames) reference_error_m and\n"
      "reference_error_deg.";
  c.options = {{"out", "MAP", "the map file to write (.pvg, .bt or .ot); required"},
               {"resolution", "R", "cell edge in metres (default 0.05)"},
               {"mode", "MODE", "crisp (OctoMap-equivalent, default) or relaxed"},
               {"threads", "N", "worker threads, 0 = all cores (default)"},
               {"origin", "X,Y,Z", "sensor position of a single cloud (default 0,0,0)"},
               {"max-range", "M", "cut beams longer than M metres (free space only)"},
               {"filter", "F",
                "estimate the poses by registration: rbf, brf, odometry or matching (relaxed "
                "mode unless --mode crisp)"},
               {"json", "", "print one JSON object per stop and a final one"}};
  for (OptionSpec& o : sessionOptionSpecs())  // with --filter
    c.options.push_back(std::move(o));
  c.min_positional = 1;
  c.max_positional = 1;
  c.run = runBuild;
  return c;
}

}  // namespace pvgrid::cli
