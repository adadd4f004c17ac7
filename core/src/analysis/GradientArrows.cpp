#include "pvgrid/analysis/GradientArrows.h"

#include <algorithm>
#include <cmath>

#include "pvgrid/Error.h"

namespace pvgrid {

ArrowSamples sampleArrows(const GradientField& field, const ArrowOptions& options) {
  if (options.stride < 1 || !(options.target_spacing >= 0.0) || !(options.min_magnitude >= 0.0))
    throw InvalidArgument("arrows: stride must be >= 1, target_spacing and min_magnitude >= 0");
  ArrowSamples out;
  const Lattice& l = field.lattice;
  out.stride = options.stride;
  if (options.target_spacing > 0.0) {
    const double s = std::round(options.target_spacing / l.spacing);
    out.stride = static_cast<int>(std::min(std::max(s, 1.0), 1e9));
  }
  const double sign = options.direction == FieldDirection::Descent ? -1.0 : 1.0;
  const int s = out.stride;
  out.spacing = s * l.spacing;
  // The cell of block (i, j, k)..(i, j, k) + s - 1 the sample comes from; x = -1: none kept.
  const auto keep = [&](int x, int y, int z) {
    const std::size_t n = l.index(x, y, z);
    return field.valid[n] != 0 && field.magnitude[n] > options.min_magnitude;
  };
  const auto pickIn = [&](int i, int j, int k) -> Eigen::Vector3i {
    const Eigen::Vector3i none(-1, -1, -1);
    if (options.pick == ArrowPick::LatticePoint)
      return keep(i, j, k) ? Eigen::Vector3i(i, j, k) : none;
    Eigen::Vector3i best = none;
    float strongest = 0.0f;
    for (int z = k; z < std::min(k + s, l.dims.z()); ++z) {
      for (int y = j; y < std::min(j + s, l.dims.y()); ++y) {
        for (int x = i; x < std::min(i + s, l.dims.x()); ++x) {
          const float m = field.magnitude[l.index(x, y, z)];
          if (keep(x, y, z) && (best.x() < 0 || m > strongest)) {
            best = Eigen::Vector3i(x, y, z);
            strongest = m;
          }
        }
      }
    }
    return best;
  };
  for (int k = 0; k < l.dims.z(); k += s) {
    for (int j = 0; j < l.dims.y(); j += s) {
      for (int i = 0; i < l.dims.x(); i += s) {
        ++out.visited;
        const Eigen::Vector3i c = pickIn(i, j, k);
        if (c.x() < 0)
          continue;
        const std::size_t n = l.index(c.x(), c.y(), c.z());
        out.positions.push_back(l.position(c.x(), c.y(), c.z()));
        out.vectors.push_back(sign * field.gradient[n].cast<double>());
        out.magnitudes.push_back(field.magnitude[n]);
      }
    }
  }
  return out;
}

}  // namespace pvgrid
