#include "pvgrid/scene/vtk/SceneBuilder.h"

#include <algorithm>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkProp.h>
#include <vtkRenderer.h>

#include "pvgrid/scene/vtk/Camera.h"
#include "pvgrid/scene/vtk/CloudActor.h"
#include "pvgrid/scene/vtk/Decorations.h"

namespace pvgrid {
namespace {

/// Share of the viewport width kept free for the scalar bar.
constexpr double kScalarBarShare = 0.16;

}  // namespace

SceneBuilder::SceneBuilder(RenderOptions options) : options_(options) {}

Aabb SceneBuilder::bounds(const SceneSpec& spec) {
  Aabb box;
  for (const CloudLayer& layer : spec.clouds) {
    if (layer.cloud)
      box.extend(layer.cloud->hitBounds());
  }
  return box;
}

SceneSummary SceneBuilder::populate(vtkRenderer& renderer, const SceneSpec& spec,
                                    int viewport_width, int viewport_height) const {
  const Rgb bg = backgroundColor(options_.background);
  renderer.SetBackground(bg.r, bg.g, bg.b);
  // Text scales with the image: 14 px at 720 rows, never below 10 px.
  const int font_size = std::max(10, viewport_height * 14 / 720);

  SceneSummary summary;
  summary.bounds = bounds(spec);
  bool have_bar = false;
  for (const CloudLayer& layer : spec.clouds) {
    const CloudActor built = buildCloudActor(layer);
    renderer.AddActor(built.actor);
    summary.points += built.point_count;
    if (spec.show_scalar_bar && !have_bar && built.point_count > 0) {
      renderer.AddViewProp(buildScalarBar(built.coloring, options_.background, font_size));
      have_bar = true;
    }
  }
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
  double aspect = static_cast<double>(std::max(1, viewport_width)) / std::max(1, viewport_height);
  vtkCamera& camera = *renderer.GetActiveCamera();
  if (have_bar) {
    // The scalar bar takes the right 16 % of the viewport: fit the data into the rest and
    // move the picture's centre left by as much.
    aspect *= 1.0 - kScalarBarShare;
    fitCamera(camera, spec.camera, view_box, aspect);
    camera.SetWindowCenter(kScalarBarShare, 0.0);
  } else {
    fitCamera(camera, spec.camera, view_box, aspect);
  }
  renderer.ResetCameraClippingRange();
  return summary;
}

}  // namespace pvgrid
