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
  // The cell of block (i, j, k)..(i, j, k) + s - 1 the sample comes from; -1: none kept.
  const auto pickIn = [&](int i, int j, int k) -> long {
    if (options.pick == ArrowPick::LatticePoint) {
      const std::size_t n = l.index(i, j, k);
      return field.valid[n] && field.magnitude[n] > options.min_magnitude ? long(n) : -1;
    }
    long best = -1;
    float strongest = 0.0f;
    for (int z = k; z < std::min(k + s, l.dims.z()); ++z) {
      for (int y = j; y < std::min(j + s, l.dims.y()); ++y) {
        for (int x = i; x < std::min(i + s, l.dims.x()); ++x) {
          const std::size_t n = l.index(x, y, z);
          if (field.valid[n] && field.magnitude[n] > options.min_magnitude &&
              (best < 0 || field.magnitude[n] > strongest)) {
            best = long(n);
            strongest = field.magnitude[n];
          }
        }
      }
    }
    return best;
  };
  const long plane = long(l.dims.x()) * l.dims.y();
  for (int k = 0; k < l.dims.z(); k += s) {
    for (int j = 0; j < l.dims.y(); j += s) {
      for (int i = 0; i < l.dims.x(); i += s) {
        ++out.visited;
        const long n = pickIn(i, j, k);
        if (n < 0)
          continue;
        const int z = static_cast<int>(n / plane);
        const int y = static_cast<int>((n % plane) / l.dims.x());
        const int x = static_cast<int>(n % l.dims.x());
        out.positions.push_back(l.position(x, y, z));
        out.vectors.push_back(sign * field.gradient[std::size_t(n)].cast<double>());
        out.magnitudes.push_back(field.magnitude[std::size_t(n)]);
      }
    }
  }
  return out;
}

}  // namespace pvgrid
