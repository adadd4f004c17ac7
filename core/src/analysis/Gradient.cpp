#include "pvgrid/analysis/Gradient.h"

#include <algorithm>

#include "TrilinearStencil.h"
#include "pvgrid/analysis/DenseVolume.h"

namespace pvgrid {
namespace {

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
void fillGradient(const DenseVolume& volume, const std::vector<float>& q, GradientField& f) {
  const Eigen::Vector3i d = volume.lattice.dims;
  const float inv_h = static_cast<float>(1.0 / volume.lattice.spacing);
  const std::size_t sy = static_cast<std::size_t>(d.x());
  const std::size_t sz = sy * static_cast<std::size_t>(d.y());
  const std::uint8_t* unknown = volume.unknown.data();
  for (int k = 0; k < d.z(); ++k) {
    for (int j = 0; j < d.y(); ++j) {
      std::size_t c = volume.lattice.index(0, j, k);
      for (int i = 0; i < d.x(); ++i, ++c) {
        if (kMasked && unknown[c]) {
          f.valid[c] = 0;
          continue;
        }
        const Eigen::Vector3f g(component<kMasked>(q.data(), unknown, c, 1, i, d.x(), inv_h),
                                component<kMasked>(q.data(), unknown, c, sy, j, d.y(), inv_h),
                                component<kMasked>(q.data(), unknown, c, sz, k, d.z(), inv_h));
        f.gradient[c] = g;
        f.magnitude[c] = g.norm();
      }
    }
  }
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
  f.gradient.assign(count, Eigen::Vector3f::Zero());
  f.magnitude.assign(count, 0.0f);
  f.valid.assign(count, 1);
  // p with the prior at unknown cells (a volume built by hand may hold anything there).
  std::vector<float> q(volume.probability);
  for (std::size_t n = 0; n < count; ++n)
    if (volume.unknown[n])
      q[n] = 0.5f;
  if (options.unknown == UnknownHandling::Masked)
    fillGradient<true>(volume, q, f);
  else
    fillGradient<false>(volume, q, f);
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
