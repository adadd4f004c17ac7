// pvgrid eval INPUT [--filters rbf,brf,...] --report DIR [--resolution R] [--json]: runs the
// registration session once per filter and writes an HTML + Markdown report with PNG plots.

#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "Commands.h"
#include "SessionArgs.h"
#include "SessionJson.h"
#include "TerminalProgress.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/scene/Report.h"

namespace pvgrid::cli {
namespace {

std::vector<std::string> filterList(const std::string& text) {
  std::vector<std::string> filters = splitCommaList(text, "--filters (such as rbf,brf)");
  for (std::size_t i = 0; i < filters.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (filters[i] == filters[j])
        throw InvalidArgument("--filters names '" + filters[i] + "' twice, in '" + text + "'");
    }
  }
  return filters;
}

int runEval(const ParsedArgs& args) {
  const std::string& input = args.positional.front();
  const auto dir = args.value("report");
  if (!dir)
    throw InvalidArgument("missing --report DIR (see pvgrid eval --help)");
  checkWritableFolder(*dir);  // before the registrations
  const std::vector<std::string> filters =
      filterList(args.value("filters").value_or("rbf,brf,odometry,matching"));
  OccupancyOptions occupancy = RegistrationOptions::defaultOccupancy();
  if (const auto r = args.number("resolution"))
    occupancy.resolution = *r;
  std::vector<RegistrationOptions> options;
  for (const std::string& f : filters) {
    options.push_back(registrationOptionsOf(f, occupancy));  // validates every name first
    applySessionArgs(args, options.back());
  }

  TerminalProgress progress;
  const auto dataset = std::make_shared<const Dataset>(loadDataset(input, progress));
  if (dataset->stops.empty())
    throw InvalidArgument("'" + input + "' holds no stops");
  report::ReportInput report_input;
  report_input.input = input;
  report_input.dataset_name = dataset->name.empty() ? input : dataset->name;
  const bool json = args.has("json");
  for (std::size_t i = 0; i < filters.size(); ++i) {
    RegistrationSession session(dataset, options[i]);
    session.runAll(progress);
    progress.finish();
    report_input.runs.push_back({filters[i], session.options(), session.records()});
    if (json) {
      for (const StepRecord& r : session.records()) {
        nlohmann::ordered_json j;
        // The keys of build --filter's per-stop objects, in their order (the map's blocks and
        // bytes after each step are not kept by a run over all stops).
        j["stop"] = r.stop;
        j["name"] = dataset->stops[static_cast<std::size_t>(r.stop)].name;
        j["points"] = r.points;
        j["beams"] = r.integration.beams;
        j["skipped_beams"] = r.integration.skipped_beams;
        j["occupied"] = r.cells.occupied;
        j["free"] = r.cells.free;
        j["integrate_ms"] = r.timings.integration_ms;
        j["compression"] = r.compression.log10_ratio;
        j["ray_steps"] = r.integration.ray_steps;
        addStepFields(j, r);
        std::cout << j.dump() << "\n" << std::flush;
      }
    } else {
      const report::FinalFigures f = report::finalFigures(report_input.runs.back());
      std::printf(
          "%-9s F1 %s, mean pose error %s mm / %s deg (%s), %.3f s per registration, "
          "compression %.2f decades\n",
          filters[i].c_str(), std::isfinite(f.f1) ? std::to_string(f.f1).c_str() : "-",
          std::isfinite(f.pose_error_m) ? std::to_string(f.pose_error_m * 1e3).c_str() : "-",
          std::isfinite(f.pose_error_deg) ? std::to_string(f.pose_error_deg).c_str() : "-",
          f.pose_reference.empty() ? "no reference" : f.pose_reference.c_str(), f.runtime_s,
          f.compression);
    }
  }
  const std::vector<std::string> files = report::writeReport(report_input, *dir);
  if (json) {
    nlohmann::ordered_json j;
    j["final"] = true;
    j["report"] = *dir;
    j["files"] = files;
    std::cout << j.dump() << "\n";
  } else {
    std::printf("wrote %s/index.html, report.md and %zu plots\n", dir->c_str(), files.size() - 2);
  }
  return 0;
}

}  // namespace

Command evalCommand() {
  Command c;
  c.name = "eval";
  c.summary = "register an input with several pose filters and write an evaluation report";
  c.usage = "INPUT [--filters rbf,brf,...] --report DIR [--resolution R] [--json]";
  c.description =
      "Runs the registration session (docs/registration.md) over INPUT once per filter and\n"
      "writes DIR/index.html and its Markdown twin DIR/report.md with PNG plots rendered by\n"
      "pvgrid itself (pose_error.png, accuracy.png, runtime.png, runtime_parts.png,\n"
      "compression.png), a table of the final figures beside the thesis's (accuracy 0.87,\n"
      "0.23 s per registration after the fifth, two decades of compression) and the options.\n"
      "Pose errors are against ground truth when the input has it, else against a reference\n"
      "registration (3DTK .frames). With --json the per-stop objects of 'pvgrid build --filter'\n"
      "are printed for every filter, then {\"final\": true, \"report\", \"files\"}.";
  c.options = {{"filters", "LIST", "comma-separated filters (default rbf,brf,odometry,matching)"},
               {"report", "DIR", "folder to write the report into (created); required"},
               {"resolution", "R", "cell edge in metres (default 0.05)"},
               {"json", "", "print the per-stop JSON objects and a final one"}};
  for (OptionSpec& o : sessionOptionSpecs())
    c.options.push_back(std::move(o));
  c.min_positional = 1;
  c.max_positional = 1;
  c.run = runEval;
  return c;
}

}  // namespace pvgrid::cli
