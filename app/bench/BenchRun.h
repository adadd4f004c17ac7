#pragma once
/// \file BenchRun.h
/// pvgrid's crisp grid against liboctomap on the same rays: timing (median of runs after a
/// warm-up), cell-by-cell agreement, memory. Shared by `pvgrid bench` and pvgrid_map_bench;
/// OctoMap headers stay in the .cpp files of this library.

#include <chrono>
#include <cstddef>
#include <ctime>
#include <string>
#include <vector>

#include "pvgrid/sweep/Cloud.h"

namespace pvgrid::bench {

/// Wall and process CPU seconds of one run (CPU time is robust against other load on the
/// machine; with several threads it is the sum over them).
struct Timing {
  /// Wall-clock seconds.
  double wall = 0.0;
  /// Process CPU seconds.
  double cpu = 0.0;
};

/// Measures wall and process CPU time from construction to stop().
class Stopwatch {
 public:
  /// Starts both clocks.
  Stopwatch() : wall_(std::chrono::steady_clock::now()), cpu_(cpuSeconds()) {}
  /// Seconds since construction.
  Timing stop() const {
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count(),
            cpuSeconds() - cpu_};
  }

 private:
  static double cpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  }
  std::chrono::steady_clock::time_point wall_;
  double cpu_;
};

/// Median of `values`; NaN when empty.
double median(std::vector<double> values);

/// The rays of a benchmark: one world-frame cloud per stop (Hit beams only reach OctoMap).
struct BenchInput {
  /// Where the clouds came from (printed as "input").
  std::string name;
  /// One cloud per stop, points and beam origins in the world frame.
  std::vector<Cloud> clouds;
  /// Hit beams over all clouds.
  std::size_t points() const;
};

/// How the cases are run.
struct BenchRunOptions {
  /// Timed runs per side after one untimed warm-up run (the median is reported).
  int runs = 5;
  /// Timed OctoMap runs; -1 = as many as `runs` (OctoMap is ~30x slower).
  int octomap_runs = -1;
  /// Beams longer than this are cut (free space only); -1 = full range (both sides).
  double max_range = -1.0;
  /// Also build each map once in a forked child and report its peak resident set growth.
  bool measure_rss = false;
};

/// One (resolution, threads) case.
struct BenchCase {
  /// Cell edge, metres.
  double resolution = 0.0;
  /// pvgrid worker threads.
  int threads = 1;
  /// Clouds integrated.
  std::size_t stops = 0;
  /// Hit beams integrated.
  std::size_t points = 0;
  /// pvgrid's DDA steps over all stops.
  std::size_t ray_steps = 0;
  /// Timed runs of each side.
  int pvgrid_runs = 0;
  /// See pvgrid_runs.
  int octomap_runs = 0;
  /// Median wall time of integrating all stops, milliseconds.
  double pvgrid_ms = 0.0;
  /// Median process CPU time of the same, milliseconds.
  double pvgrid_cpu_ms = 0.0;
  /// OctoMap's median wall time, milliseconds.
  double octomap_ms = 0.0;
  /// OctoMap's median process CPU time, milliseconds.
  double octomap_cpu_ms = 0.0;
  /// Occupied cells of pvgrid.
  std::size_t pvgrid_occupied = 0;
  /// Free cells of pvgrid.
  std::size_t pvgrid_free = 0;
  /// Occupied cells of OctoMap (pruned leaves expanded).
  std::size_t octomap_occupied = 0;
  /// Free cells of OctoMap.
  std::size_t octomap_free = 0;
  /// Cells observed by both with the same state.
  std::size_t same_state = 0;
  /// Cells observed by both with bitwise equal log-odds.
  std::size_t same_log_odds = 0;
  /// Cells observed by either.
  std::size_t union_cells = 0;
  /// VoxelGrid::memoryBytes() of pvgrid's map.
  std::size_t pvgrid_bytes = 0;
  /// OcTree::memoryUsage() of OctoMap's map.
  std::size_t octomap_bytes = 0;
  /// Peak resident set growth of building pvgrid's map in a child process, bytes; 0 = not
  /// measured.
  std::size_t pvgrid_peak_rss = 0;
  /// The same for OctoMap.
  std::size_t octomap_peak_rss = 0;
  /// Cores' worth of CPU `threads` threads of a compute loop got around this case's pvgrid runs
  /// (the smaller of the checks before and after them; coreScaling): a two-thread timing shows
  /// scaling only when this is near 2.
  double core_scaling = 1.0;
  /// same_state / union_cells (1 when both maps are empty).
  double agreement() const { return union_cells ? double(same_state) / double(union_cells) : 1.0; }
};

/// Runs OctoMap once per resolution (warm-up plus runs) and pvgrid once per thread count on the
/// same rays, then compares the maps cell by cell: one case per entry of `threads`, in order.
/// OctoMap gets each cloud's Hit beams through insertPointCloud when all beams share one origin,
/// otherwise through the same steps with each beam's own origin (computeRayKeys into key sets,
/// occupied wins, then updateNode), exactly what pvgrid's crisp mode computes.
std::vector<BenchCase> benchAgainstOctomap(const BenchInput& input, double resolution,
                                           const std::vector<int>& threads,
                                           const BenchRunOptions& options);

}  // namespace pvgrid::bench
