#include "pvgrid/scene/AnalysisLayers.h"

#include <algorithm>
#include <cmath>

namespace pvgrid {

CellBox clippedMapBounds(const VoxelGrid& grid, const std::optional<double>& clip_z) {
  CellBox box = grid.bounds();
  if (!box.isEmpty() && clip_z) {
    const double top = std::floor(*clip_z / grid.resolution() - 0.5);
    box.max.z =
        static_cast<std::int32_t>(std::max<double>(box.min.z, std::min<double>(box.max.z, top)));
  }
  return box;
}

AnalysisField analysisFieldOf(const VoxelGrid& grid, const std::optional<double>& clip_z) {
  DenseExportOptions dense;
  dense.padding_cells = 1;
  dense.max_cells = kMaxAnalysisCells;
  AnalysisField field;
  auto volume =
      std::make_shared<DenseVolume>(exportDenseVolume(grid, clippedMapBounds(grid, clip_z), dense));
  field.gradient = std::make_shared<GradientField>(computeGradient(*volume));
  field.volume = std::move(volume);
  return field;
}

int autoArrowStride(const GradientField& field) {
  const int extent = std::max(field.lattice.dims.x(), field.lattice.dims.y());
  return std::max(kMinAutoArrowStride, static_cast<int>(std::lround(extent / 100.0)));
}

ArrowOptions arrowOptionsFor(const GradientField& field, const GradientArrowLayerOptions& options) {
  ArrowOptions arrow_options;
  arrow_options.stride = options.stride > 0 ? options.stride : autoArrowStride(field);
  arrow_options.pick = ArrowPick::Strongest;
  arrow_options.min_magnitude = options.min_magnitude_share * field.maxMagnitude();
  return arrow_options;
}

ArrowLayer gradientArrowLayer(const GradientField& field, const GradientArrowLayerOptions& options,
                              ColorMapName color_map) {
  ArrowLayer layer;
  layer.arrows =
      std::make_shared<ArrowSamples>(sampleArrows(field, arrowOptionsFor(field, options)));
  layer.color_map = color_map;
  return layer;
}

std::vector<Eigen::Vector3d> spreadSeeds(const ArrowSamples& arrows, std::size_t max_seeds) {
  std::vector<Eigen::Vector3d> seeds;
  if (max_seeds == 0)
    return seeds;
  const std::size_t every = std::max<std::size_t>(1, arrows.size() / max_seeds);
  for (std::size_t i = 0; i < arrows.size(); i += every)
    seeds.push_back(arrows.positions[i]);
  return seeds;
}

std::vector<Eigen::Vector3d> seedsAroundCell(const VoxelGrid& grid, const VoxelKey& key) {
  std::vector<Eigen::Vector3d> seeds;
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0 && dz == 0)
          continue;
        const VoxelKey n{key.x + dx, key.y + dy, key.z + dz};
        if (grid.state(n) != CellState::Occupied)
          seeds.push_back(grid.centerOf(n));
      }
    }
  }
  return seeds;
}

StreamlineLayer streamlineLayer(const GradientField& field,
                                const std::vector<Eigen::Vector3d>& seeds,
                                const StreamlineLayerOptions& options) {
  StreamlineLayer layer;
  layer.lines =
      std::make_shared<std::vector<Streamline>>(traceStreamlines(field, seeds, options.trace));
  return layer;
}

PathLayer pathPreviewLayer(const AnalysisField& field, const Eigen::Vector3d& start,
                           const Eigen::Vector3d& goal, const PathPreviewOptions& options) {
  PathLayer layer;
  layer.path = std::make_shared<PathPreview>(
      previewPath(*field.volume, *field.gradient, start, goal, options));
  layer.goal = goal;
  return layer;
}

std::optional<Eigen::Vector3d> scannerPositionOf(const Cloud& cloud_in_world) {
  if (cloud_in_world.origins.empty())
    return std::nullopt;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& o : cloud_in_world.origins)
    sum += o.cast<double>();
  return sum / static_cast<double>(cloud_in_world.origins.size());
}

TrajectoryStop trajectoryStopOf(const StepRecord& record) {
  TrajectoryStop stop;
  stop.prior = record.prior;
  stop.measurement = record.measurement;
  stop.posterior = record.posterior;
  return stop;
}

}  // namespace pvgrid
