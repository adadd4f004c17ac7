#include "pvgrid/map/VoxelGrid.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>

#include "BlockIndex.h"
#include "CellArrayPool.h"
#include "NearFieldMarks.h"
#include "SweepMarks.h"
#include "pvgrid/Error.h"
#include "pvgrid/sweep/Cloud.h"
#include "pvgrid/sweep/SensorModel.h"

namespace pvgrid {

detail::IntegrationScratch::IntegrationScratch() = default;
detail::IntegrationScratch::~IntegrationScratch() = default;

double CellBox::volumeCells() const {
  if (isEmpty())
    return 0.0;
  return (double(max.x) - min.x + 1) * (double(max.y) - min.y + 1) * (double(max.z) - min.z + 1);
}

VoxelGrid::VoxelGrid(const OccupancyOptions& options)
    : options_(options),
      index_(std::make_unique<detail::BlockIndex>()),
      pools_(std::make_unique<detail::CellArrayPools>()),
      scratch_(std::make_unique<detail::IntegrationScratch>()) {
  options_.validate();
  inv_resolution_ = 1.0 / options_.resolution;
  l_hit_ = logOddsOf(options_.prob_hit);
  l_miss_ = logOddsOf(options_.prob_miss);
  l_min_ = logOddsOf(options_.clamp_min);
  l_max_ = logOddsOf(options_.clamp_max);
  occupied_log_odds_ = static_cast<float>(
      options_.tau * std::log(options_.occupancy_threshold / (1.0 - options_.occupancy_threshold)));
}

VoxelGrid::~VoxelGrid() = default;
VoxelGrid::VoxelGrid(VoxelGrid&&) noexcept = default;
VoxelGrid& VoxelGrid::operator=(VoxelGrid&&) noexcept = default;

IntegrationStats VoxelGrid::integrate(const Cloud& cloud_in_world, int stop) {
  if (options_.mode == OccupancyMode::Relaxed) {
    return integrateRelaxed(cloud_in_world, stop, SensorModel::hokuyoUtm30lx());
  }
  return integrateCrisp(cloud_in_world, stop);
}

IntegrationStats VoxelGrid::integrate(const Cloud& cloud_in_world, int stop,
                                      const SensorModel& sensor) {
  if (options_.mode == OccupancyMode::Relaxed) {
    return integrateRelaxed(cloud_in_world, stop, sensor);
  }
  return integrateCrisp(cloud_in_world, stop);
}

int VoxelGrid::threadCount(std::size_t beams) const {
  int threads = options_.threads;
  if (threads <= 0)
    threads = std::max(1u, std::thread::hardware_concurrency());
  // Below a few thousand beams a thread costs more than it saves.
  const std::size_t useful = beams / 2048 + 1;
  return static_cast<int>(std::min<std::size_t>(threads, useful));
}

std::uint32_t VoxelGrid::findOrCreateBlock(const BlockKey& key) {
  bool inserted = false;
  const std::uint32_t i =
      index_->findOrInsert(key, static_cast<std::uint32_t>(blocks_.size()), inserted);
  if (inserted)
    blocks_.emplace_back(key);
  return i;
}

detail::SweepMarks& VoxelGrid::prepareMarks(int threads, bool with_weights) {
  scratch_->marks.resize(static_cast<std::size_t>(threads));
  scratch_->lanes.resize(static_cast<std::size_t>(threads));
  if (!with_weights)
    scratch_->near.resize(static_cast<std::size_t>(threads));
  for (detail::SweepMarks& m : scratch_->marks)
    m.reset(with_weights);
  return scratch_->marks[0];
}

const detail::AppliedParts& VoxelGrid::gatherMarks(int threads, IntegrationStats& stats) {
  detail::IntegrationScratch& s = *scratch_;
  for (int t = 0; t < threads; ++t)
    pools_->pool(static_cast<std::size_t>(t));  // every apply thread finds its pool
  s.parts.resize(static_cast<std::size_t>(threads));
  for (std::vector<detail::AppliedMark>& part : s.parts)
    part.clear();
  const auto appliedMark = [&s](int t, std::uint32_t i) {
    detail::SweepMarks& marks = s.marks[t];
    return detail::AppliedMark{&marks.blocks()[i],
                               marks.withWeights() ? &marks.weights(i) : nullptr};
  };
  if (threads == 1) {
    const std::uint32_t count = static_cast<std::uint32_t>(s.marks[0].blocks().size());
    s.parts[0].reserve(count);
    for (std::uint32_t i = 0; i < count; ++i)
      s.parts[0].push_back(appliedMark(0, i));
  } else {
    // Split each thread's touched blocks into one part per thread (by key). Thread p then ORs
    // the other threads' marks of part p into its own marks of the same blocks, and keeps the
    // blocks it did not mark itself where they are; so each block of the sweep is held once, by
    // one thread's marks, with every thread's marks in it. Thread p writes only its own blocks
    // of part p and reads only the other threads' blocks of part p. Then it looks its part's
    // blocks up in the grid (reads only); only creating the missing blocks is serial.
    s.buckets.resize(static_cast<std::size_t>(threads) * threads);
    s.pool.run(threads, [&](int t) {
      std::vector<detail::MarkBlock>& own = s.marks[t].blocks();
      for (int p = 0; p < threads; ++p)
        s.buckets[t * threads + p].clear();
      for (std::uint32_t i = 0; i < own.size(); ++i)
        s.buckets[t * threads + detail::partOf(own[i].key, threads)].push_back(i);
    });
    s.pool.run(threads, [&](int p) {
      detail::SweepMarks& own = s.marks[p];
      std::vector<detail::AppliedMark>& part = s.parts[p];  // keeps its capacity between sweeps
      for (std::uint32_t i : s.buckets[p * threads + p])
        part.push_back(appliedMark(p, i));
      for (int t = 0; t < threads; ++t) {
        if (t == p)
          continue;
        for (std::uint32_t j : s.buckets[t * threads + p]) {
          const BlockKey& key = s.marks[t].blocks()[j].key;
          const std::uint32_t i = own.find(key);
          if (i != detail::BlockIndex::kNone) {
            own.uniteBlock(i, s.marks[t], j);
            continue;
          }
          // Not marked by p: held by the first thread that marked it (three or more threads).
          bool united = false;
          for (int h = 0; h < t && !united; ++h) {
            const std::uint32_t k = h == p ? detail::BlockIndex::kNone : s.marks[h].find(key);
            if (k != detail::BlockIndex::kNone) {
              s.marks[h].uniteBlock(k, s.marks[t], j);
              united = true;
            }
          }
          if (!united)
            part.push_back(appliedMark(t, j));
        }
      }
      for (detail::AppliedMark& applied : part)
        applied.mark->grid_index = index_->find(applied.mark->key);
    });
  }
  stats.touched_blocks = 0;
  for (std::vector<detail::AppliedMark>& part : s.parts) {
    for (detail::AppliedMark& applied : part) {
      detail::MarkBlock& mark = *applied.mark;
      if (threads == 1 || mark.grid_index == detail::BlockIndex::kNone)
        mark.grid_index = findOrCreateBlock(mark.key);
    }
    stats.touched_blocks += part.size();
  }
  ++sweep_count_;
  return s.parts;
}

VoxelKey VoxelGrid::keyOf(const Eigen::Vector3d& p) const {
  return {cellIndexOf(p.x(), inv_resolution_), cellIndexOf(p.y(), inv_resolution_),
          cellIndexOf(p.z(), inv_resolution_)};
}

Eigen::Vector3d VoxelGrid::centerOf(const VoxelKey& key) const {
  const double r = options_.resolution;
  return {cellCenterOf(key.x, r), cellCenterOf(key.y, r), cellCenterOf(key.z, r)};
}

const Block* VoxelGrid::findBlock(const BlockKey& key) const {
  const std::uint32_t i = index_->find(key);
  return i == detail::BlockIndex::kNone ? nullptr : &blocks_[i];
}

CellView VoxelGrid::cell(const VoxelKey& key) const {
  const Block* block = findBlock(blockKeyOf(key));
  const int offset = cellOffsetInBlock(key);
  if (block == nullptr || !block->isObserved(offset))
    return {};
  return {true, block->logOdds(offset)};
}

double VoxelGrid::probability(const VoxelKey& key) const {
  const CellView c = cell(key);
  return c.observed ? probabilityOf(c.log_odds, options_.tau) : 0.5;
}

CellState VoxelGrid::state(const VoxelKey& key) const {
  const CellView c = cell(key);
  return c.observed ? stateOfLogOdds(c.log_odds) : CellState::Unknown;
}

void VoxelGrid::setLogOdds(const VoxelKey& key, float log_odds) {
  const float value = std::min(l_max_, std::max(l_min_, log_odds));
  Block& block = blocks_[findOrCreateBlock(blockKeyOf(key))];
  BlockMask one;
  one.set(cellOffsetInBlock(key));
  block.update(one, pools_->pool(0), [value](int, float) { return value; });
}

void VoxelGrid::setBlock(const BlockKey& key, const BlockMask& observed, const float* values) {
  if (observed.none())
    return;
  float dense[kBlockCells];
  int rank = 0;
  for (int w = 0; w < kMaskWords; ++w) {
    for (std::uint64_t bits = observed.words[w]; bits != 0; bits &= bits - 1) {
      dense[w * 64 + __builtin_ctzll(bits)] = std::min(l_max_, std::max(l_min_, values[rank++]));
    }
  }
  Block& block = blocks_[findOrCreateBlock(key)];
  block.update(observed, pools_->pool(0), [&dense](int offset, float) { return dense[offset]; });
}

void VoxelGrid::setSweepCount(int count) {
  if (count < 0)
    throw InvalidArgument("sweep count must not be negative, got " + std::to_string(count));
  sweep_count_ = count;
}

CellCounts VoxelGrid::counts() const {
  CellCounts c;
  const float limit = occupied_log_odds_;
  for (const Block& block : blocks_) {
    std::size_t occupied = 0;
    for (int i = 0; i < block.observedCount(); ++i)
      occupied += block.valueAtRank(i) > limit ? 1 : 0;
    c.occupied += occupied;
    c.free += static_cast<std::size_t>(block.observedCount()) - occupied;
  }
  return c;
}

CellBox VoxelGrid::bounds() const {
  CellBox box;
  for (const Block& block : blocks_) {
    block.forEachObserved([&](int offset, float) { box.include(cellKeyOf(block.key(), offset)); });
  }
  return box;
}

double VoxelGrid::unknownCountInBounds() const {
  return bounds().volumeCells() - static_cast<double>(counts().observed());
}

std::vector<VoxelKey> VoxelGrid::cellsInProbabilityRange(double p_min, double p_max) const {
  std::vector<VoxelKey> keys;
  forEachCell([&](const VoxelKey& key, float l) {
    const double p = probabilityOf(l, options_.tau);
    if (p >= p_min && p <= p_max)
      keys.push_back(key);
  });
  return keys;
}

std::size_t VoxelGrid::memoryBytes() const {
  return sizeof(VoxelGrid) + index_->memoryBytes() + blocks_.capacity() * sizeof(Block) +
         pools_->memoryBytes();
}

void VoxelGrid::clear() {
  blocks_.clear();
  index_ = std::make_unique<detail::BlockIndex>();
  pools_ = std::make_unique<detail::CellArrayPools>();
  sweep_count_ = 0;
}

}  // namespace pvgrid
