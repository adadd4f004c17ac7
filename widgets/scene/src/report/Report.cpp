#include "pvgrid/scene/Report.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include "Plot.h"
#include "pvgrid/Error.h"
#include "pvgrid/Units.h"
#include "pvgrid/scene/Image.h"

namespace pvgrid::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The thesis's figures (method.md, "What the thesis did and reported").
constexpr double kThesisAccuracy = 0.87;
constexpr double kThesisRuntimeS = 0.23;
constexpr double kThesisCompression = 2.0;

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v))
    return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

bool hasTruth(const FilterRun& run) {
  for (const StepRecord& r : run.records)
    if (r.pose_error)
      return true;
  return false;
}

bool hasReference(const FilterRun& run) {
  for (const StepRecord& r : run.records)
    if (r.reference_error)
      return true;
  return false;
}

/// Per stop: the pose error against truth, else against the reference; NaN where none.
std::vector<double> poseErrors(const FilterRun& run, bool rotation) {
  const bool truth = hasTruth(run);
  std::vector<double> out;
  for (const StepRecord& r : run.records) {
    const std::optional<PoseError>& e = truth ? r.pose_error : r.reference_error;
    out.push_back(e ? (rotation ? e->rotation_deg : e->translation_m * 1000.0) : kNaN);
  }
  return out;
}

std::vector<double> stops(const FilterRun& run) {
  std::vector<double> x;
  for (const StepRecord& r : run.records)
    x.push_back(r.stop);
  return x;
}

template <class F>
PlotSpec perFilter(const ReportInput& input, const std::string& title, const std::string& y_label,
                   F&& value) {
  PlotSpec spec;
  spec.title = title;
  spec.x_label = "stop k";
  spec.y_label = y_label;
  for (std::size_t i = 0; i < input.runs.size(); ++i) {
    Series s;
    s.name = input.runs[i].filter;
    s.color = paletteColor(static_cast<int>(i));
    s.x = stops(input.runs[i]);
    for (const StepRecord& r : input.runs[i].records)
      s.y.push_back(value(r));
    spec.series.push_back(std::move(s));
  }
  return spec;
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out)
    throw FileError(path.string(), "write");
}

std::string optionsText(const RegistrationOptions& o) {
  std::ostringstream out;
  out << "filter " << o.filter << "; matcher " << matchMethodName(o.matcher.method) << ", target "
      << matchTargetName(o.target) << " (leaf " << o.target_leaf_size << " m), schedule";
  for (const MatchStage& s : o.schedule)
    out << " [leaf " << s.voxel_leaf_size << " m, max distance " << s.max_correspondence_distance
        << " m, " << s.max_iterations << " it]";
  if (o.match_max_range > 0.0)
    out << ", hits within " << o.match_max_range << " m";
  else
    out << ", every hit";
  out << "; epsilon " << o.filter_options.odometry_epsilon << ", odometry floors "
      << o.filter_options.odometry_floor_translation << " m / "
      << radToDeg(o.filter_options.odometry_floor_rotation) << " deg, measurement floors "
      << o.filter_options.measurement_floor_translation << " m / "
      << radToDeg(o.filter_options.measurement_floor_rotation) << " deg; grid "
      << o.occupancy.resolution << " m, "
      << (o.occupancy.mode == OccupancyMode::Crisp ? "crisp" : "relaxed") << " (spread "
      << o.occupancy.spread_sigmas << " sigma, tau " << o.occupancy.tau
      << "), sigma_pose from the posterior: " << (o.pose_sigma_of_map ? "yes" : "no");
  return out.str();
}

/// The table of every step of every run: stop, its name, points, occupied cells, step time and
/// the pose error against truth (or the reference).
void writeStepTables(const ReportInput& input, std::ostringstream& md, std::ostringstream& html) {
  md << "## Steps\n\n| filter | stop | name | points | occupied cells | step (ms) | pose error "
        "(mm) |\n|---|---|---|---|---|---|---|\n";
  html << "<h2>Steps</h2>\n<table>\n<tr><th>filter</th><th>stop</th><th>name</th><th>points</th>"
          "<th>occupied cells</th><th>step (ms)</th><th>pose error (mm)</th></tr>\n";
  for (const FilterRun& run : input.runs) {
    const std::vector<double> errors = poseErrors(run, false);
    for (std::size_t i = 0; i < run.records.size(); ++i) {
      const StepRecord& r = run.records[i];
      const std::string cells[] = {run.filter,
                                   std::to_string(r.stop),
                                   r.stop_name.empty() ? "-" : r.stop_name,
                                   std::to_string(r.points),
                                   std::to_string(r.cells.occupied),
                                   fixed(r.timings.step_ms, 1),
                                   fixed(errors[i], 1)};
      md << "|";
      html << "<tr>";
      for (const std::string& c : cells) {
        md << " " << c << " |";
        html << "<td>" << c << "</td>";
      }
      md << "\n";
      html << "</tr>\n";
    }
  }
  md << "\n";
  html << "</table>\n";
}

}  // namespace

FinalFigures finalFigures(const FilterRun& run) {
  FinalFigures f;
  f.f1 = kNaN;
  f.pose_error_m = kNaN;
  f.pose_error_deg = kNaN;
  f.runtime_s = kNaN;
  f.compression = kNaN;
  if (run.records.empty())
    return f;
  const StepRecord& last = run.records.back();
  if (last.accuracy)
    f.f1 = last.accuracy->f1;
  f.compression = last.compression.log10_ratio;
  const std::vector<double> t = poseErrors(run, false);
  const std::vector<double> r = poseErrors(run, true);
  double st = 0.0, sr = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::isfinite(t[i])) {
      st += t[i] / 1000.0;
      sr += r[i];
      ++n;
    }
  }
  if (n > 0) {
    f.pose_error_m = st / n;
    f.pose_error_deg = sr / n;
    f.pose_reference = hasTruth(run) ? "truth" : "reference";
  }
  // "Runtime per registration converging to 0.23 s after the fifth registration": steps 6...
  const std::size_t first = run.records.size() > 6 ? 6 : (run.records.size() > 1 ? 1 : 0);
  double sum = 0.0;
  for (std::size_t i = first; i < run.records.size(); ++i)
    sum += run.records[i].timings.step_ms;
  f.runtime_s = sum / 1000.0 / static_cast<double>(run.records.size() - first);
  return f;
}

std::vector<std::string> writeReport(const ReportInput& input, const std::string& dir) {
  const std::filesystem::path root(dir);
  std::error_code ec;
  std::filesystem::create_directories(root, ec);
  if (!std::filesystem::is_directory(root))
    throw FileError(dir, "create", ec.message());
  // Everything is rendered first and written only once every target is known to be writable,
  // so a report that cannot be written leaves an earlier report in `dir` as it was.
  std::vector<std::pair<std::string, RgbImage>> plots_out;
  const auto png = [&](const std::string& name, const PlotSpec& spec) {
    plots_out.emplace_back(name, renderPlot(spec));
  };

  const bool truth = !input.runs.empty() && hasTruth(input.runs.front());
  const bool reference = !input.runs.empty() && hasReference(input.runs.front());
  const std::string against = truth ? "ground truth" : (reference ? "reference (.frames)" : "");
  {
    PlotSpec spec;
    spec.title = "pose error per stop" + (against.empty() ? "" : " vs " + against);
    spec.x_label = "stop k";
    spec.y_label = "translation mm (solid) / rotation deg x 10 (dots)";
    spec.empty_note = "no ground truth or reference";
    for (std::size_t i = 0; i < input.runs.size(); ++i) {
      Series t;
      t.name = input.runs[i].filter + " mm";
      t.color = paletteColor(static_cast<int>(i));
      t.x = stops(input.runs[i]);
      t.y = poseErrors(input.runs[i], false);
      Series r = t;
      r.name = input.runs[i].filter + " deg x10";
      r.color = {static_cast<std::uint8_t>(t.color.r / 2 + 100),
                 static_cast<std::uint8_t>(t.color.g / 2 + 100),
                 static_cast<std::uint8_t>(t.color.b / 2 + 100)};
      r.y = poseErrors(input.runs[i], true);
      for (double& v : r.y)
        v *= 10.0;
      if (!against.empty()) {
        spec.series.push_back(std::move(t));
        spec.series.push_back(std::move(r));
      }
    }
    png("pose_error.png", spec);
  }
  {
    PlotSpec spec = perFilter(input, "accuracy per stop (F1)", "F1", [](const StepRecord& r) {
      return r.accuracy ? r.accuracy->f1 : kNaN;
    });
    spec.empty_note = "no ground-truth scene";
    png("accuracy.png", spec);
  }
  png("runtime.png", perFilter(input, "runtime per step", "ms",
                               [](const StepRecord& r) { return r.timings.step_ms; }));
  {
    PlotSpec spec;
    spec.title = "runtime per part (" + (input.runs.empty() ? "" : input.runs.front().filter) + ")";
    spec.x_label = "stop k";
    spec.y_label = "ms";
    if (!input.runs.empty()) {
      const FilterRun& run = input.runs.front();
      const char* names[] = {"conversion", "matching", "fusion", "integration",
                             "gradient",   "target",   "step"};
      for (int part = 0; part < 7; ++part) {
        Series s;
        s.name = names[part];
        s.color = paletteColor(part);
        s.x = stops(run);
        for (const StepRecord& r : run.records) {
          const StepTimings& t = r.timings;
          const double v[] = {t.conversion_ms, t.matching_ms, t.fusion_ms, t.integration_ms,
                              t.gradient_ms,   t.target_ms,   t.step_ms};
          s.y.push_back(v[part]);
        }
        spec.series.push_back(std::move(s));
      }
    }
    png("runtime_parts.png", spec);
  }
  png("compression.png", perFilter(input, "compression log10(points / occupied cells)", "decades",
                                   [](const StepRecord& r) { return r.compression.log10_ratio; }));

  // The table of final figures beside the thesis's.
  std::vector<FinalFigures> finals;
  for (const FilterRun& run : input.runs)
    finals.push_back(finalFigures(run));
  std::ostringstream md;
  std::ostringstream html;
  md << "# pvgrid evaluation: " << input.dataset_name << "\n\nInput: `" << input.input
     << "`\n\n## Final figures\n\n| figure | thesis |";
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>pvgrid evaluation: "
       << input.dataset_name
       << "</title><style>body{font-family:sans-serif;max-width:60em;margin:2em auto}"
          "table{border-collapse:collapse}td,th{border:1px solid #999;padding:4px 8px;"
          "text-align:right}</style></head><body>\n<h1>pvgrid evaluation: "
       << input.dataset_name << "</h1>\n<p>Input: <code>" << input.input
       << "</code></p>\n<h2>Final figures</h2>\n<table>\n<tr><th>figure</th><th>thesis</th>";
  for (const FilterRun& run : input.runs) {
    md << " " << run.filter << " |";
    html << "<th>" << run.filter << "</th>";
  }
  md << "\n|---|---|";
  for (std::size_t i = 0; i < input.runs.size(); ++i)
    md << "---|";
  md << "\n";
  html << "</tr>\n";
  const auto row = [&](const std::string& name, const std::string& thesis, auto value) {
    md << "| " << name << " | " << thesis << " |";
    html << "<tr><td style=\"text-align:left\">" << name << "</td><td>" << thesis << "</td>";
    for (const FinalFigures& f : finals) {
      const std::string v = value(f);
      md << " " << v << " |";
      html << "<td>" << v << "</td>";
    }
    md << "\n";
    html << "</tr>\n";
  };
  row("accuracy (F1 of the final map)", fixed(kThesisAccuracy, 2),
      [](const FinalFigures& f) { return fixed(f.f1, 3); });
  row("runtime per registration after the fifth (s)", fixed(kThesisRuntimeS, 2),
      [](const FinalFigures& f) { return fixed(f.runtime_s, 3); });
  row("compression (decades)", fixed(kThesisCompression, 0),
      [](const FinalFigures& f) { return fixed(f.compression, 2); });
  row("mean pose error (mm)" + std::string(against.empty() ? "" : ", vs " + against), "-",
      [](const FinalFigures& f) { return fixed(f.pose_error_m * 1000.0, 1); });
  row("mean pose error (deg)", "-",
      [](const FinalFigures& f) { return fixed(f.pose_error_deg, 3); });
  html << "</table>\n";

  const char* plots[][2] = {{"pose_error.png", "Pose error per stop"},
                            {"accuracy.png", "Accuracy per stop"},
                            {"runtime.png", "Runtime per step"},
                            {"runtime_parts.png", "Runtime per part"},
                            {"compression.png", "Compression"}};
  md << "\n## Plots\n\n";
  html << "<h2>Plots</h2>\n";
  for (const auto& p : plots) {
    md << "### " << p[1] << "\n\n![" << p[1] << "](" << p[0] << ")\n\n";
    html << "<h3>" << p[1] << "</h3>\n<p><img src=\"" << p[0] << "\" alt=\"" << p[1] << "\"></p>\n";
  }
  writeStepTables(input, md, html);
  md << "## Options\n\n";
  html << "<h2>Options</h2>\n<ul>\n";
  for (const FilterRun& run : input.runs) {
    md << "- " << optionsText(run.options) << "\n";
    html << "<li>" << optionsText(run.options) << "</li>\n";
  }
  html << "</ul>\n</body></html>\n";
  std::vector<std::string> written;
  for (const auto& [name, image] : plots_out)
    written.push_back(name);
  written.push_back("report.md");
  written.push_back("index.html");
  if (::access(root.c_str(), W_OK) != 0)
    throw FileError(dir, "write the report into",
                    "the folder is not writable; nothing was written");
  for (const std::string& name : written) {
    const std::filesystem::path target = root / name;
    if (std::filesystem::exists(target) && !std::filesystem::is_regular_file(target)) {
      throw FileError(target.string(), "write",
                      "something other than a file is in the way; nothing was written");
    }
  }
  for (const auto& [name, image] : plots_out)
    writePng(image, (root / name).string());
  writeText(root / "report.md", md.str());
  writeText(root / "index.html", html.str());
  return written;
}

}  // namespace pvgrid::report
