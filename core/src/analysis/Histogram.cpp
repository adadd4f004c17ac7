#include "pvgrid/analysis/Histogram.h"

#include <algorithm>
#include <sstream>
#include <string>

#include "pvgrid/Error.h"
#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid {

ProbabilityHistogram probabilityHistogram(const VoxelGrid& grid, const HistogramOptions& options) {
  if (options.bins < 1 || options.bins > 100000)
    throw InvalidArgument("histogram: bins = " + std::to_string(options.bins) +
                          " is out of range (1 to 100000)");
  ProbabilityHistogram h;
  h.counts.assign(static_cast<std::size_t>(options.bins), 0);
  const double tau = grid.options().tau;
  const int last = options.bins - 1;
  grid.forEachCell([&](const VoxelKey&, float l) {
    const double p = probabilityOf(l, tau);
    const int b = std::min(last, std::max(0, static_cast<int>(p * options.bins)));
    ++h.counts[static_cast<std::size_t>(b)];
    ++h.observed;
    h.min_p = std::min(h.min_p, p);
    h.max_p = std::max(h.max_p, p);
  });
  h.unknown_in_bounds = grid.unknownCountInBounds();
  return h;
}

std::string observedRangeText(const ProbabilityHistogram& histogram) {
  if (histogram.observed == 0)
    return "none (no observed cell)";
  std::ostringstream text;
  text << "[" << histogram.min_p << ", " << histogram.max_p << "]";
  return text.str();
}

}  // namespace pvgrid
