#pragma once
/// \file AnalysisLayers.h
/// The analysis overlays of a map as layers (no VTK types): the dense volume and gradient they
/// are drawn from, gradient arrows, streamlines, a path preview and the registered trajectory.
/// `pvgrid render --view gradient,trajectory` and the workbench's map layers call the same
/// functions, so both draw the same picture of the same map.

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/analysis/Gradient.h"
#include "pvgrid/analysis/GradientArrows.h"
#include "pvgrid/analysis/PathPreview.h"
#include "pvgrid/analysis/Streamline.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/registration/StepRecord.h"
#include "pvgrid/scene/MapLayers.h"
#include "pvgrid/scene/TrajectoryLayer.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid {

/// Dense volumes of the analysis layers are refused beyond this many cells (256 MiB of floats).
inline constexpr std::size_t kMaxAnalysisCells = std::size_t(64) << 20;

/// The cells of the map's bounds, cut at the height limit `clip_z` (metres; none = all).
CellBox clippedMapBounds(const VoxelGrid& grid, const std::optional<double>& clip_z);

/// The dense volume of the (clipped) map padded by one unknown cell on every side, and its
/// gradient (unknown cells as the prior): what arrows, streamlines and paths are drawn from.
struct AnalysisField {
  /// The volume; never null once built.
  std::shared_ptr<const DenseVolume> volume;
  /// grad p of the volume; never null once built.
  std::shared_ptr<const GradientField> gradient;
};

/// Builds the field of `grid` below `clip_z`. Throws InvalidArgument when the map is larger than
/// kMaxAnalysisCells.
AnalysisField analysisFieldOf(const VoxelGrid& grid, const std::optional<double>& clip_z);

/// Options of the gradient arrows: the strongest cell of each stride^3 block, keeping samples
/// above a share of the largest magnitude.
struct GradientArrowLayerOptions {
  /// Spacing of the arrows in cells of the field (>= 1), or 0: autoArrowStride of the field.
  int stride = 0;
  /// Keep samples with |grad p| above this share of the field's largest magnitude.
  double min_magnitude_share = 0.35;
};

/// The arrow spacing (in cells) of the automatic stride: about a hundredth of the field's
/// largest horizontal extent, at least kMinAutoArrowStride cells, so the arrows (1.5 spacings
/// long at most) stay visible on a 40 m map as on a room.
int autoArrowStride(const GradientField& field);
/// The smallest automatic stride (the spacing of maps up to about 17 m across at 5 cm).
inline constexpr int kMinAutoArrowStride = 3;

/// The core options sampleArrows is called with for these layer options on `field`: the
/// strongest cell of each stride^3 block (ArrowPick::Strongest).
ArrowOptions arrowOptionsFor(const GradientField& field, const GradientArrowLayerOptions& options);

/// Arrows of `field` (analysis::sampleArrows with arrowOptionsFor).
ArrowLayer gradientArrowLayer(const GradientField& field,
                              const GradientArrowLayerOptions& options = {},
                              ColorMapName color_map = ColorMapName::Viridis);

/// Up to `max_seeds` seeds spread evenly over the arrow samples (every n-th one): the field
/// lines start where the gradient is strong, all over the map.
std::vector<Eigen::Vector3d> spreadSeeds(const ArrowSamples& arrows, std::size_t max_seeds = 32);

/// Seeds around one cell: the centres of its 26 neighbours that are not occupied in `grid`, so
/// the lines show how free space flows away from (descent) or toward (ascent) that cell.
std::vector<Eigen::Vector3d> seedsAroundCell(const VoxelGrid& grid, const VoxelKey& key);

/// Options of the streamlines layer: the core's tracer options, 2 m long lines by default.
struct StreamlineLayerOptions {
  /// The tracer's options.
  StreamlineOptions trace = [] {
    StreamlineOptions o;
    o.max_length = 2.0;
    return o;
  }();
};

/// The field lines from `seeds` (analysis::traceStreamlines).
StreamlineLayer streamlineLayer(const GradientField& field,
                                const std::vector<Eigen::Vector3d>& seeds,
                                const StreamlineLayerOptions& options = {});

/// The path preview from `start` to `goal` (analysis::previewPath on the field's volume).
PathLayer pathPreviewLayer(const AnalysisField& field, const Eigen::Vector3d& start,
                           const Eigen::Vector3d& goal, const PathPreviewOptions& options = {});

/// Where a stop's scanner was: the mean ray origin of its cloud's beams (world frame), or none
/// for an empty cloud. A path preview starts there: the robot's own pose lies on the floor, in
/// an occupied cell, where a descent cannot start.
std::optional<Eigen::Vector3d> scannerPositionOf(const Cloud& cloud_in_world);

/// One trajectory stop from a registered step: its prior, its measurement (when the match was
/// accepted) and its posterior.
TrajectoryStop trajectoryStopOf(const StepRecord& record);

}  // namespace pvgrid
