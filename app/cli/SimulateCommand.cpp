// pvgrid simulate --scene SCENE.json --out DIR [--seed N] [--json]: ray-casts a scene with the
// virtual tilting UTM-30LX and writes the dataset (dataset.json, stop_NN.csv, scene.json).

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

#include <nlohmann/json.hpp>

#include "Commands.h"
#include "TerminalProgress.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/DatasetManifest.h"
#include "pvgrid/io/SceneJson.h"
#include "pvgrid/sim/Simulator.h"

namespace pvgrid::cli {
namespace {

namespace fs = std::filesystem;

struct SimulationSummary {
  std::size_t lines = 0;
  std::size_t points = 0;
  std::size_t no_return = 0;
  std::uintmax_t bytes = 0;
};

std::string requiredValue(const ParsedArgs& args, const std::string& name,
                          const std::string& value_name) {
  const auto value = args.value(name);
  if (!value || value->empty()) {
    throw InvalidArgument("simulate: --" + name + " " + value_name + " is required");
  }
  return *value;
}

std::uint64_t seedOption(const ParsedArgs& args) {
  const auto seed = args.integer("seed");
  if (!seed)
    return SimulationOptions{}.seed;
  if (*seed < 0)
    throw InvalidArgument("--seed: expected an integer >= 0, found " + *args.value("seed"));
  return static_cast<std::uint64_t>(*seed);
}

/// Counts lines and readings, and the bytes of the files writeDataset wrote into `folder`.
SimulationSummary summarize(const Dataset& dataset, const std::string& folder) {
  SimulationSummary s;
  for (const Stop& stop : dataset.stops) {
    const Sweep& sweep = std::get<Sweep>(stop.data);
    s.lines += sweep.lines.size();
    for (const SweepLine& line : sweep.lines) {
      for (float r : line.ranges) {
        const BeamKind kind = dataset.sensor.classify(r);
        s.points += kind == BeamKind::Hit;
        s.no_return += kind == BeamKind::NoReturn;
      }
    }
  }
  std::vector<std::string> files = {"dataset.json", "scene.json"};
  for (std::size_t k = 0; k < dataset.stops.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "stop_%02zu.csv", k);
    files.push_back(name);
  }
  for (const std::string& file : files) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(fs::path(folder) / file, ec);
    if (!ec)
      s.bytes += size;
  }
  return s;
}

int runSimulate(const ParsedArgs& args) {
  const std::string scene_path = requiredValue(args, "scene", "SCENE.json");
  const std::string out = requiredValue(args, "out", "DIR");
  SimulationOptions options;
  options.seed = seedOption(args);

  const Scene scene = readSceneJson(scene_path);
  if (scene.stops.empty()) {
    throw InvalidArgument("cannot simulate '" + scene_path +
                          "': its \"stops\" list is empty (a scene file may omit stops, but "
                          "simulating needs at least one)");
  }
  checkDatasetWritable(out, scene.stops.size());  // before the ray casting
  TerminalProgress progress;
  const Dataset dataset = simulateDataset(scene, options, progress);
  progress.update(1.0, "writing dataset");
  writeDataset(out, dataset);
  progress.finish();
  const SimulationSummary s = summarize(dataset, out);

  if (args.has("json")) {
    nlohmann::ordered_json j;
    j["scene"] = scene_path;
    j["out"] = out;
    j["seed"] = options.seed;
    j["stops"] = dataset.stops.size();
    j["lines"] = s.lines;
    j["beams"] = dataset.sensor.beams;
    j["points"] = s.points;
    j["no_return"] = s.no_return;
    j["bytes"] = s.bytes;
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::cout << out << ": " << dataset.stops.size() << " stops, " << s.lines << " lines of "
            << dataset.sensor.beams << " beams, " << s.points << " points, " << s.no_return
            << " no-return, " << s.bytes << " bytes (seed " << options.seed << ")\n";
  return 0;
}

}  // namespace

Command simulateCommand() {
  Command c;
  c.name = "simulate";
  c.summary = "write a simulated dataset from a scene file (virtual tilting UTM-30LX)";
  c.usage = "--scene SCENE.json --out DIR [--seed N] [--json]";
  c.description =
      "Ray-casts the scene (room, boxes, stops, sweep plan and noise; see docs/formats.md) with a\n"
      "virtual Hokuyo UTM-30LX on a tilt unit 0.4 m above the robot, one sweep per stop, and\n"
      "writes DIR/dataset.json, DIR/stop_NN.csv and DIR/scene.json. Ranges get Gaussian noise\n"
      "(the scene's range_sigma_m, or the sensor model's sigma) and random dropout, and are\n"
      "stored in millimetres; each odometry command U_k gets noise with sigma = epsilon * |c| per\n"
      "component. The same scene and seed always give byte-identical files.\n"
      "Prints one summary line (stops, lines, points, no-return beams, bytes written), or with\n"
      "--json one object with the keys scene, out, seed, stops, lines, beams, points, no_return\n"
      "and bytes.";
  c.options = {{"scene", "SCENE.json", "the scene to simulate (required)"},
               {"out", "DIR", "folder to write the dataset into; created if missing (required)"},
               {"seed", "N",
                "seed of all noise (range, dropout, odometry), integer >= 0 (default " +
                    std::to_string(SimulationOptions{}.seed) + ")"},
               {"json", "", "print one JSON object instead of text"}};
  c.min_positional = 0;
  c.max_positional = 0;
  c.run = runSimulate;
  return c;
}

}  // namespace pvgrid::cli
