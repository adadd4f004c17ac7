#pragma once
/// \file VoxelGrid.h
/// The probabilistic voxel grid: sparse 8^3-cell blocks in a hash index, unbounded extent,
/// log-odds per observed cell and "unknown" kept distinct from "observed at p = 0.5".

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "pvgrid/map/Block.h"
#include "pvgrid/map/OccupancyOptions.h"
#include "pvgrid/map/VoxelKey.h"

namespace pvgrid {

struct Cloud;
struct SensorModel;
namespace detail {
class BlockIndex;
class SweepMarks;
struct AppliedMark;
struct CellArrayPools;
struct IntegrationScratch;
}  // namespace detail

/// Occupancy state of a cell.
enum class CellState : unsigned char {
  Unknown,   ///< Never observed.
  Free,      ///< Observed, probability <= occupancy_threshold.
  Occupied,  ///< Observed, probability > occupancy_threshold.
};

/// What the grid knows about one cell.
struct CellView {
  /// True once the cell was observed.
  bool observed = false;
  /// Its log-odds L (0 when unknown).
  float log_odds = 0.0f;
};

/// An inclusive box of cell indices; empty when min > max.
struct CellBox {
  /// Smallest index per axis.
  VoxelKey min{std::numeric_limits<std::int32_t>::max(), std::numeric_limits<std::int32_t>::max(),
               std::numeric_limits<std::int32_t>::max()};
  /// Largest index per axis.
  VoxelKey max{std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::min(),
               std::numeric_limits<std::int32_t>::min()};
  /// Grows the box to hold `k`.
  void include(const VoxelKey& k) {
    min = {std::min(min.x, k.x), std::min(min.y, k.y), std::min(min.z, k.z)};
    max = {std::max(max.x, k.x), std::max(max.y, k.y), std::max(max.z, k.z)};
  }
  /// True when the box holds no cell (min > max on any axis, e.g. as default-constructed).
  bool isEmpty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  /// Number of cells inside (0 when empty).
  double volumeCells() const;
};

/// Counts of observed cells by state.
struct CellCounts {
  /// Cells above the occupancy threshold.
  std::size_t occupied = 0;
  /// Observed cells at or below it.
  std::size_t free = 0;
  /// All observed cells.
  std::size_t observed() const { return occupied + free; }
};

/// What one integrate() call did.
struct IntegrationStats {
  /// The stop the sweep belongs to.
  int stop = -1;
  /// Beams in the cloud.
  std::size_t beams = 0;
  /// Beams skipped (non-finite or outside the grid's index range).
  std::size_t skipped_beams = 0;
  /// DDA steps: free-space cells visited along all rays, with repetitions.
  std::size_t ray_steps = 0;
  /// Cells that received a hit (or, relaxed, a hit weight) in this sweep.
  std::size_t hit_cells = 0;
  /// Cells that received only a miss in this sweep.
  std::size_t free_cells = 0;
  /// Blocks touched by this sweep.
  std::size_t touched_blocks = 0;
};

/// A sparse probabilistic occupancy grid built from swept laser clouds (method.md, "Occupancy").
class VoxelGrid {
 public:
  /// An empty grid; throws InvalidArgument when `options` are out of range.
  explicit VoxelGrid(const OccupancyOptions& options = {});
  ~VoxelGrid();
  VoxelGrid(VoxelGrid&&) noexcept;
  VoxelGrid& operator=(VoxelGrid&&) noexcept;
  VoxelGrid(const VoxelGrid&) = delete;
  VoxelGrid& operator=(const VoxelGrid&) = delete;

  /// The options the grid was made with.
  const OccupancyOptions& options() const { return options_; }
  /// Cell edge length, metres.
  double resolution() const { return options_.resolution; }

  /// Integrates one sweep whose points and origins are in the map frame. Crisp mode needs no
  /// sensor model; relaxed mode uses the Hokuyo UTM-30LX defaults for sigma_range(r).
  IntegrationStats integrate(const Cloud& cloud_in_world, int stop);
  /// As above; `sensor` provides sigma_range(r) in relaxed mode.
  IntegrationStats integrate(const Cloud& cloud_in_world, int stop, const SensorModel& sensor);

  /// The cell holding point `p` (OctoMap's coordToKey arithmetic).
  VoxelKey keyOf(const Eigen::Vector3d& p) const;
  /// Centre of a cell, metres.
  Eigen::Vector3d centerOf(const VoxelKey& key) const;
  /// Observed flag and log-odds of a cell.
  CellView cell(const VoxelKey& key) const;
  /// Observed flag and log-odds of the cell holding `p`.
  CellView cell(const Eigen::Vector3d& p) const { return cell(keyOf(p)); }
  /// p = 1 / (1 + exp(-L / tau)); 0.5 (the prior) for an unknown cell.
  double probability(const VoxelKey& key) const;
  /// Probability of the cell holding `p`.
  double probability(const Eigen::Vector3d& p) const { return probability(keyOf(p)); }
  /// Unknown, Free or Occupied.
  CellState state(const VoxelKey& key) const;
  /// State of the cell holding `p`.
  CellState state(const Eigen::Vector3d& p) const { return state(keyOf(p)); }
  /// State of an observed cell with log-odds L.
  CellState stateOfLogOdds(float log_odds) const {
    return log_odds > occupied_log_odds_ ? CellState::Occupied : CellState::Free;
  }
  /// Sets a cell's log-odds (clamped) and marks it observed, e.g. when loading a map.
  void setLogOdds(const VoxelKey& key, float log_odds);
  /// Sets the cells `observed` of block `key` to `values` (one per set bit, in offset order),
  /// each clamped to the clamping bounds, and marks them observed; the block's other cells keep
  /// what they held. Creates the block. O(512) per call, the bulk path of map loading (setLogOdds
  /// per cell costs O(cells) each).
  void setBlock(const BlockKey& key, const BlockMask& observed, const float* values);
  /// Sets the number of sweeps integrated so far (restoring a saved map); throws InvalidArgument
  /// when negative.
  void setSweepCount(int count);

  /// Occupied and free cell counts.
  CellCounts counts() const;
  /// Cells never observed inside bounds().
  double unknownCountInBounds() const;
  /// The smallest box of cells holding every observed cell.
  CellBox bounds() const;
  /// Calls f(const VoxelKey&, float log_odds) for every observed cell (block by block).
  template <class F>
  void forEachCell(F&& f) const {
    for (const Block& block : blocks_) {
      block.forEachObserved([&](int offset, float l) { f(cellKeyOf(block.key(), offset), l); });
    }
  }
  /// Observed cells with probability in [p_min, p_max].
  std::vector<VoxelKey> cellsInProbabilityRange(double p_min, double p_max) const;

  /// Number of allocated blocks.
  std::size_t blockCount() const { return blocks_.size(); }
  /// All blocks, in allocation order.
  const std::vector<Block>& blocks() const { return blocks_; }
  /// The block with key `key`, or nullptr.
  const Block* findBlock(const BlockKey& key) const;
  /// Bytes held by the grid: blocks, the pools of their cell arrays and the hash index.
  std::size_t memoryBytes() const;
  /// Number of integrate() calls so far.
  int sweepCount() const { return sweep_count_; }
  /// Removes every cell.
  void clear();

 private:
  IntegrationStats integrateCrisp(const Cloud& cloud, int stop);
  IntegrationStats integrateRelaxed(const Cloud& cloud, int stop, const SensorModel& sensor);
  std::uint32_t findOrCreateBlock(const BlockKey& key);
  detail::SweepMarks& prepareMarks(int threads, bool with_weights);
  const std::vector<std::vector<detail::AppliedMark>>& gatherMarks(int threads,
                                                                   IntegrationStats& stats);
  int threadCount(std::size_t beams) const;

  OccupancyOptions options_;
  double inv_resolution_ = 20.0;
  float l_hit_ = 0.0f;
  float l_miss_ = 0.0f;
  float l_min_ = 0.0f;
  float l_max_ = 0.0f;
  float occupied_log_odds_ = 0.0f;
  int sweep_count_ = 0;
  std::vector<Block> blocks_;
  std::unique_ptr<detail::BlockIndex> index_;
  std::unique_ptr<detail::CellArrayPools> pools_;
  std::unique_ptr<detail::IntegrationScratch> scratch_;
};

}  // namespace pvgrid
