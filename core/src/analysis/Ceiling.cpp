#include "pvgrid/analysis/Ceiling.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>

#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid {

std::optional<double> ceilingCut(const VoxelGrid& map, const CeilingOptions& options) {
  std::map<std::int32_t, std::size_t> layers;  // occupied cells per z index
  map.forEachCell([&](const VoxelKey& key, float log_odds) {
    if (map.stateOfLogOdds(log_odds) == CellState::Occupied)
      ++layers[key.z];
  });
  if (layers.empty())
    return std::nullopt;
  std::size_t fullest = 0;
  for (const auto& [z, count] : layers)
    fullest = std::max(fullest, count);
  const double middle = 0.5 * (double(layers.begin()->first) + double(layers.rbegin()->first));
  for (auto it = layers.rbegin(); it != layers.rend() && double(it->first) > middle; ++it) {
    if (double(it->second) >= options.min_share * double(fullest)) {
      const double centre = map.centerOf(VoxelKey{0, 0, it->first}).z();
      return centre - options.layers * map.resolution();
    }
  }
  return std::nullopt;
}

}  // namespace pvgrid
