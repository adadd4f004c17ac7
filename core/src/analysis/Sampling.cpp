#include "pvgrid/analysis/Sampling.h"

#include "GridSampler.h"
#include "TrilinearStencil.h"
#include "pvgrid/analysis/DenseVolume.h"

namespace pvgrid {

ProbabilitySample sampleTrilinear(const DenseVolume& volume, const Eigen::Vector3d& p,
                                  UnknownHandling unknown) {
  ProbabilitySample s;
  const Lattice& l = volume.lattice;
  const Eigen::Vector3d f = l.fractionalIndex(p);
  detail::AxisStencil ax, ay, az;
  if (l.isEmpty() || !detail::denseAxis(f.x(), l.dims.x(), ax) ||
      !detail::denseAxis(f.y(), l.dims.y(), ay) || !detail::denseAxis(f.z(), l.dims.z(), az)) {
    s.masked = unknown == UnknownHandling::Masked;
    return s;
  }
  s.inside = true;
  s.probability = 0.0;
  s.unknown_weight = 0.0;
  detail::forEachCorner(ax, ay, az, [&](std::int64_t i, std::int64_t j, std::int64_t k, double w) {
    const std::size_t n = l.index(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k));
    if (volume.unknown[n]) {
      s.probability += w * 0.5;
      s.unknown_weight += w;
    } else {
      s.probability += w * volume.probability[n];
    }
  });
  s.masked = unknown == UnknownHandling::Masked && s.unknown_weight > 0.0;
  return s;
}

ProbabilitySample sampleTrilinear(const VoxelGrid& grid, const Eigen::Vector3d& p,
                                  UnknownHandling unknown) {
  detail::GridSampler sampler(grid);
  return sampler.sample(p, unknown);
}

}  // namespace pvgrid
