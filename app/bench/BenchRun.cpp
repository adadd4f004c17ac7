#include "BenchRun.h"

#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

#include <octomap/OcTree.h>

#include "CoreScaling.h"
#include "OctomapComparison.h"
#include "pvgrid/Error.h"
#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid::bench {
namespace {

/// A "VmXXX:  N kB" line of /proc/self/status in bytes; 0 when absent.
std::size_t statusBytes(const char* field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(field);
  while (std::getline(status, line)) {
    if (line.compare(0, n, field) == 0)
      return std::stoull(line.substr(n + 1)) * 1024;
  }
  return 0;
}

/// Runs `work` once in a forked child and returns how far it raised the child's peak resident
/// set above the resident set it started with (peak reset through /proc/self/clear_refs); 0
/// when that cannot be measured.
std::size_t peakRssGrowthInChild(const std::function<void()>& work) {
  int fds[2];
  if (pipe(fds) != 0)
    return 0;
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return 0;
  }
  if (pid == 0) {
    close(fds[0]);
    unsigned long long growth = 0;
    // Freed heap pages inherited from the parent would be reused without raising the resident
    // set: give them back first, then reset the peak to the current resident set.
    malloc_trim(0);
    std::FILE* clear = std::fopen("/proc/self/clear_refs", "w");
    if (clear != nullptr && std::fputs("5", clear) >= 0 && std::fclose(clear) == 0) {
      const std::size_t base = statusBytes("VmRSS:");
      work();
      const std::size_t peak = statusBytes("VmHWM:");
      growth = peak > base ? peak - base : 0;
    }
    const ssize_t written = write(fds[1], &growth, sizeof growth);
    _exit(written == sizeof growth ? 0 : 1);
  }
  close(fds[1]);
  unsigned long long growth = 0;
  const ssize_t got = read(fds[0], &growth, sizeof growth);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return got == sizeof growth && WIFEXITED(status) && WEXITSTATUS(status) == 0 ? growth : 0;
}

OccupancyOptions optionsFor(double resolution, int threads, const BenchRunOptions& run) {
  OccupancyOptions options;
  options.resolution = resolution;
  options.threads = threads;
  options.max_range = run.max_range;
  options.no_return_free_length = 0.0;  // OctoMap gets the hits only: the same rays
  return options;
}

std::unique_ptr<octomap::OcTree> buildOctomap(const BenchInput& input,
                                              const std::vector<octomap::Pointcloud>& hits,
                                              const OccupancyOptions& options) {
  auto tree = std::make_unique<octomap::OcTree>(options.resolution);
  configureOctomap(*tree, options);
  for (std::size_t s = 0; s < input.clouds.size(); ++s)
    insertIntoOctomap(*tree, input.clouds[s], hits[s], options.max_range);
  return tree;
}

std::unique_ptr<VoxelGrid> buildPvgrid(const BenchInput& input, const OccupancyOptions& options,
                                       std::size_t& ray_steps) {
  auto grid = std::make_unique<VoxelGrid>(options);
  ray_steps = 0;
  for (std::size_t s = 0; s < input.clouds.size(); ++s)
    ray_steps += grid->integrate(input.clouds[s], static_cast<int>(s)).ray_steps;
  return grid;
}

}  // namespace

double median(std::vector<double> values) {
  if (values.empty())
    return std::nan("");
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::size_t BenchInput::points() const {
  std::size_t n = 0;
  for (const Cloud& c : clouds)
    n += c.hitCount();
  return n;
}

std::vector<BenchCase> benchAgainstOctomap(const BenchInput& input, double resolution,
                                           const std::vector<int>& threads,
                                           const BenchRunOptions& run) {
  if (run.runs < 1)
    throw InvalidArgument("--runs must be at least 1, got " + std::to_string(run.runs));
  // OctoMap keys reach +-32768 cells: beyond, its ray casting warns and drops rays, and the two
  // maps would differ for that reason alone.
  const double reach = 32768.0 * resolution;
  for (const Cloud& cloud : input.clouds) {
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (cloud.kinds[i] != BeamKind::Hit)
        continue;
      Eigen::Vector3f end = cloud.points[i];
      const Eigen::Vector3f d = end - cloud.origins[i];
      if (run.max_range > 0.0 && d.norm() > run.max_range)
        end = cloud.origins[i] + d.normalized() * static_cast<float>(run.max_range);
      const double far =
          std::max(cloud.origins[i].cwiseAbs().maxCoeff(), end.cwiseAbs().maxCoeff());
      if (!(far < reach)) {
        throw InvalidArgument("'" + input.name + "': a beam reaches " + std::to_string(far) +
                              " m along an axis, beyond OctoMap's +-" + std::to_string(reach) +
                              " m at " + std::to_string(resolution) +
                              " m cells (use --max-range or a coarser --resolution)");
      }
    }
  }
  std::vector<octomap::Pointcloud> hits;
  for (const Cloud& cloud : input.clouds)
    hits.push_back(octomapHits(cloud));

  const OccupancyOptions base = optionsFor(resolution, 1, run);
  std::unique_ptr<octomap::OcTree> tree;
  std::vector<double> octomap_wall;
  std::vector<double> octomap_cpu;
  const int octomap_runs = run.octomap_runs < 0 ? run.runs : run.octomap_runs;
  for (int r = 0; r <= octomap_runs; ++r) {
    tree.reset();
    const Stopwatch watch;
    tree = buildOctomap(input, hits, base);
    const Timing t = watch.stop();
    if (r > 0) {
      octomap_wall.push_back(t.wall);
      octomap_cpu.push_back(t.cpu);
    }
  }
  std::size_t octomap_rss = 0;
  if (run.measure_rss)
    octomap_rss = peakRssGrowthInChild([&] { buildOctomap(input, hits, base); });

  std::vector<BenchCase> cases;
  for (int thread_count : threads) {
    const OccupancyOptions options = optionsFor(resolution, thread_count, run);
    std::unique_ptr<VoxelGrid> grid;
    std::vector<double> wall;
    std::vector<double> cpu;
    BenchCase c;
    const double scaling_before = coreScaling(thread_count);
    for (int r = 0; r <= run.runs; ++r) {
      grid.reset();
      const Stopwatch watch;
      grid = buildPvgrid(input, options, c.ray_steps);
      const Timing t = watch.stop();
      if (r > 0) {
        wall.push_back(t.wall);
        cpu.push_back(t.cpu);
      }
    }
    c.core_scaling = std::min(scaling_before, coreScaling(thread_count));
    if (run.measure_rss) {
      c.pvgrid_peak_rss = peakRssGrowthInChild([&] {
        std::size_t steps = 0;
        buildPvgrid(input, options, steps);
      });
      c.octomap_peak_rss = octomap_rss;
    }
    const MapComparison m = compareWithOctomap(*grid, *tree);
    c.resolution = resolution;
    c.threads = thread_count;
    c.stops = input.clouds.size();
    c.points = input.points();
    c.pvgrid_runs = run.runs;
    c.octomap_runs = octomap_runs;
    c.pvgrid_ms = 1000.0 * median(wall);
    c.pvgrid_cpu_ms = 1000.0 * median(cpu);
    c.octomap_ms = 1000.0 * median(octomap_wall);
    c.octomap_cpu_ms = 1000.0 * median(octomap_cpu);
    c.pvgrid_occupied = m.pvgrid_occupied;
    c.pvgrid_free = m.pvgrid_free;
    c.octomap_occupied = m.octomap_occupied;
    c.octomap_free = m.octomap_free;
    c.same_state = m.same_state;
    c.same_log_odds = m.same_log_odds;
    c.union_cells = m.union_cells;
    c.pvgrid_bytes = grid->memoryBytes();
    c.octomap_bytes = tree->memoryUsage();
    cases.push_back(c);
  }
  return cases;
}

}  // namespace pvgrid::bench
