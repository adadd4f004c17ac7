#include "pvgrid/analysis/Slice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "GridSampler.h"
#include "pvgrid/Error.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid {
namespace {

/// Min / max of the plane coordinates (along u, v, relative to the plane point) of the plane's
/// intersection with `box`; false when the plane misses it.
bool planeExtent(const Aabb& box, const SlicePlane& plane, const PlaneBasis& b, Eigen::Vector2d& lo,
                 Eigen::Vector2d& hi) {
  lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  bool any = false;
  auto add = [&](const Eigen::Vector3d& x) {
    const Eigen::Vector3d r = x - plane.point;
    const Eigen::Vector2d q(r.dot(b.u), r.dot(b.v));
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
    any = true;
  };
  auto corner = [&](int c) {
    return Eigen::Vector3d((c & 1) ? box.max.x() : box.min.x(), (c & 2) ? box.max.y() : box.min.y(),
                           (c & 4) ? box.max.z() : box.min.z());
  };
  for (int a = 0; a < 8; ++a) {
    for (int axis = 0; axis < 3; ++axis) {
      const int c = a | (1 << axis);
      if (c == a)
        continue;  // each edge once: from the corner with the bit clear
      const Eigen::Vector3d p = corner(a), q = corner(c);
      const double dp = b.n.dot(p - plane.point), dq = b.n.dot(q - plane.point);
      if (dp == 0.0)
        add(p);
      if (dq == 0.0)
        add(q);
      if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0))
        add(p + (dp / (dp - dq)) * (q - p));
    }
  }
  return any;
}

int pixelsFor(double length, double pixel) {
  const double n = std::ceil(length / pixel - 1e-9);
  return static_cast<int>(std::max(1.0, std::min(n, 1e9)));
}

}  // namespace

PlaneBasis planeBasis(const Eigen::Vector3d& normal) {
  const double len = normal.norm();
  if (!std::isfinite(len) || len == 0.0)
    throw InvalidArgument("slice: the plane normal must be finite and non-zero");
  PlaneBasis b;
  b.n = normal / len;
  const Eigen::Vector3d a = b.n.cwiseAbs();
  Eigen::Vector3d ru, rv;
  if (a.z() >= a.x() && a.z() >= a.y()) {
    ru = Eigen::Vector3d::UnitX();
    rv = Eigen::Vector3d::UnitY();
  } else if (a.x() >= a.y()) {
    ru = Eigen::Vector3d::UnitY();
    rv = Eigen::Vector3d::UnitZ();
  } else {
    ru = Eigen::Vector3d::UnitX();
    rv = Eigen::Vector3d::UnitZ();
  }
  b.u = (ru - ru.dot(b.n) * b.n).normalized();
  b.v = b.n.cross(b.u);
  if (b.v.dot(rv) < 0.0)
    b.v = -b.v;
  return b;
}

SlicePixel SliceImage::pixel(int i, int j) const {
  SlicePixel p;
  p.i = i;
  p.j = j;
  if (i < 0 || j < 0 || i >= width || j >= height)
    return p;
  const std::size_t n = static_cast<std::size_t>(i) + static_cast<std::size_t>(width) * j;
  p.inside = true;
  p.probability = probability[n];
  p.unknown = unknown[n] != 0;
  return p;
}

SlicePixel SliceImage::pixelAt(const Eigen::Vector3d& world) const {
  if (isEmpty())
    return {};
  const Eigen::Vector3d r = world - origin;
  const double fi = r.dot(basis.u) / pixel_size, fj = r.dot(basis.v) / pixel_size;
  if (!(std::abs(fi) < 1e9 && std::abs(fj) < 1e9))
    return {};
  return pixel(static_cast<int>(std::floor(fi + 0.5)), static_cast<int>(std::floor(fj + 0.5)));
}

SliceImage sliceGrid(const VoxelGrid& grid, const SlicePlane& plane, const SliceOptions& options) {
  if (!(options.pixel_size >= 0.0) || !(options.half_size >= 0.0) || !plane.point.allFinite())
    throw InvalidArgument("slice: pixel_size and half_size must be >= 0, the point finite");
  SliceImage image;
  image.basis = planeBasis(plane.normal);
  image.pixel_size = options.pixel_size > 0.0 ? options.pixel_size : grid.resolution();
  const double s = image.pixel_size;
  const PlaneBasis& b = image.basis;

  Eigen::Vector2d lo, hi;
  if (options.half_size > 0.0) {
    image.width = image.height = pixelsFor(2.0 * options.half_size, s);
    lo = Eigen::Vector2d::Constant(-0.5 * s * image.width);
  } else {
    const Aabb box = metricBoundsOf(grid.bounds(), grid.resolution());
    if (box.isEmpty() || !planeExtent(box, plane, b, lo, hi))
      return image;
    image.width = pixelsFor(hi.x() - lo.x(), s);
    image.height = pixelsFor(hi.y() - lo.y(), s);
  }
  const double pixels = double(image.width) * double(image.height);
  if (pixels > static_cast<double>(options.max_pixels)) {
    throw InvalidArgument("slice of " + std::to_string(image.width) + " x " +
                          std::to_string(image.height) + " pixels exceeds the limit of " +
                          std::to_string(options.max_pixels) + " pixels");
  }
  image.origin = plane.point + (lo.x() + 0.5 * s) * b.u + (lo.y() + 0.5 * s) * b.v;
  const std::size_t count = static_cast<std::size_t>(pixels);
  image.probability.assign(count, 0.5f);
  image.unknown.assign(count, 1);

  detail::GridSampler sampler(grid);
  const bool masked = options.unknown == UnknownHandling::Masked;
  std::size_t n = 0;
  for (int j = 0; j < image.height; ++j) {
    for (int i = 0; i < image.width; ++i, ++n) {
      const ProbabilitySample p = sampler.sample(image.pixelPosition(i, j), options.unknown);
      image.probability[n] = static_cast<float>(p.probability);
      image.unknown[n] = (masked ? p.masked : p.unknown_weight >= 0.5) ? 1 : 0;
    }
  }
  return image;
}

}  // namespace pvgrid
