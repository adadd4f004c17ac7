/// \file RelaxedIntegrator.cpp
/// Relaxed integration (method.md, "Relaxed mode"): the end point is N(p, sigma^2 I) with
/// sigma^2 = sigma_range(r)^2 + sigma_pose^2; cell n receives w_n * l_hit, w_n being the mass of
/// the Gaussian inside the cell (a product of erf differences per axis). Per sweep a cell keeps
/// the largest w_n of any beam, so one beam per cell gives exactly crisp mode when sigma is much
/// smaller than a cell. Misses stop free_stop_sigmas * sigma before the end point. A cell both
/// crossed and hit with weight W receives W * l_hit + (1 - W) * l_miss (W = 1: hit wins).
/// The rays are cast as in crisp mode (chunks of beams taken on demand, misses near the sensor
/// in the dense near-field bitmap): marks are ORs and weights maxima, so the grid does not depend
/// on the split.

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "CellArrayPool.h"
#include "Dda.h"
#include "NearFieldMarks.h"
#include "Parallel.h"
#include "RayMarks.h"
#include "SweepMarks.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/sweep/Cloud.h"
#include "pvgrid/sweep/SensorModel.h"

namespace pvgrid {
namespace {

/// Hit weights below this are dropped (they would change L by less than 0.001 * l_hit).
constexpr float kMinWeight = 1e-3f;
/// Most cells per axis a hit is spread over (bounds the work of a very wide Gaussian).
constexpr int kMaxSpreadCells = 64;

/// Per-axis Gaussian masses of the cells [first, first + count) around coordinate `mean`.
int axisWeights(double mean, double sigma, double resolution, double inv_resolution, double radius,
                std::int32_t& first, double* weights) {
  first = cellIndexOf(mean - radius, inv_resolution);
  const std::int32_t last = cellIndexOf(mean + radius, inv_resolution);
  const int count = std::min(kMaxSpreadCells, static_cast<int>(last - first) + 1);
  const double scale = 1.0 / (std::sqrt(2.0) * sigma);
  double lower = std::erf((first * resolution - mean) * scale);
  for (int i = 0; i < count; ++i) {
    const double upper = std::erf(((first + i + 1) * resolution - mean) * scale);
    weights[i] = 0.5 * (upper - lower);
    lower = upper;
  }
  return count;
}

/// Spreads the hit at `point` into `marks`.
void spreadHit(const Eigen::Vector3f& point, double sigma, const OccupancyOptions& options,
               double inv_resolution, detail::SweepMarks& marks) {
  const double resolution = options.resolution;
  const double radius = options.spread_sigmas * sigma;
  double w[3][kMaxSpreadCells];
  std::int32_t first[3];
  int count[3];
  for (int a = 0; a < 3; ++a) {
    count[a] = axisWeights(point[a], sigma, resolution, inv_resolution, radius, first[a], w[a]);
  }
  // The block of the previous cell is looked up again only when the cell leaves it.
  BlockKey current{0, 0, 0};
  std::uint32_t b = 0;
  bool have_block = false;
  for (int k = 0; k < count[2]; ++k) {
    for (int j = 0; j < count[1]; ++j) {
      const double wzy = w[2][k] * w[1][j];
      if (wzy < kMinWeight)
        continue;
      for (int i = 0; i < count[0]; ++i) {
        const float weight = static_cast<float>(wzy * w[0][i]);
        if (weight < kMinWeight)
          continue;
        const VoxelKey key{first[0] + i, first[1] + j, first[2] + k};
        const BlockKey block = blockKeyOf(key);
        if (!have_block || block != current) {
          b = marks.indexOf(block);
          current = block;
          have_block = true;
        }
        const int offset = cellOffsetInBlock(key);
        marks.blocks()[b].hit.set(offset);
        float& stored = marks.weights(b).weight[offset];
        stored = std::max(stored, weight);
      }
    }
  }
}

/// Casts the beams of the chunks worker `worker` takes from `queue` into `marks` (as
/// castBeamChunks): a Hit beam's misses stop free_stop_sigmas * sigma before its end point and
/// its hit is spread over the cells around it.
void castBeamsRelaxed(const Cloud& cloud, detail::ChunkQueue& queue, int worker,
                      const OccupancyOptions& options, const SensorModel& sensor,
                      double inv_resolution, detail::NearFieldMarks& near,
                      detail::LaneBuffers& lanes, detail::SweepMarks& marks, std::size_t& steps,
                      std::size_t& skipped) {
  const double pose_var = options.sigma_pose * options.sigma_pose;
  detail::castBeamChunks(cloud, queue, worker, options, inv_resolution, near, lanes, marks, steps,
                         skipped, [&](const Eigen::Vector3f& origin, const Eigen::Vector3f& point) {
                           // (With a max_range the norm was also taken for the range test; a beam's
                           // spreading costs far more than that second square root.)
                           const double range = detail::octomapNorm(point - origin);
                           const double range_sigma = sensor.rangeSigma(range);
                           const double sigma = std::sqrt(range_sigma * range_sigma + pose_var);
                           VoxelKey key;
                           if (detail::keyOfChecked(point, inv_resolution, key) && sigma > 0.0)
                             spreadHit(point, sigma, options, inv_resolution, marks);
                           return static_cast<float>(range) - options.free_stop_sigmas * sigma;
                         });
}

}  // namespace

IntegrationStats VoxelGrid::integrateRelaxed(const Cloud& cloud, int stop,
                                             const SensorModel& sensor) {
  IntegrationStats stats;
  stats.stop = stop;
  stats.beams = cloud.size();
  const int threads = threadCount(cloud.size());
  prepareMarks(threads, true);
  scratch_->near.resize(static_cast<std::size_t>(threads));
  std::vector<std::size_t> steps(threads, 0);
  std::vector<std::size_t> skipped(threads, 0);
  // Chunks of consecutive beams, taken on demand (each thread's own part first); marks are ORs
  // and weights maxima, so the result does not depend on which thread cast which beam.
  detail::ChunkQueue queue(cloud.size(), detail::kBeamChunk, threads);
  scratch_->pool.run(threads, [&](int t) {
    castBeamsRelaxed(cloud, queue, t, options_, sensor, inv_resolution_, scratch_->near[t],
                     scratch_->lanes[t], scratch_->marks[t], steps[t], skipped[t]);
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
  // Part t of the sweep's blocks is applied by thread t (one part when single-threaded).
  scratch_->pool.run(threads, [&](int t) {
    detail::CellArrayPool& pool = *pools_->pools[t];
    for (const detail::AppliedMark& applied : parts[t]) {
      const detail::MarkBlock& mark = *applied.mark;
      const float* weight = applied.weights->weight;
      BlockMask touched = mark.miss;
      touched.unite(mark.hit);
      const int hits = mark.hit.count();
      hit_cells[t] += hits;
      free_cells[t] += touched.count() - hits;
      const BlockMask& missed = mark.miss;
      blocks_[mark.grid_index].update(touched, pool, [&](int offset, float l) {
        const float w = weight[offset];
        float u = l_miss;
        if (w > 0.0f)
          u = missed.test(offset) ? w * l_hit + (1.0f - w) * l_miss : w * l_hit;
        l += u;
        if (l < l_min)
          return l_min;
        if (l > l_max)
          return l_max;
        return l;
      });
    }
  });
  for (int t = 0; t < threads; ++t) {
    stats.hit_cells += hit_cells[t];
    stats.free_cells += free_cells[t];
  }
  return stats;
}

}  // namespace pvgrid
