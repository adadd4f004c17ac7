#include "pvgrid/scene/vtk/SceneBuilder.h"

#include <algorithm>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkProp.h>
#include <vtkRenderer.h>

#include "pvgrid/scene/vtk/Camera.h"
#include "pvgrid/scene/vtk/CloudActor.h"
#include "pvgrid/scene/vtk/Decorations.h"
#include "pvgrid/scene/vtk/LayerCache.h"
#include "pvgrid/scene/vtk/MapActors.h"
#include "pvgrid/scene/vtk/TrajectoryActor.h"

namespace pvgrid {
namespace {

/// Metric bounds of the grid's observed cells, cut at the layer's height limit.
Aabb voxelBounds(const VoxelLayer& layer) {
  if (!layer.grid)
    return {};
  Aabb box = metricBoundsOf(layer.grid->bounds(), layer.grid->resolution());
  if (!box.isEmpty() && layer.max_z)
    box.max.z() = std::max(box.min.z(), std::min(box.max.z(), *layer.max_z));
  return box;
}

Aabb sliceBounds(const SliceImage& slice) {
  Aabb box;
  if (slice.isEmpty())
    return box;
  for (const int i : {0, slice.width - 1}) {
    for (const int j : {0, slice.height - 1})
      box.extend(slice.pixelPosition(i, j));
  }
  return box;
}

}  // namespace

SceneBuilder::SceneBuilder(RenderOptions options) : options_(options) {}

Aabb SceneBuilder::bounds(const SceneSpec& spec) {
  Aabb box;
  for (const CloudLayer& layer : spec.clouds) {
    if (!layer.cloud)
      continue;
    Aabb hits = layer.cloud->hitBounds();
    if (!hits.isEmpty() && layer.max_z)
      hits.max.z() = std::max(hits.min.z(), std::min(hits.max.z(), *layer.max_z));
    box.extend(hits);
  }
  for (const VoxelLayer& layer : spec.voxels)
    box.extend(voxelBounds(layer));
  for (const SliceLayer& layer : spec.slices) {
    if (layer.slice)
      box.extend(sliceBounds(*layer.slice));
  }
  for (const IsoSurfaceLayer& layer : spec.iso_surfaces) {
    if (layer.volume && !layer.volume->lattice.isEmpty()) {
      const Lattice& l = layer.volume->lattice;
      box.extend(l.origin);
      box.extend(l.position(l.dims.x() - 1, l.dims.y() - 1, l.dims.z() - 1));
    }
  }
  for (const ArrowLayer& layer : spec.arrows) {
    if (layer.arrows) {
      for (const Eigen::Vector3d& p : layer.arrows->positions)
        box.extend(p);
    }
  }
  for (const StreamlineLayer& layer : spec.streamlines) {
    if (layer.lines) {
      for (const Streamline& line : *layer.lines) {
        for (const Eigen::Vector3d& p : line.points)
          box.extend(p);
      }
    }
  }
  for (const PathLayer& layer : spec.paths) {
    if (layer.path) {
      for (const Eigen::Vector3d& p : layer.path->points)
        box.extend(p);
      box.extend(layer.goal);
    }
  }
  for (const TrajectoryLayer& layer : spec.trajectories) {
    if (!layer.stops)
      continue;
    for (const TrajectoryStop& stop : *layer.stops) {
      for (const auto* estimate : {&stop.prior, &stop.measurement, &stop.posterior}) {
        if (*estimate)
          box.extend((*estimate)->mean.position);
      }
    }
  }
  return box;
}

SceneSummary SceneBuilder::populate(vtkRenderer& renderer, const SceneSpec& spec,
                                    int viewport_width, int viewport_height,
                                    LayerCache* cache) const {
  const Rgb bg = backgroundColor(options_.background);
  renderer.SetBackground(bg.r, bg.g, bg.b);
  // Text scales with the image: 14 px at 720 rows, never below 10 px.
  const int font_size = std::max(10, viewport_height * 14 / 720);

  SceneSummary summary;
  const Aabb data_bounds = bounds(spec);
  const double extent =
      data_bounds.isEmpty() ? 1.0 : (data_bounds.max - data_bounds.min).maxCoeff();
  // The scalar bar shows the first coloured layer: voxels, slices, iso, arrows, clouds.
  std::optional<ScalarColoring> bar;
  std::optional<ScalarColoring> cloud_bar;
  const auto add = [&](const LayerProps& built) {
    for (const auto& prop : built.props)
      renderer.AddViewProp(prop);
    summary.bounds.extend(built.bounds);
    // A layer that draws nothing (an empty threshold range) has no scale to show.
    if (!bar && built.coloring && built.items > 0)
      bar = built.coloring;
  };
  for (const VoxelLayer& layer : spec.voxels) {
    VoxelMeshStats stats;
    add(cache ? cache->voxels(layer, &stats) : buildVoxelActors(layer, &stats));
    summary.voxel_cells += stats.cells;
    summary.voxel_faces += stats.faces;
  }
  for (const SliceLayer& layer : spec.slices)
    add(buildSliceActors(layer));
  for (const IsoSurfaceLayer& layer : spec.iso_surfaces)
    add(buildIsoSurfaceActors(layer));
  for (const ArrowLayer& layer : spec.arrows)
    add(buildArrowActors(layer));
  for (const StreamlineLayer& layer : spec.streamlines)
    add(buildStreamlineActors(layer));
  for (const PathLayer& layer : spec.paths)
    add(buildPathActors(layer, extent));
  for (const TrajectoryLayer& layer : spec.trajectories)
    add(buildTrajectoryActors(layer, extent));
  for (const CloudLayer& layer : spec.clouds) {
    const CloudActor built = cache ? cache->cloud(layer) : buildCloudActor(layer);
    renderer.AddActor(built.actor);
    summary.points += built.point_count;
    if (!cloud_bar && built.point_count > 0)
      cloud_bar = built.coloring;
  }
  if (!bar)
    bar = cloud_bar;
  summary.bounds.extend(data_bounds);
  const bool have_bar = spec.show_scalar_bar && bar.has_value();
  if (have_bar)
    renderer.AddViewProp(buildScalarBar(*bar, options_.background, font_size, viewport_width));
  if (spec.show_axes) {
    for (const auto& prop : buildAxes(summary.bounds, options_.background, font_size)) {
      renderer.AddViewProp(prop);
    }
  }
  if (!spec.title.empty()) {
    renderer.AddViewProp(buildTitle(spec.title, options_.background, font_size));
  }

  Aabb view_box = summary.bounds;
  if (spec.show_axes)
    view_box.extend(Eigen::Vector3d::Zero());
  const double aspect =
      static_cast<double>(std::max(1, viewport_width)) / std::max(1, viewport_height);
  const Eigen::Vector3d direction = spec.view ? spec.view->direction : viewDirection(spec.camera);
  const Eigen::Vector3d up = spec.view ? spec.view->up : viewUp(spec.camera);
  summary.scalar_bar = have_bar;
  summary.scalar_bar_share =
      have_bar ? scalarBarShare(scalarBarLeft(*bar, font_size, viewport_width)) : 0.0;
  fitSceneCamera(*renderer.GetActiveCamera(), direction, up, view_box, aspect,
                 summary.scalar_bar_share, spec.parallel_projection);
  summary.view_box = view_box;
  renderer.ResetCameraClippingRange();
  return summary;
}

void fitSceneCamera(vtkCamera& camera, const Eigen::Vector3d& direction, const Eigen::Vector3d& up,
                    const Aabb& box, double aspect, double scalar_bar_share, bool parallel) {
  if (scalar_bar_share > 0.0) {
    // The scalar bar takes the right part of the viewport: fit the data into the rest and
    // move the picture's centre left by as much.
    fitCameraAlong(camera, direction, up, box, aspect * (1.0 - scalar_bar_share), parallel);
    camera.SetWindowCenter(scalar_bar_share, 0.0);
  } else {
    fitCameraAlong(camera, direction, up, box, aspect, parallel);
    camera.SetWindowCenter(0.0, 0.0);
  }
}

}  // namespace pvgrid
