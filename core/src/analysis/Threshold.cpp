#include "pvgrid/analysis/Threshold.h"

#include <string>

#include "pvgrid/Error.h"
#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid {
namespace {

/// Appends the never-observed cells of grid.bounds() to `out`.
void addUnknownCells(const VoxelGrid& grid, std::size_t limit, ThresholdSelection& out) {
  const CellBox box = grid.bounds();
  const double unknown = grid.unknownCountInBounds();
  if (unknown > static_cast<double>(limit)) {
    throw InvalidArgument("threshold: " + std::to_string(static_cast<long long>(unknown)) +
                          " unknown cells exceed the limit of " + std::to_string(limit));
  }
  const BlockKey lo = blockKeyOf(box.min), hi = blockKeyOf(box.max);
  for (std::int32_t bz = lo.z; bz <= hi.z; ++bz)
    for (std::int32_t by = lo.y; by <= hi.y; ++by)
      for (std::int32_t bx = lo.x; bx <= hi.x; ++bx) {
        const Block* block = grid.findBlock({bx, by, bz});
        for (int offset = 0; offset < kBlockCells; ++offset) {
          if (block != nullptr && block->isObserved(offset))
            continue;
          const VoxelKey k = cellKeyOf({bx, by, bz}, offset);
          if (k.x < box.min.x || k.y < box.min.y || k.z < box.min.z || k.x > box.max.x ||
              k.y > box.max.y || k.z > box.max.z)
            continue;
          out.keys.push_back(k);
          out.centers.push_back(grid.centerOf(k));
          out.probabilities.push_back(0.5f);
          ++out.unknown_count;
        }
      }
}

}  // namespace

ThresholdSelection selectByProbability(const VoxelGrid& grid, const ThresholdOptions& options) {
  if (!(options.p_min >= 0.0 && options.p_max <= 1.0 && options.p_min <= options.p_max))
    throw InvalidArgument("threshold: need 0 <= p_min <= p_max <= 1");
  ThresholdSelection out;
  const double tau = grid.options().tau;
  grid.forEachCell([&](const VoxelKey& key, float l) {
    const double p = probabilityOf(l, tau);
    if (p < options.p_min || p > options.p_max)
      return;
    out.keys.push_back(key);
    out.centers.push_back(grid.centerOf(key));
    out.probabilities.push_back(static_cast<float>(p));
    ++out.observed_count;
  });
  if (options.include_unknown && options.p_min <= 0.5 && 0.5 <= options.p_max &&
      !grid.bounds().isEmpty())
    addUnknownCells(grid, options.max_unknown_cells, out);
  return out;
}

}  // namespace pvgrid
