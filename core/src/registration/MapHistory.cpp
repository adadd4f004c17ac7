// MapHistory: a per-step log of changed blocks; the map after step k is rebuilt from the newest
// snapshot of every block at or before k.

#include "pvgrid/registration/MapHistory.h"

#include <algorithm>
#include <cstring>
#include <unordered_set>

#include "../map/GridRestore.h"
#include "pvgrid/Error.h"

namespace pvgrid {
namespace {

bool sameContent(const Block& block, const BlockSnapshot& snapshot) {
  if (std::memcmp(block.observed().words, snapshot.observed.words, sizeof(BlockMask::words)) != 0)
    return false;
  const auto n = static_cast<std::size_t>(block.observedCount());
  if (n != snapshot.values.size())
    return false;
  float values[kBlockCells];
  block.copyValues(values);
  return std::memcmp(values, snapshot.values.data(), n * sizeof(float)) == 0;
}

BlockSnapshot snapshotOf(const Block& block) {
  BlockSnapshot s;
  s.key = block.key();
  s.observed = block.observed();
  s.values.resize(static_cast<std::size_t>(block.observedCount()));
  block.copyValues(s.values.data());
  return s;
}

}  // namespace

MapHistory::MapHistory(const OccupancyOptions& options) : options_(options) {}

std::size_t MapHistory::record(const VoxelGrid& grid) {
  Step step;
  const int index = steps();
  for (const Block& block : grid.blocks()) {
    const auto it = latest_.find(block.key());
    if (it != latest_.end() &&
        sameContent(block, steps_[it->second.first].blocks[it->second.second])) {
      continue;
    }
    latest_[block.key()] = {index, static_cast<int>(step.blocks.size())};
    step.blocks.push_back(snapshotOf(block));
  }
  const std::size_t changed = step.blocks.size();
  steps_.push_back(std::move(step));
  return changed;
}

std::size_t MapHistory::changedBlocks(int k) const {
  if (k < 0 || k >= steps())
    throw InvalidArgument("map history: no step " + std::to_string(k));
  return steps_[k].blocks.size();
}

std::size_t MapHistory::memoryBytes() const {
  std::size_t bytes = sizeof(*this) + latest_.size() * (sizeof(BlockKey) + 3 * sizeof(int));
  for (const Step& step : steps_) {
    bytes += sizeof(Step);
    for (const BlockSnapshot& s : step.blocks)
      bytes += sizeof(BlockSnapshot) + s.values.capacity() * sizeof(float);
  }
  return bytes;
}

VoxelGrid MapHistory::mapAfter(int k) const {
  if (k < -1 || k >= steps()) {
    throw InvalidArgument("map history: no map after step " + std::to_string(k) + " (have " +
                          std::to_string(steps()) + " steps)");
  }
  VoxelGrid grid(options_);
  std::unordered_set<BlockKey, VoxelKeyHash> done;
  for (int s = k; s >= 0; --s) {
    for (const BlockSnapshot& snapshot : steps_[s].blocks) {
      if (done.insert(snapshot.key).second)
        detail::restoreBlock(grid, snapshot.key, snapshot.observed, snapshot.values.data());
    }
  }
  detail::restoreSweepCount(grid, k + 1);
  return grid;
}

void MapHistory::truncateAfter(int k) {
  if (k < -1)
    throw InvalidArgument("map history: cannot truncate after step " + std::to_string(k));
  if (k + 1 < steps())
    steps_.resize(static_cast<std::size_t>(k + 1));
  rebuildLatest();
}

void MapHistory::rebuildLatest() {
  latest_.clear();
  for (int s = 0; s < steps(); ++s) {
    const auto& blocks = steps_[s].blocks;
    for (int i = 0; i < static_cast<int>(blocks.size()); ++i)
      latest_[blocks[i].key] = {s, i};
  }
}

}  // namespace pvgrid
