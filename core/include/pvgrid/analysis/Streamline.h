#pragma once
/// \file Streamline.h
/// Field lines of the probability gradient: from seed points along -grad p (or +grad p), on the
/// trilinearly interpolated field, with fixed-length RK2 or RK4 steps.

#include <vector>

#include <Eigen/Core>

#include "pvgrid/analysis/Gradient.h"

namespace pvgrid {

/// Runge-Kutta order of the tracer.
enum class StreamlineIntegrator : unsigned char {
  Rk2,  ///< Midpoint rule.
  Rk4,  ///< Classical fourth order.
};

/// Why a streamline ended.
enum class StreamlineStop : unsigned char {
  MaxLength,       ///< Reached options.max_length.
  MaxSteps,        ///< Took options.max_steps steps.
  SmallMagnitude,  ///< |grad p| fell below options.min_magnitude (flat field, or a sink).
  LeftVolume,      ///< The next point would leave the lattice.
  Unknown,         ///< Entered a never-observed cell, or a masked part of the field.
};

/// Options of traceStreamline.
struct StreamlineOptions {
  /// Follow -grad p (Descent, away from obstacles) or +grad p.
  FieldDirection direction = FieldDirection::Descent;
  /// RK2 or RK4.
  StreamlineIntegrator integrator = StreamlineIntegrator::Rk4;
  /// Step length in cells (step = step_cells * spacing along the unit direction), > 0.
  double step_cells = 0.5;
  /// Longest line, metres (> 0).
  double max_length = 10.0;
  /// Most steps per line (>= 1).
  int max_steps = 10000;
  /// Stop where the interpolated |grad p| is below this, probability per metre.
  double min_magnitude = 1e-3;
  /// Stop on entering a cell that was never observed (also in AsPrior fields).
  bool stop_at_unknown = true;
};

/// One traced line.
struct Streamline {
  /// The seed first, then one point per step.
  std::vector<Eigen::Vector3d> points;
  /// Polyline length, metres.
  double length = 0.0;
  /// Why it ended.
  StreamlineStop stop = StreamlineStop::MaxSteps;
};

/// Traces one line from `seed`, stepping along the normalised field d(x) = +-g(x) / |g(x)|:
/// RK2: x' = x + h d(x + h/2 d(x)); RK4: x' = x + h/6 (k1 + 2 k2 + 2 k3 + k4).
/// A seed outside the lattice gives a one-point line with stop LeftVolume.
/// Throws InvalidArgument for a step, length or step count out of range.
Streamline traceStreamline(const GradientField& field, const Eigen::Vector3d& seed,
                           const StreamlineOptions& options = {});
/// One line per seed.
std::vector<Streamline> traceStreamlines(const GradientField& field,
                                         const std::vector<Eigen::Vector3d>& seeds,
                                         const StreamlineOptions& options = {});

}  // namespace pvgrid
