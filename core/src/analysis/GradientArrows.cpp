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
  for (int k = 0; k < l.dims.z(); k += s) {
    for (int j = 0; j < l.dims.y(); j += s) {
      for (int i = 0; i < l.dims.x(); i += s) {
        ++out.visited;
        const std::size_t n = l.index(i, j, k);
        if (!field.valid[n] || !(field.magnitude[n] > options.min_magnitude))
          continue;
        out.positions.push_back(l.position(i, j, k));
        out.vectors.push_back(sign * field.gradient[n].cast<double>());
        out.magnitudes.push_back(field.magnitude[n]);
      }
    }
  }
  return out;
}

}  // namespace pvgrid
