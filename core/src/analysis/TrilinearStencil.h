#pragma once
/// \file TrilinearStencil.h
/// Private: the corners and weights of trilinear interpolation between cell centres, shared by
/// the dense volume, the gradient field and the grid sampler.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

namespace pvgrid::detail {

/// Fractions closer than this to a whole number are snapped to it, so that a point on a plane of
/// cell centres reads exactly that plane (no rounding weight on the neighbouring cells).
inline constexpr double kSnapFraction = 1e-9;

/// The two cells along one axis and the weight t of the upper one (lower: 1 - t).
struct AxisStencil {
  /// Lower cell index.
  std::int64_t lo = 0;
  /// Weight of cell lo + 1, in [0, 1).
  double t = 0.0;
};

/// Splits a continuous index into lower cell and fraction, snapping near-integers.
inline AxisStencil openAxis(double f) {
  AxisStencil a;
  const double lo = std::floor(f);
  double t = f - lo;
  a.lo = static_cast<std::int64_t>(lo);
  if (t < kSnapFraction) {
    t = 0.0;
  } else if (t > 1.0 - kSnapFraction) {
    t = 0.0;
    ++a.lo;
  }
  a.t = t;
  return a;
}

/// As openAxis, for a lattice of n cells: false when f is outside [-0.5, n - 0.5); between the
/// outermost centre and the lattice face the value of the outermost cell is used (clamping).
inline bool denseAxis(double f, int n, AxisStencil& a) {
  if (!(f >= -0.5 && f < n - 0.5))
    return false;
  const double clamped = std::min(std::max(f, 0.0), static_cast<double>(n - 1));
  a = openAxis(clamped);
  return true;
}

/// Calls f(ix, iy, iz, weight) for the corners of non-zero weight (1 to 8 of them).
template <class F>
void forEachCorner(const AxisStencil& x, const AxisStencil& y, const AxisStencil& z, F&& f) {
  const double wx[2] = {1.0 - x.t, x.t};
  const double wy[2] = {1.0 - y.t, y.t};
  const double wz[2] = {1.0 - z.t, z.t};
  for (int c = 0; c < 2; ++c) {
    if (wz[c] == 0.0)
      continue;
    for (int b = 0; b < 2; ++b) {
      if (wy[b] == 0.0)
        continue;
      for (int a = 0; a < 2; ++a) {
        if (wx[a] == 0.0)
          continue;
        f(x.lo + a, y.lo + b, z.lo + c, wx[a] * wy[b] * wz[c]);
      }
    }
  }
}

}  // namespace pvgrid::detail
