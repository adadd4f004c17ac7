#include "TerminalProgress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace pvgrid::cli {

TerminalProgress::TerminalProgress() : enabled_(::isatty(STDERR_FILENO) == 1) {}

TerminalProgress::~TerminalProgress() {
  finish();
}

void TerminalProgress::update(double fraction, std::string_view stage) {
  if (!enabled_)
    return;
  const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0 + 0.5);
  if (percent == last_percent_ && stage == last_stage_)
    return;
  last_percent_ = percent;
  last_stage_ = std::string(stage);
  constexpr int kWidth = 30;
  const int filled = percent * kWidth / 100;
  std::fprintf(stderr, "\r\033[K%-24.24s [%s%s] %3d%%", last_stage_.c_str(),
               std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
               percent);
  std::fflush(stderr);
  drawn_ = true;
}

void TerminalProgress::finish() {
  if (enabled_ && drawn_) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  }
  drawn_ = false;
  last_percent_ = -1;
}

}  // namespace pvgrid::cli
