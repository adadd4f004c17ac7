#include "pvgrid/widgets/SceneView.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <QElapsedTimer>
#include <QVBoxLayout>

#include <vector>

#include "pvgrid/scene/vtk/Camera.h"
#include "pvgrid/scene/vtk/LayerCache.h"
#include "pvgrid/scene/vtk/LevelOfDetail.h"
#include "pvgrid/scene/vtk/SceneBuilder.h"

namespace pvgrid::widgets {

struct SceneView::Private {
  QVTKOpenGLNativeWidget* widget = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkSmartPointer<vtkCamera> own_camera;
  Aabb bounds;
  /// What the camera is fitted to (the bounds, and the origin with axes) and whether a scalar
  /// bar takes the right of the view (SceneSummary).
  Aabb view_box;
  double scalar_bar_share = 0.0;
  /// The last fit, redone when the view is resized until the user moves the camera.
  CameraPreset fit_preset = CameraPreset::Iso;
  Aabb fit_box;
  bool auto_fit = false;
  /// Built cloud and voxel layers of recent scenes (stepping back and forth reuses them).
  LayerCache cache{16};
  /// The props each overlay added to the renderer.
  std::map<std::string, std::vector<vtkSmartPointer<vtkProp>>> overlay_props;
};

namespace {

bool isEmpty(const SceneSpec& s) {
  return s.clouds.empty() && s.voxels.empty() && s.arrows.empty() && s.streamlines.empty() &&
         s.paths.empty() && s.slices.empty() && s.iso_surfaces.empty() && s.trajectories.empty();
}

}  // namespace

SceneView::SceneView(QWidget* parent) : QWidget(parent), d_(std::make_unique<Private>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  d_->widget = new QVTKOpenGLNativeWidget(this);
  d_->widget->setRenderWindow(d_->window);
  d_->window->AddRenderer(d_->renderer);
  // The scenes' default background (SceneBuilder), also before any scene is shown: an empty
  // view is not black.
  d_->renderer->SetBackground(1.0, 1.0, 1.0);
  d_->own_camera = d_->renderer->GetActiveCamera();
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  d_->window->GetInteractor()->SetInteractorStyle(style);
  layout->addWidget(d_->widget);

  vtkNew<vtkCallbackCommand> on_interaction;
  on_interaction->SetClientData(this);
  on_interaction->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* view = static_cast<SceneView*>(client);
    view->d_->auto_fit = false;  // the user's camera is kept from now on
    emit view->cameraInteraction();
  });
  d_->window->GetInteractor()->AddObserver(vtkCommand::InteractionEvent, on_interaction);
  vtkNew<vtkCallbackCommand> on_start;
  on_start->SetClientData(this);
  on_start->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<SceneView*>(client)->beginInteraction();
  });
  d_->window->GetInteractor()->AddObserver(vtkCommand::StartInteractionEvent, on_start);
  vtkNew<vtkCallbackCommand> on_end;
  on_end->SetClientData(this);
  on_end->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<SceneView*>(client)->endInteraction();
  });
  d_->window->GetInteractor()->AddObserver(vtkCommand::EndInteractionEvent, on_end);
  d_->window->GetInteractor()->AddObserver(vtkCommand::MouseWheelForwardEvent, on_interaction,
                                           -1.0f);
  d_->window->GetInteractor()->AddObserver(vtkCommand::MouseWheelBackwardEvent, on_interaction,
                                           -1.0f);
}

SceneView::~SceneView() = default;

void SceneView::showScene(const SceneSpec& spec, bool refit) {
  spec_ = spec;
  for (VoxelLayer& layer : spec_.voxels)
    layer.level_of_detail = lod_enabled_;
  coarse_shown_ = false;
  d_->renderer->RemoveAllViewProps();
  const SceneBuilder builder;
  const int w = std::max(1, d_->widget->width());
  const int h = std::max(1, d_->widget->height());
  vtkSmartPointer<vtkCamera> camera = d_->renderer->GetActiveCamera();
  vtkNew<vtkCamera> saved;
  saved->DeepCopy(camera);
  const SceneSummary summary = builder.populate(*d_->renderer, spec_, w, h, &d_->cache);
  for (const auto& entry : overlays_)
    addOverlayProps(entry.first);
  points_ = summary.points;
  d_->bounds = summary.bounds;
  d_->view_box = summary.view_box;
  d_->scalar_bar_share = summary.scalar_bar_share;
  // A scene without data (a map file alone leaves the cloud view empty) never moves the camera,
  // which linked views share.
  if ((fitted_ && !refit) || summary.bounds.isEmpty()) {
    camera->DeepCopy(saved);
    d_->renderer->ResetCameraClippingRange();
  } else {
    d_->fit_preset = spec_.camera;
    d_->fit_box = summary.view_box;
    d_->auto_fit = !spec_.view.has_value();
  }
  fitted_ = fitted_ || !summary.bounds.isEmpty();
  render();
}

void SceneView::setOverlay(const std::string& name, const SceneSpec& overlay) {
  for (const auto& prop : d_->overlay_props[name])
    d_->renderer->RemoveViewProp(prop);
  d_->overlay_props.erase(name);
  if (isEmpty(overlay)) {
    overlays_.erase(name);
  } else {
    SceneSpec bare = overlay;
    bare.title.clear();
    bare.show_axes = false;
    bare.show_scalar_bar = false;
    overlays_[name] = std::move(bare);
    addOverlayProps(name);
  }
  render();
}

SceneSpec SceneView::overlay(const std::string& name) const {
  const auto it = overlays_.find(name);
  return it == overlays_.end() ? SceneSpec{} : it->second;
}

void SceneView::addOverlayProps(const std::string& name) {
  // Built in a scratch renderer, then moved over: the view's camera and background stay as
  // they are, and the overlay's props are known for removing them later.
  vtkNew<vtkRenderer> scratch;
  const SceneBuilder builder;
  builder.populate(*scratch, overlays_.at(name), std::max(1, d_->widget->width()),
                   std::max(1, d_->widget->height()));
  auto& props = d_->overlay_props[name];
  props.clear();
  vtkPropCollection* collection = scratch->GetViewProps();
  collection->InitTraversal();
  while (vtkProp* prop = collection->GetNextProp())
    props.emplace_back(prop);
  for (const auto& prop : props) {
    scratch->RemoveViewProp(prop);
    d_->renderer->AddViewProp(prop);
  }
}

void SceneView::setCameraPreset(CameraPreset preset) {
  fitCameraTo(preset, d_->bounds);
}

Aabb SceneView::dataBounds() const {
  return d_->view_box;
}

void SceneView::fitCameraTo(CameraPreset preset, const Aabb& bounds) {
  if (bounds.isEmpty())
    return;
  const double aspect =
      static_cast<double>(std::max(1, d_->widget->width())) / std::max(1, d_->widget->height());
  // As the scene builder fits: the scalar bar's part of the view is kept free.
  fitSceneCamera(*d_->renderer->GetActiveCamera(), viewDirection(preset), viewUp(preset), bounds,
                 aspect, d_->scalar_bar_share, false);
  d_->renderer->ResetCameraClippingRange();
  render();
  emit cameraInteraction();
  d_->fit_preset = preset;
  d_->fit_box = bounds;
  d_->auto_fit = true;
}

void SceneView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // A fit is for one aspect ratio: while the user has not moved the camera, a new size (the
  // window laid out, a dock resized) gets the same fit again. A view that uses another view's
  // camera leaves that to the other.
  if (d_->auto_fit && d_->renderer->GetActiveCamera() == d_->own_camera.GetPointer())
    fitCameraTo(d_->fit_preset, d_->fit_box);
}

void SceneView::shareCamera(SceneView* other) {
  if (other) {
    d_->renderer->SetActiveCamera(other->d_->renderer->GetActiveCamera());
  } else {
    vtkNew<vtkCamera> copy;
    copy->DeepCopy(d_->renderer->GetActiveCamera());
    d_->own_camera = copy;
    d_->renderer->SetActiveCamera(copy);
  }
  render();
}

vtkRenderer* SceneView::renderer() const {
  return d_->renderer;
}

vtkRenderWindowInteractor* SceneView::interactor() const {
  return d_->window->GetInteractor();
}

void SceneView::render() {
  d_->renderer->ResetCameraClippingRange();
  if (coarse_shown_) {
    d_->widget->renderWindow()->Render();
  } else {
    // Still frames are timed to the end of drawing (software OpenGL draws asynchronously).
    QElapsedTimer timer;
    timer.start();
    d_->widget->renderWindow()->Render();
    d_->window->WaitForCompletion();
    last_still_ms_ = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  }
  d_->widget->update();
}

void SceneView::setLevelOfDetail(bool enabled, double budget_ms) {
  lod_budget_ms_ = budget_ms;
  if (enabled == lod_enabled_)
    return;
  lod_enabled_ = enabled;
  showScene(spec_, false);
}

void SceneView::beginInteraction() {
  if (!lod_enabled_ || coarse_shown_ || last_still_ms_ <= lod_budget_ms_)
    return;
  coarse_shown_ = selectCoarseDetail(*d_->renderer, true) > 0;
}

void SceneView::endInteraction() {
  if (!coarse_shown_)
    return;
  selectCoarseDetail(*d_->renderer, false);
  coarse_shown_ = false;
  render();
}

QImage SceneView::grabImage(double scale) {
  render();
  QImage image = d_->widget->grabFramebuffer();
  if (scale != 1.0 && !image.isNull()) {
    image = image.scaled(image.size() * scale, Qt::KeepAspectRatio, Qt::SmoothTransformation);
  }
  return image;
}

}  // namespace pvgrid::widgets
