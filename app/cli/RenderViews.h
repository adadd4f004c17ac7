#pragma once
/// \file RenderViews.h
/// The views of `pvgrid render` as SceneSpecs: cloud, voxels, gradient, slice, iso, trajectory.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pvgrid/analysis/Slice.h"
#include "pvgrid/dataset/Dataset.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/scene/SceneSpec.h"

namespace pvgrid::cli {

/// A view `--view` knows, and whether it needs the sweeps of a dataset.
struct ViewInfo {
  /// Its name.
  const char* name;
  /// True for views drawn from sweeps (cloud, trajectory): a map file alone cannot give them.
  bool needs_sweeps;
  /// True for views drawn from the voxel grid.
  bool needs_map;
};

/// Every view, in the order help texts list them.
const std::vector<ViewInfo>& allViews();
/// "cloud, voxels, ...".
std::string viewNameList();
/// Parses "cloud" or "cloud,voxels"; throws InvalidArgument naming the valid views.
std::vector<ViewInfo> parseViews(const std::string& text);

/// The options of the views (from the command line), defaults written once.
struct ViewOptions {
  /// Camera preset of the 3D views.
  CameraPreset camera = CameraPreset::Iso;
  /// Colour map of every coloured layer.
  std::optional<ColorMapName> color_map;
  /// Cloud colouring (default: stop for several stops, else height).
  std::optional<ColorBy> color_by;
  /// Cloud point size.
  double point_size = 2.0;
  /// Cells drawn by the voxel view.
  ProbabilityRange threshold;
  /// --slice: the plane of the slice view (and a quad in the voxel view); default: horizontal
  /// through the centre of the map.
  std::optional<SlicePlane> slice;
  /// --iso: the iso value.
  double iso_p = 0.6;
  /// --clip-z: height limit (metres) of every view.
  std::optional<double> clip_z;
  /// Ellipsoid scale of the trajectory view.
  double sigma_scale = 1.0;
  /// The height scale (metres) of clouds coloured by height; none: each picture's own z range.
  /// `--steps` sets it (stopsHeightRange), so a height keeps its colour from image to image.
  std::optional<std::pair<double, double>> height_range;
};

/// The z range (metres) of the hits of stops 0..last at their odometry poses, cut at clip_z;
/// none when there is no hit.
std::optional<std::pair<double, double>> stopsHeightRange(const Dataset& dataset, int last,
                                                          const std::optional<double>& clip_z);

/// What the views draw: the map, the dataset (for sweeps), the stops and the poses.
struct ViewData {
  /// INPUT, for messages.
  std::string input;
  /// The map (may be null when no map view is drawn).
  std::shared_ptr<const VoxelGrid> map;
  /// The dataset (null for map files).
  const Dataset* dataset = nullptr;
  /// The stops whose clouds the cloud view draws.
  std::vector<std::size_t> stops;
  /// World pose of every stop in `stops` (index-aligned).
  std::vector<Pose> poses;
  /// The last stop integrated into the map (-1: a map file).
  int step = -1;
  /// The trajectory view's stops (prior, measurement, posterior); null: odometryTrajectory().
  std::shared_ptr<const std::vector<TrajectoryStop>> trajectory;
  /// Label of the picture's subject ("stop 2", "8 stops", "map.pvg").
  std::string subject;
};

/// The scene of one view. Throws InvalidArgument naming the view and the input when the view
/// needs sweeps and the input has none.
SceneSpec buildViewScene(const ViewInfo& view, const ViewData& data, const ViewOptions& options);

}  // namespace pvgrid::cli
