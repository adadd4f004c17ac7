#pragma once
/// \file SceneBuilder.h
/// Fills a vtkRenderer with a SceneSpec: the one place that assembles the builders, used by the
/// offscreen renderer and by the GUI's own views alike.

#include <cstddef>

#include "pvgrid/scene/SceneSpec.h"

class vtkCamera;
class vtkRenderer;

namespace pvgrid {

class LayerCache;

/// What populate() put into the renderer (for tests and status lines).
struct SceneSummary {
  /// Points drawn over all cloud layers.
  std::size_t points = 0;
  /// Voxel cells drawn over all voxel layers.
  std::size_t voxel_cells = 0;
  /// Exposed faces drawn for them.
  std::size_t voxel_faces = 0;
  /// World bounds of everything drawn.
  Aabb bounds;
  /// What the camera was fitted to: the bounds, and the origin when the axes are drawn.
  Aabb view_box;
  /// True when a scalar bar takes the right part of the viewport.
  bool scalar_bar = false;
  /// The share of the viewport's width that the bar keeps free of data, from the right (0.16,
  /// more in a narrow viewport; 0 without a bar).
  double scalar_bar_share = 0.0;
};

/// Fits `camera` to `box` as SceneBuilder::populate does: looking along `direction` with `up`
/// (the preset's, or a view of its own), for a viewport of width / height `aspect`; with
/// `scalar_bar_share` > 0 the data is fitted into the part of the viewport left of the bar.
void fitSceneCamera(vtkCamera& camera, const Eigen::Vector3d& direction, const Eigen::Vector3d& up,
                    const Aabb& box, double aspect, double scalar_bar_share, bool parallel);

/// Assembles one viewport's props from the builders.
class SceneBuilder {
 public:
  /// A builder for images with these options (background, text size from the height).
  explicit SceneBuilder(RenderOptions options = {});

  /// Sets the background of `renderer`, adds every layer and decoration of `spec` and fits the
  /// camera for a viewport of `viewport_width` x `viewport_height` pixels. Does not clear props
  /// already in the renderer. With a `cache` (one per renderer), cloud and voxel layers drawn
  /// before with the same data and options reuse their actors. Throws InvalidArgument for
  /// layers that cannot be drawn.
  SceneSummary populate(vtkRenderer& renderer, const SceneSpec& spec, int viewport_width,
                        int viewport_height, LayerCache* cache = nullptr) const;

  /// World bounds of the drawable content of `spec` from the layers' data (Hit points, metric
  /// bounds of the grids below their height limits, slice quads, volumes, arrow, line, path and
  /// trajectory points), without building anything.
  static Aabb bounds(const SceneSpec& spec);

 private:
  RenderOptions options_;
};

}  // namespace pvgrid
