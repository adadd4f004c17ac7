#include "pvgrid/analysis/Metrics.h"

#include <cmath>
#include <limits>
#include <unordered_set>

#include "pvgrid/Error.h"
#include "pvgrid/Units.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/analysis/SurfaceVoxels.h"
#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid {
namespace {

using KeySet = std::unordered_set<VoxelKey, VoxelKeyHash>;

/// True when a key of `set` lies within Chebyshev distance `r` of `k`.
bool near(const KeySet& set, const VoxelKey& k, int r) {
  for (int dz = -r; dz <= r; ++dz)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (set.count({k.x + dx, k.y + dy, k.z + dz}))
          return true;
  return false;
}

double ratio(std::size_t a, std::size_t b) {
  return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b);
}

}  // namespace

AccuracyMetrics compareCellSets(const std::vector<VoxelKey>& occupied,
                                const std::vector<VoxelKey>& truth, int tolerance_cells) {
  if (tolerance_cells < 0 || tolerance_cells > 8)
    throw InvalidArgument("accuracy: tolerance_cells must be 0 to 8");
  const KeySet o(occupied.begin(), occupied.end());
  const KeySet g(truth.begin(), truth.end());
  AccuracyMetrics m;
  m.occupied_cells = o.size();
  m.truth_cells = g.size();
  for (const VoxelKey& k : o) {
    if (near(g, k, tolerance_cells))
      ++m.occupied_near_truth;
    if (g.count(k))
      ++m.intersection;
  }
  for (const VoxelKey& k : g)
    if (near(o, k, tolerance_cells))
      ++m.truth_near_occupied;
  m.union_cells = m.occupied_cells + m.truth_cells - m.intersection;
  m.precision = ratio(m.occupied_near_truth, m.occupied_cells);
  m.recall = ratio(m.truth_near_occupied, m.truth_cells);
  m.f1 =
      m.precision + m.recall > 0.0 ? 2.0 * m.precision * m.recall / (m.precision + m.recall) : 0.0;
  m.iou = ratio(m.intersection, m.union_cells);
  return m;
}

AccuracyMetrics evaluateAccuracy(const VoxelGrid& grid, const Scene& scene,
                                 const AccuracyOptions& options) {
  if (options.region_padding_cells < 0)
    throw InvalidArgument("accuracy: region_padding_cells must be >= 0");
  const double threshold = options.occupied_threshold < 0.0 ? grid.options().occupancy_threshold
                                                            : options.occupied_threshold;
  if (!(threshold < 1.0))
    throw InvalidArgument("accuracy: occupied_threshold must be below 1");
  std::vector<VoxelKey> o;
  const double tau = grid.options().tau;
  grid.forEachCell([&](const VoxelKey& k, float l) {
    if (probabilityOf(l, tau) > threshold)
      o.push_back(k);
  });

  SurfaceVoxelOptions sv;
  sv.sample_fraction = options.sample_fraction;
  if (options.region == TruthRegion::ObservedBounds) {
    Aabb box = metricBoundsOf(grid.bounds(), grid.resolution());
    const Eigen::Vector3d pad =
        Eigen::Vector3d::Constant(options.region_padding_cells * grid.resolution());
    if (!box.isEmpty()) {
      box.min -= pad;
      box.max += pad;
    }
    sv.region = box;
  } else if (options.region == TruthRegion::Custom) {
    sv.region = options.custom_region;
  }
  const std::vector<VoxelKey> g = voxelizeSceneSurfaces(scene, grid.resolution(), sv);
  return compareCellSets(o, g, options.tolerance_cells);
}

CompressionMetrics compression(std::size_t raw_points, std::size_t occupied_cells,
                               std::size_t raw_bytes, std::size_t map_bytes) {
  CompressionMetrics c;
  c.raw_points = raw_points;
  c.occupied_cells = occupied_cells;
  c.raw_bytes = raw_bytes;
  c.map_bytes = map_bytes;
  if (raw_points == 0)
    c.log10_ratio = 0.0;
  else if (occupied_cells == 0)
    c.log10_ratio = std::numeric_limits<double>::infinity();
  else
    c.log10_ratio = std::log10(static_cast<double>(raw_points) / occupied_cells);
  return c;
}

CompressionMetrics compressionOf(std::size_t raw_points, const VoxelGrid& grid) {
  return compression(raw_points, grid.counts().occupied, raw_points * kRawPointBytes,
                     grid.memoryBytes());
}

PoseError poseError(const Pose& estimate, const Pose& truth) {
  PoseError e;
  e.translation_m = estimate.translationDistance(truth);
  e.rotation_deg = radToDeg(estimate.rotationDistance(truth));
  return e;
}

}  // namespace pvgrid
