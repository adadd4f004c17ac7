#pragma once
/// \file SweepMarks.h
/// Per-sweep, per-thread scratch of the integrators: for each touched block, the cells a ray
/// crossed (miss) and the cells holding an end point (hit). Marking is a bit OR, so the union
/// over threads does not depend on how beams were split: N threads give 1 thread's result bit
/// for bit. Private to the map code.

#include <cstdint>
#include <vector>

#include "BlockIndex.h"
#include "LaneRays.h"
#include "WorkerPool.h"
#include "pvgrid/map/Block.h"

namespace pvgrid::detail {

/// The marks of one block in one sweep.
struct MarkBlock {
  /// Block index.
  BlockKey key;
  /// Index of the grid block, filled when the sweep is applied.
  std::uint32_t grid_index = 0;
  /// Cells crossed by a ray (free-space candidates).
  BlockMask miss;
  /// Cells holding an end point.
  BlockMask hit;
};

/// Relaxed mode's extra per-cell data: the largest hit weight w_n of any beam in this sweep.
struct WeightBlock {
  /// w_n per cell offset (0 where no hit was spread).
  float weight[kBlockCells] = {};
};

/// The marks of one thread in one sweep (after VoxelGrid::gatherMarks, with the other threads'
/// marks of the blocks it holds for the apply phase ORed in).
class SweepMarks {
 public:
  /// The marks of block `key`, created empty when absent.
  MarkBlock& at(const BlockKey& key) { return blocks_[indexOf(key)]; }
  /// Index of block `key` in blocks(), created empty when absent.
  std::uint32_t indexOf(const BlockKey& key) {
    bool inserted = false;
    const std::uint32_t i =
        index_.findOrInsert(key, static_cast<std::uint32_t>(blocks_.size()), inserted);
    if (inserted) {
      blocks_.emplace_back();
      blocks_.back().key = key;
      if (with_weights_)
        weights_.emplace_back();
    }
    return i;
  }
  /// The relaxed weights of block number `i` (only when made with weights).
  WeightBlock& weights(std::uint32_t i) { return weights_[i]; }
  /// All touched blocks.
  std::vector<MarkBlock>& blocks() { return blocks_; }
  /// Empties the marks for the next sweep; `with_weights` keeps relaxed weights per block.
  void reset(bool with_weights) {
    index_.clear();
    blocks_.clear();
    weights_.clear();
    with_weights_ = with_weights;
  }
  /// Index of block `key` in blocks(), or BlockIndex::kNone when absent.
  std::uint32_t find(const BlockKey& key) const { return index_.find(key); }
  /// ORs block number `j` of `other` (and its larger weights) into block number `i` of these.
  void uniteBlock(std::uint32_t i, const SweepMarks& other, std::uint32_t j) {
    const MarkBlock& src = other.blocks_[j];
    MarkBlock& dst = blocks_[i];
    dst.miss.unite(src.miss);
    dst.hit.unite(src.hit);
    if (with_weights_) {
      float* w = weights_[i].weight;
      const float* v = other.weights_[j].weight;
      for (int c = 0; c < kBlockCells; ++c)
        w[c] = v[c] > w[c] ? v[c] : w[c];
    }
  }
  /// True when made with relaxed weights.
  bool withWeights() const { return with_weights_; }

 private:
  BlockIndex index_;
  std::vector<MarkBlock> blocks_;
  std::vector<WeightBlock> weights_;
  bool with_weights_ = false;
};

class NearFieldMarks;

/// The part (0 .. parts-1) block `key` belongs to when a sweep's marks are split between threads.
inline int partOf(const BlockKey& key, int parts) {
  return static_cast<int>((VoxelKeyHash()(key) >> 16) % static_cast<std::size_t>(parts));
}

/// One block's marks of a whole sweep, as the apply phase takes them: the block, held by the
/// SweepMarks of one of the threads, with its relaxed weights (nullptr in crisp mode).
struct AppliedMark {
  MarkBlock* mark = nullptr;
  const WeightBlock* weights = nullptr;
};

/// The marks of a sweep in one part per thread (partOf): each block once, with every thread's
/// marks of it ORed in.
using AppliedParts = std::vector<std::vector<AppliedMark>>;

/// Calls f(mark) for each block of `parts` that thread t of `threads` applies to the grid: runs
/// of 64 consecutive grid blocks (by grid_index) per thread, so that two threads seldom write
/// neighbouring Block objects (cache lines shared between cores; splitting by key hash put
/// neighbours on different threads and the apply phase scaled 1.3x on two cores). A block is
/// applied by the same thread from sweep to sweep.
template <class F>
void forEachAppliedBlock(const AppliedParts& parts, int t, int threads, F&& f) {
  for (const std::vector<AppliedMark>& part : parts) {
    for (const AppliedMark& applied : part) {
      MarkBlock& mark = *applied.mark;
      if (threads == 1 || static_cast<int>((mark.grid_index >> 6) % unsigned(threads)) == t)
        f(mark);
    }
  }
}

/// Scratch kept by a VoxelGrid between sweeps (so buffers are reused).
struct IntegrationScratch {
  IntegrationScratch();
  ~IntegrationScratch();
  /// One SweepMarks per worker thread.
  std::vector<SweepMarks> marks;
  /// buckets[s * threads + p]: indices of thread s's blocks that belong to part p.
  std::vector<std::vector<std::uint32_t>> buckets;
  /// The parts the apply phase works on (VoxelGrid::gatherMarks).
  AppliedParts parts;
  /// One near-field bitmap per worker thread (crisp mode).
  std::vector<NearFieldMarks> near;
  /// The lanes' ray buffers of each worker thread.
  std::vector<LaneBuffers> lanes;
  /// The threads that run the parallel phases (kept from sweep to sweep).
  WorkerPool pool;
};

}  // namespace pvgrid::detail
