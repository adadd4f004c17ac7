/// \file CrispIntegrator.cpp
/// Crisp (OctoMap-equivalent) integration: exactly insertPointCloud with default parameters,
/// per beam origin. Phase 1 casts rays on worker threads into per-thread bit marks (miss/hit per
/// cell, each thread taking chunks of consecutive beams on demand, from its own part of the sweep
/// first); phase 2 splits the touched blocks into one part per thread by key; the thread owning
/// a part ORs the other threads' marks of each of its blocks into one copy of the block (its
/// own, or the first other thread's when it did not mark the block), and both threads apply one
/// update per touched cell, block by block (VoxelGrid::gatherMarks). The phases run on the grid's
/// kept workers (WorkerPool). Only creating new grid blocks is serial. Both phases are independent
/// of the split, so any thread count gives the same grid bit for bit.

#include <cstdlib>
#include <limits>

#include "CellArrayPool.h"
#include "Dda.h"
#include "NearFieldMarks.h"
#include "Parallel.h"
#include "RayMarks.h"
#include "SweepMarks.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid {
namespace {

/// Casts the beams of the chunks worker `worker` takes from `queue` into `marks` (as
/// castBeamChunks): a Hit beam marks its free cells and its end cell as hit.
void castBeams(const Cloud& cloud, detail::ChunkQueue& queue, int worker,
               const OccupancyOptions& options, double inv_resolution, detail::NearFieldMarks& near,
               detail::LaneBuffers& lanes, detail::SweepMarks& marks, std::size_t& steps,
               std::size_t& skipped) {
  detail::castBeamChunks(
      cloud, queue, worker, options, inv_resolution, near, lanes, marks, steps, skipped,
      [&](const Eigen::Vector3f&, const Eigen::Vector3f& point) {
        VoxelKey key;
        if (detail::keyOfChecked(point, inv_resolution, key) && !near.markHit(key))
          marks.at(blockKeyOf(key)).hit.set(cellOffsetInBlock(key));
        return std::numeric_limits<double>::infinity();
      });
}

}  // namespace

IntegrationStats VoxelGrid::integrateCrisp(const Cloud& cloud, int stop) {
  IntegrationStats stats;
  stats.stop = stop;
  stats.beams = cloud.size();
  const int threads = threadCount(cloud.size());
  prepareMarks(threads, false);
  std::vector<std::size_t> steps(threads, 0);
  std::vector<std::size_t> skipped(threads, 0);
  // Chunks of consecutive beams, taken on demand from each thread's own part of the sweep first:
  // the parts of a sweep can differ several times in ray length (near walls on one side, open
  // space on the other).
  detail::ChunkQueue queue(cloud.size(), detail::kBeamChunk, threads);
  scratch_->pool.run(threads, [&](int t) {
    castBeams(cloud, queue, t, options_, inv_resolution_, scratch_->near[t], scratch_->lanes[t],
              scratch_->marks[t], steps[t], skipped[t]);
  });
  for (int t = 0; t < threads; ++t) {
    stats.ray_steps += steps[t];
    stats.skipped_beams += skipped[t];
  }

  const detail::AppliedParts& parts = gatherMarks(threads, stats);
  std::vector<std::size_t> hit_cells(threads, 0);
  std::vector<std::size_t> free_cells(threads, 0);
  const float l_hit = l_hit_;
  const float l_miss = l_miss_;
  const float l_min = l_min_;
  const float l_max = l_max_;
  // Thread t applies its share of the sweep's blocks (forEachAppliedBlock).
  scratch_->pool.run(threads, [&](int t) {
    detail::CellArrayPool& pool = *pools_->pools[t];
    // Counted locally: hit_cells and free_cells hold all threads' counts in one cache line.
    std::size_t hit_count = 0;
    std::size_t free_count = 0;
    detail::forEachAppliedBlock(parts, t, threads, [&](detail::MarkBlock& mark) {
      BlockMask touched = mark.miss;
      touched.unite(mark.hit);
      const int hits = mark.hit.count();
      hit_count += hits;
      free_count += touched.count() - hits;
      const BlockMask& hit = mark.hit;
      blocks_[mark.grid_index].updateByClass(touched, hit, pool, [&](bool is_hit, float l) {
        // OctoMap's updateNodeLogOdds: add, then clamp.
        l += is_hit ? l_hit : l_miss;
        if (l < l_min)
          return l_min;
        if (l > l_max)
          return l_max;
        return l;
      });
    });
    hit_cells[t] = hit_count;
    free_cells[t] = free_count;
  });
  for (int t = 0; t < threads; ++t) {
    stats.hit_cells += hit_cells[t];
    stats.free_cells += free_cells[t];
  }
  return stats;
}

}  // namespace pvgrid
