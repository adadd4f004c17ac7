#include "pvgrid/map/Coarsen.h"

#include <algorithm>
#include <unordered_map>

#include "pvgrid/Error.h"

namespace pvgrid {
namespace {

/// One coarse block being filled: which cells are observed and their largest log-odds so far.
struct CoarseBlock {
  BlockMask observed;
  float values[kBlockCells];
};

}  // namespace

VoxelGrid coarsenGrid(const VoxelGrid& grid, int levels) {
  if (levels < 0 || levels > 6)
    throw InvalidArgument("coarsenGrid: levels must be 0 to 6, got " + std::to_string(levels));
  OccupancyOptions options = grid.options();
  options.resolution = grid.resolution() * static_cast<double>(1 << levels);
  VoxelGrid coarse(options);

  std::unordered_map<BlockKey, CoarseBlock, VoxelKeyHash> blocks;
  grid.forEachCell([&](const VoxelKey& fine, float log_odds) {
    // Centres sit at (k + 0.5) h, so the coarse index is floor(k / 2^levels): a shift.
    const VoxelKey key{fine.x >> levels, fine.y >> levels, fine.z >> levels};
    CoarseBlock& block = blocks[blockKeyOf(key)];
    const int offset = cellOffsetInBlock(key);
    if (block.observed.test(offset)) {
      block.values[offset] = std::max(block.values[offset], log_odds);
    } else {
      block.observed.set(offset);
      block.values[offset] = log_odds;
    }
  });

  float packed[kBlockCells];
  for (const auto& [key, block] : blocks) {
    int n = 0;
    for (int offset = 0; offset < kBlockCells; ++offset) {
      if (block.observed.test(offset))
        packed[n++] = block.values[offset];
    }
    coarse.setBlock(key, block.observed, packed);
  }
  coarse.setSweepCount(grid.sweepCount());
  return coarse;
}

}  // namespace pvgrid
