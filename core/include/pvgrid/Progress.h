#pragma once
/// \file Progress.h
/// The core's progress-and-cancel interface: the GUI implements it with a dialog, the CLI with a
/// terminal bar; the core never knows which.

#include <string_view>

namespace pvgrid {

/// Receives progress of long work and tells it whether to stop.
class Progress {
 public:
  virtual ~Progress() = default;
  /// `fraction` in [0, 1] of the whole job; `stage` names the current part.
  virtual void update(double fraction, std::string_view stage) {
    (void)fraction;
    (void)stage;
  }
  /// True once the user asked to stop; long work polls it and throws pvgrid::Cancelled.
  virtual bool isCancelled() const { return false; }
};

/// A Progress that ignores reports and never cancels.
Progress& nullProgress();

/// Throws pvgrid::Cancelled when `progress` reports cancellation.
void throwIfCancelled(const Progress& progress);

}  // namespace pvgrid
