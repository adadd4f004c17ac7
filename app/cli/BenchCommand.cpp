// pvgrid bench --against octomap --resolution R INPUT [--threads N] [--runs N] [--json]
// Times pvgrid's crisp integration against liboctomap on the same rays and compares the maps
// cell by cell (app/bench's support library; OctoMap headers stay there).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "Commands.h"
#include "MapInput.h"
#include "TerminalProgress.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/map/OccupancyOptions.h"

#ifdef PVGRID_CLI_WITH_OCTOMAP_BENCH
#include "BenchRun.h"
#endif

namespace pvgrid::cli {
namespace {

/// Every number of every occurrence of option `name` ("0.05,0.1" or repeated options).
std::vector<double> numberListOf(const ParsedArgs& args, const std::string& name,
                                 std::vector<double> fallback) {
  std::vector<double> numbers;
  for (const std::string& text : args.valuesOf(name)) {
    for (const std::string& item : splitCommaList(text, "--" + name))
      numbers.push_back(parseNumberList(item, 1, "--" + name).front());
  }
  return numbers.empty() ? fallback : numbers;
}

#ifdef PVGRID_CLI_WITH_OCTOMAP_BENCH

nlohmann::ordered_json finiteOrNull(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json caseJson(const bench::BenchCase& c, const std::string& input) {
  nlohmann::ordered_json j;
  j["resolution"] = c.resolution;
  j["threads"] = c.threads;
  j["stops"] = c.stops;
  j["points"] = c.points;
  j["ray_steps"] = c.ray_steps;
  j["runs"] = c.pvgrid_runs;
  j["octomap_runs"] = c.octomap_runs;
  j["pvgrid_ms"] = finiteOrNull(c.pvgrid_ms);
  j["octomap_ms"] = finiteOrNull(c.octomap_ms);
  j["speedup"] = finiteOrNull(c.octomap_ms / c.pvgrid_ms);
  j["pvgrid_cpu_ms"] = finiteOrNull(c.pvgrid_cpu_ms);
  j["octomap_cpu_ms"] = finiteOrNull(c.octomap_cpu_ms);
  j["cpu_speedup"] = finiteOrNull(c.octomap_cpu_ms / c.pvgrid_cpu_ms);
  j["ray_steps_per_s"] = finiteOrNull(static_cast<double>(c.ray_steps) / (c.pvgrid_ms / 1000.0));
  j["pvgrid_occupied"] = c.pvgrid_occupied;
  j["octomap_occupied"] = c.octomap_occupied;
  j["pvgrid_free"] = c.pvgrid_free;
  j["octomap_free"] = c.octomap_free;
  j["agreement"] = finiteOrNull(c.agreement());
  j["same_log_odds"] = c.same_log_odds;
  j["union_cells"] = c.union_cells;
  j["pvgrid_bytes"] = c.pvgrid_bytes;
  j["octomap_bytes"] = c.octomap_bytes;
  j["memory_ratio"] =
      finiteOrNull(static_cast<double>(c.pvgrid_bytes) / static_cast<double>(c.octomap_bytes));
  j["pvgrid_peak_rss_bytes"] =
      c.pvgrid_peak_rss ? nlohmann::ordered_json(c.pvgrid_peak_rss) : nullptr;
  j["octomap_peak_rss_bytes"] =
      c.octomap_peak_rss ? nlohmann::ordered_json(c.octomap_peak_rss) : nullptr;
  j["core_scaling"] = finiteOrNull(c.core_scaling);
  j["input"] = input;
  return j;
}

void printCaseRow(const bench::BenchCase& c, bool rss) {
  std::printf("%6.3f %3d %10.1f %11.1f %8.1f %8.1f %9.7f %10zu %10zu %6.3f", c.resolution,
              c.threads, c.pvgrid_ms, c.octomap_ms, c.octomap_ms / c.pvgrid_ms,
              c.octomap_cpu_ms / c.pvgrid_cpu_ms, c.agreement(), c.pvgrid_occupied,
              c.octomap_occupied,
              static_cast<double>(c.pvgrid_bytes) / static_cast<double>(c.octomap_bytes));
  if (rss) {
    const double mb = 1024.0 * 1024.0;
    std::printf(" %9.1f %9.1f", static_cast<double>(c.pvgrid_peak_rss) / mb,
                static_cast<double>(c.octomap_peak_rss) / mb);
  }
  std::printf("\n");
  std::fflush(stdout);
}

#endif

int runBench(const ParsedArgs& args) {
  const std::optional<std::string> against = args.value("against");
  if (!against)
    throw InvalidArgument("missing --against octomap (see pvgrid bench --help)");
  if (*against != "octomap")
    throw InvalidArgument("--against: expected octomap, found '" + *against + "'");
  const std::vector<double> resolutions = numberListOf(args, "resolution", {});
  if (resolutions.empty())
    throw InvalidArgument("missing --resolution R (for example 0.05,0.1,0.2)");
  for (double r : resolutions) {
    OccupancyOptions check;  // rejected before any work (OctoMap crashes on r <= 0)
    check.resolution = r;
    check.validate();
  }
  std::vector<int> threads;
  for (const std::string& text : args.valuesOf("threads")) {
    for (const std::string& item : splitCommaList(text, "--threads")) {
      const long long t = parseWholeNumber(item, "--threads");
      if (t < 1 || t > 256)
        throw InvalidArgument("--threads: expected whole numbers 1 to 256, found '" + item + "'");
      threads.push_back(static_cast<int>(t));
    }
  }
  if (threads.empty())
    threads.push_back(1);
#ifndef PVGRID_CLI_WITH_OCTOMAP_BENCH
  throw InvalidArgument("this pvgrid was built without OctoMap (PVGRID_WITH_OCTOMAP=OFF)");
#else
  bench::BenchRunOptions run;
  // Whole numbers checked before they are narrowed to int (4294967298 must not become 2).
  constexpr long long kMaxRuns = 100000;
  if (const auto runs = args.integer("runs")) {
    if (*runs < 1 || *runs > kMaxRuns)
      throw InvalidArgument("--runs: expected 1 to 100000, found '" + *args.value("runs") + "'");
    run.runs = static_cast<int>(*runs);
  }
  if (const auto runs = args.integer("octomap-runs")) {
    if (*runs < 0 || *runs > kMaxRuns) {
      throw InvalidArgument("--octomap-runs: expected 0 to 100000, found '" +
                            *args.value("octomap-runs") + "'");
    }
    run.octomap_runs = static_cast<int>(*runs);
  }
  if (const auto m = args.number("max-range")) {
    if (!(*m > 0.0))
      throw InvalidArgument("--max-range: expected a positive length in metres");
    run.max_range = *m;
  }
  run.measure_rss = args.has("measure-rss");
  const bool json = args.has("json");

  const std::string& input_path = args.positional.front();
  TerminalProgress progress;
  const Dataset dataset = loadDataset(input_path, progress);
  if (dataset.stops.empty())
    throw InvalidArgument("'" + input_path + "' holds no stops");
  const std::optional<Eigen::Vector3f> cloud_origin = cloudOriginOption(args, dataset);
  const PoseSource poses = odometryPoseSource(dataset);
  bench::BenchInput input;
  input.name = input_path;
  for (std::size_t k = 0; k < dataset.stops.size(); ++k) {
    progress.update(static_cast<double>(k) / dataset.stops.size(), "converting stops");
    input.clouds.push_back(worldCloud(dataset, k, poses, cloud_origin));
  }
  progress.finish();

  if (!json) {
    std::printf("%s: %zu stops, %zu points, median of %d runs after a warm-up (all stops)\n",
                input_path.c_str(), input.clouds.size(), input.points(), run.runs);
    std::printf(
        "   res thr  pvgrid_ms  octomap_ms  speedup  cpu_x    agreement   pv_occ     "
        "om_occ   mem_x%s\n",
        run.measure_rss ? "  pv_rss_MB om_rss_MB" : "");
  }
  for (double resolution : resolutions) {
    for (const bench::BenchCase& c : bench::benchAgainstOctomap(input, resolution, threads, run)) {
      if (json) {
        std::cout << caseJson(c, input_path).dump() << "\n" << std::flush;
      } else {
        printCaseRow(c, run.measure_rss);
      }
    }
  }
  return 0;
#endif
}

}  // namespace

Command benchCommand() {
  Command c;
  c.name = "bench";
  c.summary = "time pvgrid's crisp grid against liboctomap on the same rays, compare the maps";
  c.usage =
      "INPUT --against octomap --resolution R[,R...] [--threads N[,N...]] [--runs N]\n"
      "       [--octomap-runs N] [--max-range M] [--origin X,Y,Z] [--measure-rss] [--json]";
  c.description =
      "INPUT is anything 'pvgrid build' reads. Both sides get the same rays: every Hit beam of\n"
      "every stop at its odometry pose (no-return beams are left out, OctoMap has none), in\n"
      "stop order, with OctoMap's default probabilities. Times are medians of --runs runs\n"
      "(default 5) after one warm-up, for all stops together. --resolution and --threads may\n"
      "be repeated or comma-separated; one case per (resolution, threads).\n"
      "With --json one object per case: resolution, threads, stops, points, ray_steps, runs,\n"
      "octomap_runs, pvgrid_ms, octomap_ms, speedup (octomap_ms / pvgrid_ms), pvgrid_cpu_ms,\n"
      "octomap_cpu_ms, cpu_speedup, ray_steps_per_s, pvgrid_occupied, octomap_occupied,\n"
      "pvgrid_free, octomap_free, agreement (share of cells known to either map that both\n"
      "classify the same), same_log_odds, union_cells, pvgrid_bytes, octomap_bytes,\n"
      "memory_ratio, pvgrid_peak_rss_bytes, octomap_peak_rss_bytes (null unless\n"
      "--measure-rss), core_scaling and input. Numbers that are not finite are printed as\n"
      "null. core_scaling: how many cores' worth of CPU that many threads of a compute loop\n"
      "got around the case's runs (2 = two idle cores; near 1 on a busy or throttled machine,\n"
      "when a two-thread time says nothing about scaling).";
  c.options = {
      {"against", "octomap", "the reference implementation (only octomap)"},
      {"resolution", "R", "cell edge(s) in metres; repeatable, comma-separated", true},
      {"threads", "N", "pvgrid worker threads; repeatable, comma-separated (default 1)", true},
      {"runs", "N", "timed runs per side after a warm-up (default 5)"},
      {"octomap-runs", "N",
       "timed OctoMap runs (default: as --runs; 0: OctoMap's map is built once for the cell "
       "comparison but not timed, octomap_ms and speedup are null)"},
      {"max-range", "M", "cut beams longer than M metres on both sides"},
      {"origin", "X,Y,Z", "sensor position of a single cloud (default 0,0,0)"},
      {"measure-rss", "", "also build each map in a child process, report peak RSS"},
      {"json", "", "print one JSON object per case"}};
  c.min_positional = 1;
  c.max_positional = 1;
  c.run = runBench;
  return c;
}

}  // namespace pvgrid::cli
