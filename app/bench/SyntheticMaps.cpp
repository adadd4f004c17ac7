#include "SyntheticMaps.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pvgrid::bench {
namespace {

/// A noisy terrain: one occupied cell per column of a side x side patch, at a height of smooth
/// hills plus one-cell noise (deterministic), so both top faces and steps are drawn.
std::vector<VoxelKey> terrainCells(std::size_t cells) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(cells))));
  std::vector<VoxelKey> keys;
  keys.reserve(cells);
  std::uint32_t state = 12345u;
  for (int y = 0; y < side && keys.size() < cells; ++y) {
    for (int x = 0; x < side && keys.size() < cells; ++x) {
      state = state * 1664525u + 1013904223u;
      const double hills =
          12.0 * std::sin(x * 0.013) * std::cos(y * 0.017) + 6.0 * std::sin((x + y) * 0.031);
      const int noise = (state >> 28) == 0 ? 1 : 0;  // a one-cell bump on 1 in 16 columns
      keys.push_back({x, y, static_cast<std::int32_t>(std::lround(hills)) + noise});
    }
  }
  return keys;
}

/// A maze of walls one cell thick and 2 m high on a 2.5 m grid (an indoor map), until `cells`.
std::vector<VoxelKey> wallCells(std::size_t cells) {
  std::vector<VoxelKey> keys;
  keys.reserve(cells);
  constexpr int kHeight = 40;
  constexpr int kSpacing = 50;
  constexpr int kSide = 800;
  for (int line = 0; keys.size() < cells; ++line) {
    const bool along_x = line % 2 == 0;
    const int offset = (line / 2) * kSpacing;
    for (int t = 0; t < kSide && keys.size() < cells; ++t) {
      for (int z = 0; z < kHeight && keys.size() < cells; ++z) {
        const VoxelKey key = along_x ? VoxelKey{t, offset, z} : VoxelKey{offset, t, z};
        if (!along_x && t % kSpacing == 0)
          continue;  // the crossing cell belongs to the wall along x
        keys.push_back(key);
      }
    }
  }
  return keys;
}

}  // namespace

VoxelGrid syntheticMap(SyntheticScene scene, std::size_t cells, bool random_p) {
  OccupancyOptions options;
  options.resolution = 0.05;
  VoxelGrid grid(options);
  const std::vector<VoxelKey> keys =
      scene == SyntheticScene::Walls ? wallCells(cells) : terrainCells(cells);
  // p as crisp integration gives it (1, 2, 3 or 4+ hits: 0.7, 0.845, 0.927, 0.971 at the clamp),
  // in patches like a real scan's coverage ("patches"), or independently per cell ("random",
  // the worst case of the face merging).
  const double kHitP[4] = {0.7, 0.845, 0.927, 0.971};
  std::uint32_t noise = 777u;
  for (const VoxelKey& key : keys) {
    int hits = 0;
    if (random_p) {
      noise = noise * 1664525u + 1013904223u;
      hits = static_cast<int>(noise >> 30);
    } else {
      const double coverage = 0.5 + 0.5 * std::sin(key.x * 0.05) * std::cos(key.y * 0.04);
      hits = std::min(3, static_cast<int>(coverage * 6.0));
    }
    grid.setLogOdds(key, logOddsOf(kHitP[hits]));
  }

  return grid;
}

}  // namespace pvgrid::bench
