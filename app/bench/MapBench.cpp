/// \file MapBench.cpp
/// pvgrid_map_bench: crisp pvgrid integration against liboctomap's insertPointCloud on the same
/// rays of the real 3DTK scans, in one process with the same compiler flags. Prints one JSON line
/// per (resolution, threads) case: medians of --runs runs after one warm-up run. `pvgrid bench
/// --against octomap` runs the same cases (BenchRun.h) on any input.
///
/// Usage: pvgrid_map_bench [--data DIR] [--scans N] [--runs N] [--octomap-runs N]
///                         [--resolutions 0.05,0.1,0.2]
///                         [--threads 1,2]

#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "BenchRun.h"
#include "RealScans.h"

using namespace pvgrid;
using namespace pvgrid::bench;

namespace {

std::vector<double> parseList(const std::string& text) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    values.push_back(std::stod(item));
  return values;
}

struct Args {
  std::string data = PVGRID_BENCH_REALDATA_DIR "/3dtk-nodding-laser";
  int scans = 3;
  BenchRunOptions run;
  std::vector<double> resolutions = {0.05, 0.10, 0.20};
  std::vector<int> threads = {1, 2};
};

Args parseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const std::string value = argv[i + 1];
    if (key == "--data") {
      a.data = value;
    } else if (key == "--scans") {
      a.scans = std::stoi(value);
    } else if (key == "--octomap-runs") {
      a.run.octomap_runs = std::stoi(value);
    } else if (key == "--runs") {
      a.run.runs = std::stoi(value);
    } else if (key == "--resolutions") {
      a.resolutions = parseList(value);
    } else if (key == "--threads") {
      a.threads.clear();
      for (double t : parseList(value))
        a.threads.push_back(static_cast<int>(t));
    } else {
      throw std::invalid_argument("unknown option " + key);
    }
  }
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args args = parseArgs(argc, argv);
    BenchInput input;
    input.name = args.data;
    for (RealScan& scan : loadRealScans(args.data, args.scans))
      input.clouds.push_back(std::move(scan.cloud));
    for (double resolution : args.resolutions) {
      for (const BenchCase& c : benchAgainstOctomap(input, resolution, args.threads, args.run)) {
        const double per_scan = 1.0 / static_cast<double>(c.stops);
        std::printf(
            "{\"resolution\": %.3f, \"scans\": %zu, \"points\": %zu, \"ray_steps\": %zu, "
            "\"pvgrid_ms\": %.3f, \"octomap_ms\": %.3f, \"speedup\": %.2f, "
            "\"pvgrid_cpu_ms\": %.3f, \"octomap_cpu_ms\": %.3f, \"cpu_speedup\": %.2f, "
            "\"ray_steps_per_s\": %.4g, \"pvgrid_occupied\": %zu, \"octomap_occupied\": %zu, "
            "\"pvgrid_free\": %zu, \"octomap_free\": %zu, \"agreement\": %.7f, "
            "\"same_log_odds\": %zu, \"union_cells\": %zu, \"pvgrid_bytes\": %zu, "
            "\"octomap_bytes\": %zu, \"memory_ratio\": %.3f, \"threads\": %d}\n",
            c.resolution, c.stops, c.points, c.ray_steps, per_scan * c.pvgrid_ms,
            per_scan * c.octomap_ms, c.octomap_ms / c.pvgrid_ms, per_scan * c.pvgrid_cpu_ms,
            per_scan * c.octomap_cpu_ms, c.octomap_cpu_ms / c.pvgrid_cpu_ms,
            c.ray_steps / (c.pvgrid_ms / 1000.0), c.pvgrid_occupied, c.octomap_occupied,
            c.pvgrid_free, c.octomap_free, c.agreement(), c.same_log_odds, c.union_cells,
            c.pvgrid_bytes, c.octomap_bytes, double(c.pvgrid_bytes) / double(c.octomap_bytes),
            c.threads);
        std::fflush(stdout);
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pvgrid_map_bench: %s\n", e.what());
    return 1;
  }
}
