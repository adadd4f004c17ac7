#pragma once
/// \file TerminalProgress.h
/// The command line's implementation of pvgrid::Progress: a one-line bar on a terminal's standard
/// error, nothing at all when standard error is not a terminal.

#include <chrono>
#include <string>

#include "pvgrid/Progress.h"

namespace pvgrid::cli {

/// Draws "stage [#####.....] 50%" on stderr when it is a terminal; silent otherwise.
class TerminalProgress : public Progress {
 public:
  TerminalProgress();
  ~TerminalProgress() override;
  void update(double fraction, std::string_view stage) override;
  /// Clears the bar line (called before printing results).
  void finish();

 private:
  bool enabled_ = false;
  bool drawn_ = false;
  int last_percent_ = -1;
  std::string last_stage_;
};

}  // namespace pvgrid::cli
