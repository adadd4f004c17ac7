#pragma once
/// \file Metrics.h
/// The evaluation of method.md: accuracy of the occupied cells against a ground-truth scene
/// (precision, recall, F1, IoU), compression against the raw points, and pose error.

#include <cstddef>
#include <vector>

#include "pvgrid/map/VoxelKey.h"
#include "pvgrid/pose/Pose.h"
#include "pvgrid/sim/Scene.h"

namespace pvgrid {

class VoxelGrid;

/// Which part of the true surfaces enters G.
enum class TruthRegion : unsigned char {
  ObservedBounds,  ///< Only surface cells whose centre lies in the map's observed bounds
                   ///< (grid.bounds(), padded): unseen parts of the scene outside what the map
                   ///< covers do not count against recall. The default.
  Everything,      ///< All surfaces of the scene.
  Custom,          ///< Only surface cells whose centre lies in AccuracyOptions::custom_region.
};

/// Options of evaluateAccuracy.
struct AccuracyOptions {
  /// O = cells with p above this; negative = the grid's occupancy_threshold.
  double occupied_threshold = -1.0;
  /// Which surfaces make G.
  TruthRegion region = TruthRegion::ObservedBounds;
  /// ObservedBounds: cells added on every side of grid.bounds(), so surfaces on its faces count.
  int region_padding_cells = 1;
  /// The box used with TruthRegion::Custom.
  Aabb custom_region;
  /// Face sampling step as a share of the resolution (see SurfaceVoxelOptions).
  double sample_fraction = 0.25;
  /// "Within one cell": Chebyshev distance in cells (1 = the 26-neighbourhood).
  int tolerance_cells = 1;
};

/// Accuracy of a set of occupied cells O against true surface cells G.
struct AccuracyMetrics {
  /// |O|.
  std::size_t occupied_cells = 0;
  /// |G|.
  std::size_t truth_cells = 0;
  /// Cells of O within tolerance of G.
  std::size_t occupied_near_truth = 0;
  /// Cells of G within tolerance of O.
  std::size_t truth_near_occupied = 0;
  /// |O n G| (exact cells).
  std::size_t intersection = 0;
  /// |O u G| (exact cells).
  std::size_t union_cells = 0;
  /// occupied_near_truth / |O| (0 when O is empty).
  double precision = 0.0;
  /// truth_near_occupied / |G| (0 when G is empty).
  double recall = 0.0;
  /// 2 P R / (P + R) (0 when both are 0).
  double f1 = 0.0;
  /// |O n G| / |O u G| (0 when both are empty).
  double iou = 0.0;
};

/// Compares two cell sets (duplicates are ignored) with a Chebyshev tolerance in cells.
AccuracyMetrics compareCellSets(const std::vector<VoxelKey>& occupied,
                                const std::vector<VoxelKey>& truth, int tolerance_cells = 1);

/// O = occupied cells of `grid`, G = voxelizeSceneSurfaces(scene, resolution, region chosen by
/// options.region); then compareCellSets. Throws InvalidArgument for options out of range.
AccuracyMetrics evaluateAccuracy(const VoxelGrid& grid, const Scene& scene,
                                 const AccuracyOptions& options = {});

/// Bytes of one raw point: x, y, z as float.
inline constexpr std::size_t kRawPointBytes = 3 * sizeof(float);

/// Compression of the map against the raw points.
struct CompressionMetrics {
  /// Raw points (hits) that built the map.
  std::size_t raw_points = 0;
  /// Occupied cells of the map.
  std::size_t occupied_cells = 0;
  /// log10(raw_points / occupied_cells): 2 = "two decades". 0 without points, +inf without
  /// occupied cells.
  double log10_ratio = 0.0;
  /// raw_points * kRawPointBytes.
  std::size_t raw_bytes = 0;
  /// Bytes held by the grid (VoxelGrid::memoryBytes()).
  std::size_t map_bytes = 0;
};

/// The compression from given counts and byte sizes.
CompressionMetrics compression(std::size_t raw_points, std::size_t occupied_cells,
                               std::size_t raw_bytes, std::size_t map_bytes);
/// The compression of `grid` built from `raw_points` points.
CompressionMetrics compressionOf(std::size_t raw_points, const VoxelGrid& grid);

/// Error of a pose against a reference.
struct PoseError {
  /// |t_estimate - t_truth|, metres.
  double translation_m = 0.0;
  /// Angle of the relative rotation, degrees, in [0, 180].
  double rotation_deg = 0.0;
};

/// The pose error of `estimate` against `truth`.
PoseError poseError(const Pose& estimate, const Pose& truth);

}  // namespace pvgrid
