#include "pvgrid/analysis/Gradient.h"

#include <algorithm>
#include <cstdint>
#include <thread>

#include "../map/Parallel.h"
#include "TrilinearStencil.h"
#include "pvgrid/analysis/DenseVolume.h"

namespace pvgrid {
namespace {

/// Volumes of at least this many cells are differenced on several threads.
constexpr std::size_t kParallelCells = std::size_t(1) << 18;

/// One component of grad p at cell `c`, which sits at position `i` of `n` cells along an axis
/// whose neighbours are `stride` apart. `q` holds p with unknown cells at the prior; in masked
/// mode unknown neighbours are skipped (central with both, one-sided with one, 0 with none).
template <bool kMasked>
float component(const float* q, const std::uint8_t* unknown, std::size_t c, std::size_t stride,
                int i, int n, float inv_h) {
  if (n < 2)
    return 0.0f;
  const bool has_lo = i > 0 && !(kMasked && unknown[c - stride]);
  const bool has_hi = i < n - 1 && !(kMasked && unknown[c + stride]);
  if (has_lo && has_hi)
    return (q[c + stride] - q[c - stride]) * (0.5f * inv_h);
  if (has_hi)
    return (q[c + stride] - q[c]) * inv_h;
  if (has_lo)
    return (q[c] - q[c - stride]) * inv_h;
  return 0.0f;
}

template <bool kMasked>
void fillGradient(const DenseVolume& volume, const float* q, GradientField& f) {
  const Eigen::Vector3i d = volume.lattice.dims;
  const float inv_h = static_cast<float>(1.0 / volume.lattice.spacing);
  const std::size_t sy = static_cast<std::size_t>(d.x());
  const std::size_t sz = sy * static_cast<std::size_t>(d.y());
  const std::uint8_t* unknown = volume.unknown.data();
  // Slices of z on their own threads: every cell is written once, by one thread.
  const std::size_t cells = volume.lattice.cellCount();
  const int threads =
      cells < kParallelCells
          ? 1
          : static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
  detail::runParallel(threads, [&](int t) {
    const int k_begin = static_cast<int>(std::int64_t(d.z()) * t / threads);
    const int k_end = static_cast<int>(std::int64_t(d.z()) * (t + 1) / threads);
    for (int k = k_begin; k < k_end; ++k) {
      for (int j = 0; j < d.y(); ++j) {
        std::size_t c = volume.lattice.index(0, j, k);
        for (int i = 0; i < d.x(); ++i, ++c) {
          if (kMasked && unknown[c]) {
            f.gradient[c].setZero();
            f.magnitude[c] = 0.0f;
            f.valid[c] = 0;
            continue;
          }
          const Eigen::Vector3f g(component<kMasked>(q, unknown, c, 1, i, d.x(), inv_h),
                                  component<kMasked>(q, unknown, c, sy, j, d.y(), inv_h),
                                  component<kMasked>(q, unknown, c, sz, k, d.z(), inv_h));
          f.gradient[c] = g;
          f.magnitude[c] = g.norm();
          if (kMasked)
            f.valid[c] = 1;
        }
      }
    }
  });
}

}  // namespace

float GradientField::maxMagnitude() const {
  float m = 0.0f;
  for (std::size_t n = 0; n < magnitude.size(); ++n)
    if (valid[n])
      m = std::max(m, magnitude[n]);
  return m;
}

GradientField computeGradient(const DenseVolume& volume, const GradientOptions& options) {
  GradientField f;
  f.lattice = volume.lattice;
  f.unknown_handling = options.unknown;
  f.unknown = volume.unknown;
  const std::size_t count = volume.lattice.cellCount();
  // Every cell is written by fillGradient: no fill first (Eigen vectors stay uninitialised).
  f.gradient.resize(count);
  f.magnitude.resize(count);
  if (options.unknown == UnknownHandling::Masked)
    f.valid.resize(count);
  else
    f.valid.assign(count, 1);
  // p with the prior at unknown cells (a volume built by hand may hold anything there; an
  // exported one already does, and is used as it is).
  const std::vector<float>& p = volume.probability;
  bool prior_at_unknown = true;
  for (std::size_t n = 0; n < count; ++n)
    if (volume.unknown[n] && p[n] != 0.5f) {
      prior_at_unknown = false;
      break;
    }
  std::vector<float> q;
  if (!prior_at_unknown) {
    q = p;
    for (std::size_t n = 0; n < count; ++n)
      if (volume.unknown[n])
        q[n] = 0.5f;
  }
  const float* values = prior_at_unknown ? p.data() : q.data();
  if (options.unknown == UnknownHandling::Masked)
    fillGradient<true>(volume, values, f);
  else
    fillGradient<false>(volume, values, f);
  return f;
}

GradientSample sampleGradient(const GradientField& field, const Eigen::Vector3d& p) {
  GradientSample s;
  const Lattice& l = field.lattice;
  const Eigen::Vector3d fi = l.fractionalIndex(p);
  detail::AxisStencil ax, ay, az;
  if (l.isEmpty() || !detail::denseAxis(fi.x(), l.dims.x(), ax) ||
      !detail::denseAxis(fi.y(), l.dims.y(), ay) || !detail::denseAxis(fi.z(), l.dims.z(), az))
    return s;
  s.inside = true;
  s.valid = true;
  detail::forEachCorner(ax, ay, az, [&](std::int64_t i, std::int64_t j, std::int64_t k, double w) {
    const std::size_t n = l.index(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k));
    s.gradient += w * field.gradient[n].cast<double>();
    if (!field.valid[n])
      s.valid = false;
  });
  return s;
}

}  // namespace pvgrid
