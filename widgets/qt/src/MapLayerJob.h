#pragma once
/// \file MapLayerJob.h
/// The slow part of the map layers (private to pvgrid_widgets): the dense volume and gradient of
/// a map, then the arrows, streamlines and path preview drawn from them, computed off the GUI
/// thread by MapLayersPanel.

#include <QString>

#include <memory>
#include <optional>

#include <Eigen/Core>

#include "pvgrid/scene/AnalysisLayers.h"
#include "pvgrid/widgets/MapLayersPanel.h"

namespace pvgrid::widgets {

/// What one computation is asked for.
struct MapLayerJob {
  /// Newest-wins counter of the request.
  int id = 0;
  /// The map after the current step.
  std::shared_ptr<const VoxelGrid> map;
  /// Height limit of the map view (the field is cut there, like `pvgrid render --clip-z`).
  std::optional<double> clip_z;
  /// The panel's options.
  MapLayerOptions options;
  /// Start of the path (the current stop's scanner position); none for a map file alone.
  std::optional<Eigen::Vector3d> start;
  /// Goal of the path.
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  /// The picked cell, when there is one (streamline seeds around it).
  std::optional<VoxelKey> picked;
  /// The field of the same map and clip from the previous job, when there is one.
  std::optional<AnalysisField> field;
};

/// What it produced.
struct MapLayerResult {
  /// The job's id.
  int id = 0;
  /// The map it was computed for and the field (kept for the next job).
  std::shared_ptr<const VoxelGrid> map;
  /// See map.
  std::optional<double> clip_z;
  /// See map.
  std::optional<AnalysisField> field;
  /// The arrows (also when not shown: the seeds come from them).
  std::optional<ArrowLayer> arrows;
  /// The field lines, when asked for.
  std::optional<StreamlineLayer> streamlines;
  /// The path, when asked for and a start exists.
  std::optional<PathLayer> path;
  /// A sentence for the panel (counts, the path's reason, or the error).
  QString message;
};

/// Computes `job` (thread-safe: reads the shared map only). Errors become the message.
MapLayerResult computeMapLayers(const MapLayerJob& job);

}  // namespace pvgrid::widgets
