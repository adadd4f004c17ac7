// pvgrid info PATH [--json]: what an input is, how many stops, lines, points and no-return beams,
// its bounds and sensor.

#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "Commands.h"
#include "MapInfo.h"
#include "TerminalProgress.h"
#include "pvgrid/Units.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/map/MapFiles.h"
#include "pvgrid/pose/PoseDegrees.h"

namespace pvgrid::cli {
namespace {

struct StopSummary {
  std::size_t lines = 0;
  std::size_t points = 0;
  std::size_t no_return = 0;
};

nlohmann::ordered_json vectorJson(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

nlohmann::ordered_json poseJson(const Pose& pose) {
  const Vector6d v = poseInDegrees(pose);
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

int runInfo(const ParsedArgs& args) {
  const std::string& path = args.positional.front();
  if (isMapFile(path))
    return describeMapFile(path, args.has("json"));
  TerminalProgress progress;
  const Dataset dataset = loadDataset(path, progress);

  std::vector<StopSummary> summaries;
  Aabb bounds;
  for (std::size_t k = 0; k < dataset.stops.size(); ++k) {
    progress.update(static_cast<double>(k) / dataset.stops.size(), "converting sweeps");
    const Cloud cloud = dataset.stopCloud(k);
    StopSummary s;
    if (const auto* sweep = std::get_if<Sweep>(&dataset.stops[k].data))
      s.lines = sweep->lines.size();
    s.points = cloud.hitCount();
    s.no_return = cloud.noReturnCount();
    bounds.extend(cloud.transformed(dataset.odometryPose(k)).hitBounds());
    summaries.push_back(s);
  }
  progress.finish();

  StopSummary total;
  for (const auto& s : summaries) {
    total.lines += s.lines;
    total.points += s.points;
    total.no_return += s.no_return;
  }
  const SensorModel& sensor = dataset.sensor;

  if (args.has("json")) {
    nlohmann::ordered_json j;
    j["path"] = path;
    j["kind"] = datasetKindName(dataset.kind);
    j["name"] = dataset.name;
    j["stops"] = dataset.stops.size();
    j["lines"] = total.lines;
    j["points"] = total.points;
    j["no_return"] = total.no_return;
    j["points_per_stop"] = nlohmann::ordered_json::array();
    j["no_return_per_stop"] = nlohmann::ordered_json::array();
    j["lines_per_stop"] = nlohmann::ordered_json::array();
    for (const auto& s : summaries) {
      j["points_per_stop"].push_back(s.points);
      j["no_return_per_stop"].push_back(s.no_return);
      j["lines_per_stop"].push_back(s.lines);
    }
    if (!bounds.isEmpty()) {
      j["bounds"] = {{"min", vectorJson(bounds.min)}, {"max", vectorJson(bounds.max)}};
    }
    j["sensor"] = {{"model", sensor.name},
                   {"beams", sensor.beams},
                   {"angle_min_deg", radToDeg(sensor.angle_min)},
                   {"angle_max_deg", radToDeg(sensor.angleMax())},
                   {"angle_increment_deg", radToDeg(sensor.angle_increment)},
                   {"range_min", sensor.range_min},
                   {"range_max", sensor.range_max}};
    j["has_truth"] = dataset.hasTruth();
    j["has_scene"] = dataset.scene.has_value();
    j["odometry_poses"] = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < dataset.stops.size(); ++k) {
      j["odometry_poses"].push_back(poseJson(dataset.odometryPose(k)));
    }
    std::cout << j.dump() << "\n";
    return 0;
  }

  std::cout << path << ": " << datasetKindName(dataset.kind);
  if (!dataset.name.empty())
    std::cout << " '" << dataset.name << "'";
  std::cout << "\n  stops:      " << dataset.stops.size() << "\n  lines:      " << total.lines
            << "\n  points:     " << total.points << "\n  no return:  " << total.no_return << "\n";
  if (!bounds.isEmpty()) {
    std::cout << std::fixed << std::setprecision(3) << "  bounds:     [" << bounds.min.x() << ", "
              << bounds.min.y() << ", " << bounds.min.z() << "] .. [" << bounds.max.x() << ", "
              << bounds.max.y() << ", " << bounds.max.z() << "] m\n";
  }
  if (dataset.kind == DatasetKind::Cloud) {
    // A plain cloud has no scanner: its points are all taken as hits, whatever their range.
    std::cout << "  sensor:     none (a point cloud: every point is a hit, cast from the "
                 "origin or from build's --origin)\n";
  } else {
    std::cout << std::defaultfloat << "  sensor:     " << sensor.name << ", " << sensor.beams
              << " beams over " << radToDeg(sensor.angleMax() - sensor.angle_min) << " deg, "
              << sensor.range_min << "-" << sensor.range_max << " m\n";
  }
  std::cout << "  truth:      " << (dataset.hasTruth() ? "poses" : "none")
            << (dataset.scene ? " + scene" : "") << "\n";
  for (std::size_t k = 0; k < dataset.stops.size(); ++k) {
    std::cout << "  [" << k << "] " << dataset.stops[k].name << ": " << summaries[k].points
              << " points, " << summaries[k].no_return << " no-return";
    if (summaries[k].lines)
      std::cout << ", " << summaries[k].lines << " lines";
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

Command infoCommand() {
  Command c;
  c.name = "info";
  c.summary = "describe an input (stops, points, bounds, sensor) or a map (.pvg, .bt, .ot)";
  c.usage = "PATH [--json]";
  c.description =
      "PATH is a dataset folder or dataset.json, a 3DTK scan folder, a sweep CSV, or a "
      "PCD/PLY/XYZ\n"
      "cloud. 'points' counts valid returns (no-return and invalid near readings excluded).\n"
      "With --json one object is printed with the keys path, kind, name, stops, lines, points,\n"
      "no_return, points_per_stop, no_return_per_stop, lines_per_stop, bounds {min, max} (world\n"
      "frame, odometry poses, metres), sensor, has_truth, has_scene and odometry_poses\n"
      "([x, y, z, roll, pitch, yaw], metres and degrees).\n"
      "A map file (.pvg, .bt, .ot) is described instead: with --json the keys path, kind\n"
      "(\"map\"), format (pvg, bt, ot), resolution, occupied, free, observed, bytes (grid\n"
      "memory), file_bytes, blocks, bounds {min, max} (metres, cell corners) or null,\n"
      "cell_bounds, sweeps, options (the occupancy options) and options_stored (true for .pvg;\n"
      "OctoMap files store no options).";
  c.options = {{"json", "", "print one JSON object instead of text"}};
  c.min_positional = 1;
  c.max_positional = 1;
  c.run = runInfo;
  return c;
}

}  // namespace pvgrid::cli
