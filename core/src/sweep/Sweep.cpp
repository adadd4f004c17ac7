#include "pvgrid/sweep/Sweep.h"

namespace pvgrid {

double Sweep::interpolatedTilt(double t) const {
  const double duration = t_final - t_initial;
  if (!(duration > 0.0))
    return phi_start;
  return phi_start + (phi_end - phi_start) * (t - t_initial) / duration;
}

double Sweep::tiltAt(std::size_t line, double t) const {
  const SweepLine& l = lines[line];
  return l.hasTilt() ? l.tilt : interpolatedTilt(t);
}

std::size_t Sweep::readingCount() const {
  std::size_t n = 0;
  for (const SweepLine& line : lines)
    n += line.ranges.size();
  return n;
}

}  // namespace pvgrid
