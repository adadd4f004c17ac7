#pragma once
/// \file QtProgress.h
/// The GUI's implementation of pvgrid::Progress: thread-safe, so work on a worker thread reports
/// to the GUI thread and reads a Cancel pressed there.

#include <atomic>
#include <functional>
#include <string>

#include "pvgrid/Progress.h"

namespace pvgrid::widgets {

/// Progress shared between a worker thread (update, isCancelled) and the GUI (cancel, fraction).
class QtProgress : public Progress {
 public:
  void update(double fraction, std::string_view stage) override;
  bool isCancelled() const override { return cancelled_.load(); }
  /// Asks the work to stop (called from the GUI thread).
  void cancel() { cancelled_.store(true); }
  /// Last reported fraction in [0, 1].
  double fraction() const { return fraction_.load(); }

 private:
  std::atomic<bool> cancelled_{false};
  std::atomic<double> fraction_{0.0};
};

}  // namespace pvgrid::widgets
