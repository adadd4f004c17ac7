#include "RenderViews.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "MapInput.h"
#include "RenderInput.h"
#include "pvgrid/Error.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/analysis/Gradient.h"
#include "pvgrid/analysis/GradientArrows.h"
#include "pvgrid/analysis/Histogram.h"
#include "pvgrid/analysis/PathPreview.h"
#include "pvgrid/analysis/Streamline.h"
#include "pvgrid/scene/AnalysisLayers.h"
#include "pvgrid/scene/Export.h"

namespace pvgrid::cli {
namespace {

/// Streamlines of the gradient view: at most this many seeds.
constexpr std::size_t kMaxSeeds = 32;

std::string fixed(double value, int digits = 2) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

/// `p` with two decimals, or as many more (up to six) as it needs: 0.50, 0.999.
std::string probabilityText(double p) {
  int digits = 2;
  for (double scaled = p * 100.0; digits < 6 && std::abs(std::round(scaled) - scaled) > 1e-6;
       scaled *= 10.0)
    ++digits;
  return fixed(p, digits);
}

std::string rangeText(const ProbabilityRange& range) {
  return std::string(range.min_exclusive ? "(" : "[") + probabilityText(range.min) + ", " +
         probabilityText(range.max) + "]";
}

const VoxelGrid& mapOf(const ViewData& data, const char* view) {
  if (!data.map)
    throw InvalidArgument(std::string("view '") + view + "' needs a voxel grid");
  return *data.map;
}

/// The cells of the map's bounds, cut at the height limit.
CellBox clippedBounds(const VoxelGrid& grid, const std::optional<double>& clip_z) {
  return clippedMapBounds(grid, clip_z);
}

/// The dense volume of the (clipped) map, padded by one unknown cell on every side.
std::shared_ptr<DenseVolume> denseVolumeOf(const VoxelGrid& grid, const ViewOptions& options) {
  DenseExportOptions dense;
  dense.padding_cells = 1;
  dense.max_cells = kMaxAnalysisCells;
  return std::make_shared<DenseVolume>(
      exportDenseVolume(grid, clippedBounds(grid, options.clip_z), dense));
}

ColorMapName mapOr(const ViewOptions& options) {
  return options.color_map.value_or(ColorMapName::Viridis);
}

/// The voxels as grey context for the gradient and trajectory views.
VoxelLayer contextVoxels(const ViewData& data, const ViewOptions& options, double opacity) {
  VoxelLayer layer;
  layer.grid = data.map;
  layer.range = options.threshold;
  layer.max_z = options.clip_z;
  layer.flat = true;
  layer.opacity = opacity;
  return layer;
}

SceneSpec cloudScene(const ViewData& data, const ViewOptions& options) {
  auto merged = std::make_shared<Cloud>();
  for (const std::size_t k : data.stops) {
    Cloud world = data.dataset->stopCloud(k).transformed(data.poses.at(k));
    if (options.clip_z) {
      Cloud kept;
      const bool with_intensity = world.intensities.size() == world.size();
      for (std::size_t i = 0; i < world.size(); ++i) {
        if (world.points[i].z() <= *options.clip_z) {
          kept.add(world.points[i], world.origins[i], world.kinds[i],
                   with_intensity ? world.intensities[i] : 0.0f, with_intensity);
        }
      }
      world = std::move(kept);
    }
    merged->append(world, static_cast<int>(k));
  }
  // Only hits are drawn: none left gives an error, not a blank picture.
  if (std::none_of(merged->kinds.begin(), merged->kinds.end(),
                   [](BeamKind kind) { return kind == BeamKind::Hit; })) {
    throw InvalidArgument("the cloud view is empty: no hit in " + data.subject +
                          (options.clip_z
                               ? " at or below z = " + fixed(*options.clip_z) + " m (--clip-z)"
                               : std::string(" (only no-return beams)")));
  }
  CloudLayer layer;
  layer.cloud = merged;
  layer.color_map = mapOr(options);
  layer.color_by =
      options.color_by.value_or(data.stops.size() > 1 ? ColorBy::Stop : ColorBy::Height);
  layer.point_size = options.point_size;
  if (layer.color_by == ColorBy::Height)
    layer.color_range = options.height_range;
  SceneSpec scene;
  scene.clouds.push_back(layer);
  scene.title = "cloud: " + data.subject;
  return scene;
}

SlicePlane defaultSlicePlane(const VoxelGrid& grid, const ViewOptions& options) {
  SlicePlane plane;
  const Aabb box = metricBoundsOf(clippedBounds(grid, options.clip_z), grid.resolution());
  if (!box.isEmpty())
    plane.point = 0.5 * (box.min + box.max);
  return plane;
}

std::shared_ptr<SliceImage> sliceOf(const VoxelGrid& grid, const ViewOptions& options) {
  const SlicePlane plane = options.slice.value_or(defaultSlicePlane(grid, options));
  return std::make_shared<SliceImage>(sliceGrid(grid, plane));
}

std::string planeText(const ViewOptions& options, const SliceImage& slice) {
  const Eigen::Vector3d& n = slice.basis.n;
  const Eigen::Vector3d p = options.slice ? options.slice->point : slice.origin;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(std::abs(n[axis]) - 1.0) < 1e-9)
      return std::string(1, "xyz"[axis]) + " = " + fixed(p[axis]) + " m";
  }
  return "through (" + fixed(p.x()) + ", " + fixed(p.y()) + ", " + fixed(p.z()) + "), normal (" +
         fixed(n.x()) + ", " + fixed(n.y()) + ", " + fixed(n.z()) + ")";
}

/// The slice of sliceOf, or an error naming the plane and the map's bounds when it misses them.
std::shared_ptr<SliceImage> sliceOrError(const VoxelGrid& grid, const ViewOptions& options) {
  std::shared_ptr<SliceImage> slice = sliceOf(grid, options);
  if (slice->isEmpty()) {
    const Aabb box = metricBoundsOf(grid.bounds(), grid.resolution());
    std::ostringstream text;
    text << "--slice: the plane " << planeText(options, *slice) << " misses the map";
    if (box.isEmpty()) {
      text << ", which has no observed cell";
    } else {
      text << ", whose bounds are x " << box.min.x() << ".." << box.max.x() << ", y " << box.min.y()
           << ".." << box.max.y() << ", z " << box.min.z() << ".." << box.max.z() << " m";
    }
    throw InvalidArgument(text.str());
  }
  return slice;
}

SceneSpec voxelScene(const ViewData& data, const ViewOptions& options) {
  VoxelLayer layer;
  layer.grid = data.map;
  const VoxelGrid& grid = mapOf(data, "voxels");
  // A range and height cut that select no cell give an error, not a blank picture.
  if (!anyCellSelected(grid, options.threshold, options.clip_z)) {
    std::string text =
        "the voxels view is empty: no cell with p in " + rangeText(options.threshold);
    if (options.clip_z)
      text += " at or below z = " + fixed(*options.clip_z) + " m (--clip-z)";
    throw InvalidArgument(text + "; the map's observed p lie in " +
                          observedRangeText(probabilityHistogram(grid, HistogramOptions{1})));
  }
  layer.range = options.threshold;
  layer.color_map = mapOr(options);
  layer.max_z = options.clip_z;
  SceneSpec scene;
  scene.voxels.push_back(layer);
  if (options.slice) {
    SliceLayer slice;
    slice.slice = sliceOrError(*data.map, options);
    slice.color_map = layer.color_map;
    scene.slices.push_back(slice);
  }
  scene.title = "voxels p in " + rangeText(options.threshold) + ": " + data.subject;
  return scene;
}

SceneSpec sliceScene(const ViewData& data, const ViewOptions& options) {
  const VoxelGrid& grid = mapOf(data, "slice");
  SliceLayer layer;
  layer.slice = sliceOrError(grid, options);
  layer.color_map = mapOr(options);
  layer.unknown_transparent = false;
  SceneSpec scene;
  scene.slices.push_back(layer);
  const PlaneBasis& basis = layer.slice->basis;
  scene.view = ViewDirection{-basis.n, basis.v};
  scene.parallel_projection = true;
  scene.show_axes = false;
  scene.title = "slice " + planeText(options, *layer.slice) + " (grey: unknown): " + data.subject;
  return scene;
}

SceneSpec isoScene(const ViewData& data, const ViewOptions& options) {
  const VoxelGrid& grid = mapOf(data, "iso");
  IsoSurfaceLayer layer;
  layer.volume = denseVolumeOf(grid, options);
  layer.iso_p = options.iso_p;
  // The level of the field the view draws (unknown cells at the prior 0.5): a level it never
  // crosses gives an error, not a blank picture.
  if (buildIsoSurfaceMesh(*layer.volume, options.iso_p).empty()) {
    throw InvalidArgument("--iso " + fixed(options.iso_p) +
                          ": the iso-surface is empty: the map's observed p lie in " +
                          observedRangeText(probabilityHistogram(grid, HistogramOptions{1})) +
                          ", unknown cells at 0.5");
  }
  layer.color_map = mapOr(options);
  SceneSpec scene;
  scene.iso_surfaces.push_back(layer);
  scene.title = "iso-surface p = " + fixed(options.iso_p) + ": " + data.subject;
  return scene;
}

SceneSpec gradientScene(const ViewData& data, const ViewOptions& options) {
  const VoxelGrid& grid = mapOf(data, "gradient");
  // The same layers the workbench's map layers draw (scene/AnalysisLayers.h).
  const AnalysisField field = analysisFieldOf(grid, options.clip_z);
  const ArrowLayer arrow_layer = gradientArrowLayer(*field.gradient, {}, mapOr(options));

  SceneSpec scene;
  scene.voxels.push_back(contextVoxels(data, options, 0.25));
  scene.arrows.push_back(arrow_layer);
  // Field lines from a spread of the strongest samples, away from the obstacles.
  scene.streamlines.push_back(
      streamlineLayer(*field.gradient, spreadSeeds(*arrow_layer.arrows, kMaxSeeds)));

  // The path preview from stop 0 to the last stop integrated, when there are poses.
  if (data.dataset && data.step > 0) {
    const Eigen::Vector3d start = data.poses.at(0).position;
    const Eigen::Vector3d goal = data.poses.at(static_cast<std::size_t>(data.step)).position;
    scene.paths.push_back(pathPreviewLayer(field, start, goal));
  }
  scene.title = "gradient (-grad p), " + std::to_string(arrow_layer.arrows->size()) +
                " arrows: " + data.subject;
  return scene;
}

SceneSpec trajectoryScene(const ViewData& data, const ViewOptions& options) {
  const int last = data.step >= 0 ? data.step : static_cast<int>(data.dataset->stops.size()) - 1;
  TrajectoryLayer layer;
  layer.stops =
      data.trajectory
          ? data.trajectory
          : std::make_shared<std::vector<TrajectoryStop>>(odometryTrajectory(*data.dataset, last));
  layer.sigma_scale = options.sigma_scale;
  SceneSpec scene;
  if (data.map)
    scene.voxels.push_back(contextVoxels(data, options, 0.2));
  scene.trajectories.push_back(layer);
  scene.show_scalar_bar = false;
  scene.title = "trajectory: prior (orange, " + fixed(options.sigma_scale, 1) +
                " sigma), posterior (green): " + data.subject;
  return scene;
}

}  // namespace

std::optional<std::pair<double, double>> stopsHeightRange(const Dataset& dataset, int last,
                                                          const std::optional<double>& clip_z) {
  const PoseSource poses = odometryPoseSource(dataset);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (std::size_t k = 0; k < dataset.stops.size() && static_cast<int>(k) <= last; ++k) {
    const Cloud world = dataset.stopCloud(k).transformed(poses(k));
    for (std::size_t i = 0; i < world.size(); ++i) {
      const double z = world.points[i].z();
      if (world.kinds[i] != BeamKind::Hit || (clip_z && z > *clip_z))
        continue;
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  }
  if (!(lo <= hi))
    return std::nullopt;
  return std::make_pair(lo, hi);
}

const std::vector<ViewInfo>& allViews() {
  static const std::vector<ViewInfo> views = {
      {"cloud", true, false}, {"voxels", false, true}, {"gradient", false, true},
      {"slice", false, true}, {"iso", false, true},    {"trajectory", true, true},
  };
  return views;
}

std::string viewNameList() {
  std::string names;
  for (const ViewInfo& v : allViews()) {
    if (!names.empty())
      names += ", ";
    names += v.name;
  }
  return names;
}

std::vector<ViewInfo> parseViews(const std::string& text) {
  std::vector<ViewInfo> views;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, comma - start);
    const auto it = std::find_if(allViews().begin(), allViews().end(),
                                 [&](const ViewInfo& v) { return name == v.name; });
    if (it == allViews().end()) {
      throw InvalidArgument("unknown view '" + name + "' in --view (valid: " + viewNameList() +
                            ")");
    }
    views.push_back(*it);
    start = comma + 1;
  }
  return views;
}

SceneSpec buildViewScene(const ViewInfo& view, const ViewData& data, const ViewOptions& options) {
  if (view.needs_sweeps && !data.dataset) {
    throw InvalidArgument(std::string("view '") + view.name +
                          "' needs the sweeps of a dataset, but " + data.input +
                          " is a map file without them (map views: voxels, gradient, slice, iso)");
  }
  const std::string name = view.name;
  SceneSpec scene;
  if (name == "cloud")
    scene = cloudScene(data, options);
  else if (name == "voxels")
    scene = voxelScene(data, options);
  else if (name == "gradient")
    scene = gradientScene(data, options);
  else if (name == "slice")
    scene = sliceScene(data, options);
  else if (name == "iso")
    scene = isoScene(data, options);
  else
    scene = trajectoryScene(data, options);
  if (!scene.view)
    scene.camera = options.camera;
  return scene;
}

}  // namespace pvgrid::cli
