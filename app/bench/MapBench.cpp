/// \file MapBench.cpp
/// pvgrid_map_bench: crisp pvgrid integration against liboctomap's insertPointCloud on the same
/// rays of the real 3DTK scans, in one process with the same compiler flags. Prints one JSON line
/// per (resolution, threads) case: medians of --runs runs after one warm-up run.
///
/// Usage: pvgrid_map_bench [--data DIR] [--scans N] [--runs N] [--octomap-runs N]
///                         [--resolutions 0.05,0.1,0.2]
///                         [--threads 1,2]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "OctomapComparison.h"
#include "RealScans.h"
#include "pvgrid/map/VoxelGrid.h"

using namespace pvgrid;
using namespace pvgrid::bench;

namespace {

using Clock = std::chrono::steady_clock;

/// Wall and process CPU seconds of one run (CPU time is robust against other load on the
/// machine; with several threads it is the sum over them).
struct Timing {
  double wall = 0.0;
  double cpu = 0.0;
};

/// Measures wall and process CPU time from construction to stop().
class Stopwatch {
 public:
  Stopwatch() : wall_(Clock::now()), cpu_(cpuSeconds()) {}
  Timing stop() const {
    return {std::chrono::duration<double>(Clock::now() - wall_).count(), cpuSeconds() - cpu_};
  }

 private:
  static double cpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  }
  Clock::time_point wall_;
  double cpu_;
};

double median(std::vector<double> v) {
  if (v.empty())
    return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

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
  int runs = 5;
  int octomap_runs = -1;  // -1: as many as --runs; 0: OctoMap only built once, not timed
  std::vector<double> resolutions = {0.05, 0.10, 0.20};
  std::vector<double> threads = {1, 2};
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
      a.octomap_runs = std::stoi(value);
    } else if (key == "--runs") {
      a.runs = std::stoi(value);
    } else if (key == "--resolutions") {
      a.resolutions = parseList(value);
    } else if (key == "--threads") {
      a.threads = parseList(value);
    } else {
      throw std::invalid_argument("unknown option " + key);
    }
  }
  return a;
}

/// Integrates all scans into a fresh OcTree (kept in `tree`).
Timing runOctomap(const std::vector<octomap::Pointcloud>& clouds,
                  const std::vector<RealScan>& scans, const OccupancyOptions& options,
                  std::unique_ptr<octomap::OcTree>& tree) {
  tree = std::make_unique<octomap::OcTree>(options.resolution);
  configureOctomap(*tree, options);
  const Stopwatch watch;
  for (std::size_t s = 0; s < scans.size(); ++s) {
    const Eigen::Vector3f& o = scans[s].origin;
    tree->insertPointCloud(clouds[s], octomap::point3d(o.x(), o.y(), o.z()), options.max_range);
  }
  return watch.stop();
}

/// Integrates all scans into a fresh VoxelGrid (kept in `grid`); sums the ray steps.
Timing runPvgrid(const std::vector<RealScan>& scans, const OccupancyOptions& options,
                 std::unique_ptr<VoxelGrid>& grid, std::size_t& ray_steps) {
  grid = std::make_unique<VoxelGrid>(options);
  ray_steps = 0;
  const Stopwatch watch;
  for (std::size_t s = 0; s < scans.size(); ++s) {
    ray_steps += grid->integrate(scans[s].cloud, static_cast<int>(s)).ray_steps;
  }
  return watch.stop();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args args = parseArgs(argc, argv);
    const std::vector<RealScan> scans = loadRealScans(args.data, args.scans);
    std::vector<octomap::Pointcloud> clouds;
    std::size_t points = 0;
    for (const RealScan& s : scans) {
      clouds.push_back(octomapHits(s.cloud));
      points += clouds.back().size();
    }
    for (double resolution : args.resolutions) {
      OccupancyOptions options;
      options.resolution = resolution;
      options.no_return_free_length = 0.0;  // OctoMap gets the hits only: the same rays

      std::unique_ptr<octomap::OcTree> tree;
      std::vector<double> octomap_s;
      std::vector<double> octomap_cpu_s;
      const int octomap_runs = args.octomap_runs < 0 ? args.runs : args.octomap_runs;
      for (int r = 0; r <= octomap_runs; ++r) {
        const Timing t = runOctomap(clouds, scans, options, tree);
        if (r > 0) {
          octomap_s.push_back(t.wall);
          octomap_cpu_s.push_back(t.cpu);
        }
      }
      const double per_scan_ms = 1000.0 / scans.size();
      const double octomap_ms = per_scan_ms * median(octomap_s);
      const double octomap_cpu_ms = per_scan_ms * median(octomap_cpu_s);

      for (double threads : args.threads) {
        options.threads = static_cast<int>(threads);
        std::unique_ptr<VoxelGrid> grid;
        std::vector<double> pvgrid_s;
        std::vector<double> pvgrid_cpu_s;
        std::size_t ray_steps = 0;
        for (int r = 0; r <= args.runs; ++r) {
          const Timing t = runPvgrid(scans, options, grid, ray_steps);
          if (r > 0) {
            pvgrid_s.push_back(t.wall);
            pvgrid_cpu_s.push_back(t.cpu);
          }
        }
        const double pvgrid_ms = per_scan_ms * median(pvgrid_s);
        const double pvgrid_cpu_ms = per_scan_ms * median(pvgrid_cpu_s);
        const MapComparison c = compareWithOctomap(*grid, *tree);
        std::printf(
            "{\"resolution\": %.3f, \"scans\": %zu, \"points\": %zu, \"ray_steps\": %zu, "
            "\"pvgrid_ms\": %.3f, \"octomap_ms\": %.3f, \"speedup\": %.2f, "
            "\"pvgrid_cpu_ms\": %.3f, \"octomap_cpu_ms\": %.3f, \"cpu_speedup\": %.2f, "
            "\"ray_steps_per_s\": %.4g, \"pvgrid_occupied\": %zu, \"octomap_occupied\": %zu, "
            "\"pvgrid_free\": %zu, \"octomap_free\": %zu, \"agreement\": %.7f, "
            "\"same_log_odds\": %zu, \"union_cells\": %zu, \"pvgrid_bytes\": %zu, "
            "\"octomap_bytes\": %zu, \"memory_ratio\": %.3f, \"threads\": %d}\n",
            resolution, scans.size(), points, ray_steps, pvgrid_ms, octomap_ms,
            octomap_ms / pvgrid_ms, pvgrid_cpu_ms, octomap_cpu_ms, octomap_cpu_ms / pvgrid_cpu_ms,
            ray_steps / (median(pvgrid_s)), c.pvgrid_occupied, c.octomap_occupied, c.pvgrid_free,
            c.octomap_free, c.agreement(), c.same_log_odds, c.union_cells, grid->memoryBytes(),
            tree->memoryUsage(), double(grid->memoryBytes()) / double(tree->memoryUsage()),
            options.threads);
        std::fflush(stdout);
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pvgrid_map_bench: %s\n", e.what());
    return 1;
  }
}
