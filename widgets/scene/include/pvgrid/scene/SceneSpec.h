#pragma once
/// \file SceneSpec.h
/// What a picture shows, without any VTK type: the layers of one viewport (clouds, voxels,
/// gradient arrows, streamlines, path previews, slices, iso-surfaces, trajectories), the camera,
/// and the render options. Shared by `pvgrid render`, the tests and the GUI.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "pvgrid/scene/ColorMap.h"
#include "pvgrid/scene/MapLayers.h"
#include "pvgrid/scene/TrajectoryLayer.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid {

/// The scalar a cloud is coloured by.
enum class ColorBy {
  Height,     ///< z of the point in the world frame, metres.
  Intensity,  ///< the beam's intensity (the cloud must have intensities).
  Range,      ///< distance from the beam's ray origin to the point, metres.
  Stop,       ///< the stop index of the beam (Cloud::stop_indices; 0 when absent).
};

/// Lower-case name ("height").
const char* colorByName(ColorBy color_by);
/// Parses "height", "intensity", "range" or "stop"; throws InvalidArgument naming the valid ones.
ColorBy parseColorBy(const std::string& name);

/// Where the camera looks from. Axis-aligned presets look along world axes (z up):
/// top along -z (up +y), front along +y (up +z), side along -x (up +z), iso along (-1, +1, -1).
enum class CameraPreset { Top, Front, Side, Iso };

/// Lower-case name ("iso").
const char* cameraPresetName(CameraPreset preset);
/// Parses "top", "front", "side" or "iso"; throws InvalidArgument naming the valid ones.
CameraPreset parseCameraPreset(const std::string& name);

/// Background colour scheme (text, axes and scalar bar labels follow it).
enum class Background { White, Dark };

/// Parses "white" or "dark"; throws InvalidArgument naming the valid ones.
Background parseBackground(const std::string& name);

/// A point cloud layer: the Hit points of `cloud` (NoReturn beams are not drawn), up to max_z.
struct CloudLayer {
  /// The points in the world frame; shared, never copied by the builders.
  std::shared_ptr<const Cloud> cloud;
  /// Scalar the points are coloured by.
  ColorBy color_by = ColorBy::Height;
  /// Colour map for the scalar.
  ColorMapName color_map = ColorMapName::Viridis;
  /// Point size in pixels.
  double point_size = 2.0;
  /// Name of the layer, used as scalar bar title prefix ("cloud").
  std::string name = "cloud";
  /// Points with z above this are not drawn (metres; e.g. a room's ceiling); none = all.
  std::optional<double> max_z;
  /// The scalar range the colour map spans (values outside take its end colours), so that
  /// clouds of several stops share one scale; none = this cloud's own minimum to maximum.
  std::optional<std::pair<double, double>> color_range;
};

/// A camera direction of its own (instead of a preset), e.g. looking at a slice along its normal.
struct ViewDirection {
  /// Direction the camera looks along (any length > 0).
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();
  /// Up on screen (not parallel to direction).
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
};

/// One viewport: its layers, camera and decorations. The scalar bar shows the first coloured
/// layer in this order: voxels, slices, iso-surfaces (by height), arrows, clouds.
struct SceneSpec {
  /// Point cloud layers.
  std::vector<CloudLayer> clouds;
  /// Voxel layers (exposed faces of the selected cells).
  std::vector<VoxelLayer> voxels;
  /// Gradient arrow layers.
  std::vector<ArrowLayer> arrows;
  /// Streamline layers.
  std::vector<StreamlineLayer> streamlines;
  /// Path preview layers.
  std::vector<PathLayer> paths;
  /// Slice layers.
  std::vector<SliceLayer> slices;
  /// Iso-surface layers.
  std::vector<IsoSurfaceLayer> iso_surfaces;
  /// Trajectory layers.
  std::vector<TrajectoryLayer> trajectories;
  /// Camera preset; the camera is fitted to the bounds of all layers.
  CameraPreset camera = CameraPreset::Iso;
  /// Overrides `camera` with a direction of its own.
  std::optional<ViewDirection> view;
  /// Parallel (orthographic) projection instead of perspective, e.g. for a 2D slice.
  bool parallel_projection = false;
  /// Title drawn in the top-left corner (empty: none).
  std::string title;
  /// Draw a scalar bar for the first layer's colouring.
  bool show_scalar_bar = true;
  /// Draw world axes at the origin with a scale note ("axes: 1 m").
  bool show_axes = true;
};

/// Options of an image, shared by every viewport of it.
struct RenderOptions {
  /// Image width in pixels (all viewports together).
  int width = 1280;
  /// Image height in pixels.
  int height = 720;
  /// Background scheme.
  Background background = Background::White;
};

/// Parses "WxH" ("1280x720"); throws InvalidArgument unless both are in 16..8192.
void parseImageSize(const std::string& text, int& width, int& height);

}  // namespace pvgrid
