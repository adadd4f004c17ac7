#include "pvgrid/analysis/Streamline.h"

#include <cmath>

#include "pvgrid/Error.h"

namespace pvgrid {
namespace {

/// The unit direction at `x`, or the reason why there is none.
struct Direction {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  bool ok = false;
  StreamlineStop stop = StreamlineStop::LeftVolume;
};

class Tracer {
 public:
  Tracer(const GradientField& field, const StreamlineOptions& options)
      : field_(field),
        options_(options),
        sign_(options.direction == FieldDirection::Descent ? -1.0 : 1.0) {}

  Direction at(const Eigen::Vector3d& x) const {
    Direction r;
    const Lattice& l = field_.lattice;
    if (!l.containsPoint(x))
      return r;
    const Eigen::Vector3i c = l.nearestCell(x);
    if (options_.stop_at_unknown && field_.unknown[l.index(c.x(), c.y(), c.z())]) {
      r.stop = StreamlineStop::Unknown;
      return r;
    }
    const GradientSample s = sampleGradient(field_, x);
    if (!s.valid) {
      r.stop = StreamlineStop::Unknown;
      return r;
    }
    const double m = s.gradient.norm();
    if (!(m >= options_.min_magnitude) || m == 0.0) {
      r.stop = StreamlineStop::SmallMagnitude;
      return r;
    }
    r.d = sign_ * s.gradient / m;
    r.ok = true;
    return r;
  }

  /// One step of length h from x; false (and `stop`) when a stage has no direction.
  bool step(const Eigen::Vector3d& x, double h, Eigen::Vector3d& next, StreamlineStop& stop) const {
    const Direction k1 = at(x);
    if (!k1.ok) {
      stop = k1.stop;
      return false;
    }
    const Direction k2 = at(x + 0.5 * h * k1.d);
    if (!k2.ok) {
      stop = k2.stop;
      return false;
    }
    if (options_.integrator == StreamlineIntegrator::Rk2) {
      next = x + h * k2.d;
      return true;
    }
    const Direction k3 = at(x + 0.5 * h * k2.d);
    if (!k3.ok) {
      stop = k3.stop;
      return false;
    }
    const Direction k4 = at(x + h * k3.d);
    if (!k4.ok) {
      stop = k4.stop;
      return false;
    }
    next = x + (h / 6.0) * (k1.d + 2.0 * k2.d + 2.0 * k3.d + k4.d);
    return true;
  }

 private:
  const GradientField& field_;
  const StreamlineOptions& options_;
  double sign_;
};

}  // namespace

Streamline traceStreamline(const GradientField& field, const Eigen::Vector3d& seed,
                           const StreamlineOptions& options) {
  if (!(options.step_cells > 0.0) || !(options.max_length > 0.0) || options.max_steps < 1 ||
      !(options.min_magnitude >= 0.0))
    throw InvalidArgument(
        "streamline: step_cells and max_length must be > 0, max_steps >= 1, min_magnitude >= 0");
  Streamline line;
  line.points.push_back(seed);
  const Tracer tracer(field, options);
  const double h = options.step_cells * field.lattice.spacing;
  Eigen::Vector3d x = seed;
  for (int n = 0; n < options.max_steps; ++n) {
    Eigen::Vector3d next;
    StreamlineStop stop = StreamlineStop::MaxSteps;
    if (!tracer.step(x, h, next, stop)) {
      line.stop = stop;
      return line;
    }
    if (!field.lattice.containsPoint(next)) {
      line.stop = StreamlineStop::LeftVolume;
      return line;
    }
    const double dl = (next - x).norm();
    if (line.length + dl >= options.max_length) {
      // Shorten the last step so the line ends exactly at max_length.
      const double keep = (options.max_length - line.length) / dl;
      next = x + keep * (next - x);
      line.points.push_back(next);
      line.length = options.max_length;
      line.stop = StreamlineStop::MaxLength;
      return line;
    }
    line.points.push_back(next);
    line.length += dl;
    x = next;
  }
  line.stop = StreamlineStop::MaxSteps;
  return line;
}

std::vector<Streamline> traceStreamlines(const GradientField& field,
                                         const std::vector<Eigen::Vector3d>& seeds,
                                         const StreamlineOptions& options) {
  std::vector<Streamline> lines;
  lines.reserve(seeds.size());
  for (const Eigen::Vector3d& seed : seeds)
    lines.push_back(traceStreamline(field, seed, options));
  return lines;
}

}  // namespace pvgrid
