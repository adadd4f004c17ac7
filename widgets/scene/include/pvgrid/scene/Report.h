#pragma once
/// \file Report.h
/// The evaluation report of `pvgrid eval` and of the workbench's File > Export: an HTML page and
/// its Markdown twin with PNG plots (pose error, accuracy, runtime per step and its parts,
/// compression) rendered without any GUI toolkit, the final figures next to the thesis's, and
/// the options used.

#include <string>
#include <vector>

#include "pvgrid/registration/RegistrationOptions.h"
#include "pvgrid/registration/StepRecord.h"

namespace pvgrid::report {

/// The records of one filter's run.
struct FilterRun {
  /// "rbf", ...
  std::string filter;
  /// The options it ran with.
  RegistrationOptions options;
  /// One record per stop.
  std::vector<StepRecord> records;
};

/// Everything the report shows.
struct ReportInput {
  /// The input path.
  std::string input;
  /// The dataset's name.
  std::string dataset_name;
  /// One run per filter, in the order given.
  std::vector<FilterRun> runs;
};

/// The final figures of one run.
struct FinalFigures {
  /// F1 of the final map (NaN without ground truth).
  double f1 = 0.0;
  /// Mean translation error per stop against truth (or the reference), metres (NaN: none).
  double pose_error_m = 0.0;
  /// Mean rotation error, degrees (NaN: none).
  double pose_error_deg = 0.0;
  /// "truth", "reference" or "" (what the pose error is against).
  std::string pose_reference;
  /// Mean step time of the registrations after the fifth (steps 6..; all matched steps when
  /// there are fewer), seconds.
  double runtime_s = 0.0;
  /// log10(raw points / occupied cells) of the final map.
  double compression = 0.0;
};

/// The final figures of `run`.
FinalFigures finalFigures(const FilterRun& run);

/// Writes DIR/index.html, DIR/report.md (final figures, plots, a table of every step of every
/// run, options) and the PNGs (pose_error.png, accuracy.png,
/// runtime.png, runtime_parts.png, compression.png) and returns the names of the files written.
/// Creates DIR; throws FileError.
std::vector<std::string> writeReport(const ReportInput& input, const std::string& dir);

}  // namespace pvgrid::report
