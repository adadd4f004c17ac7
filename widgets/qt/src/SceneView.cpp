#include "pvgrid/widgets/SceneView.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <QVBoxLayout>

#include "pvgrid/scene/vtk/Camera.h"
#include "pvgrid/scene/vtk/SceneBuilder.h"

namespace pvgrid::widgets {

struct SceneView::Private {
  QVTKOpenGLNativeWidget* widget = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkSmartPointer<vtkCamera> own_camera;
  Aabb bounds;
};

SceneView::SceneView(QWidget* parent) : QWidget(parent), d_(std::make_unique<Private>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  d_->widget = new QVTKOpenGLNativeWidget(this);
  d_->widget->setRenderWindow(d_->window);
  d_->window->AddRenderer(d_->renderer);
  d_->own_camera = d_->renderer->GetActiveCamera();
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  d_->window->GetInteractor()->SetInteractorStyle(style);
  layout->addWidget(d_->widget);

  vtkNew<vtkCallbackCommand> on_interaction;
  on_interaction->SetClientData(this);
  on_interaction->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    emit static_cast<SceneView*>(client)->cameraInteraction();
  });
  d_->window->GetInteractor()->AddObserver(vtkCommand::InteractionEvent, on_interaction);
  d_->window->GetInteractor()->AddObserver(vtkCommand::MouseWheelForwardEvent, on_interaction,
                                           -1.0f);
  d_->window->GetInteractor()->AddObserver(vtkCommand::MouseWheelBackwardEvent, on_interaction,
                                           -1.0f);
}

SceneView::~SceneView() = default;

void SceneView::showScene(const SceneSpec& spec, bool refit) {
  spec_ = spec;
  d_->renderer->RemoveAllViewProps();
  const SceneBuilder builder;
  const int w = std::max(1, d_->widget->width());
  const int h = std::max(1, d_->widget->height());
  vtkSmartPointer<vtkCamera> camera = d_->renderer->GetActiveCamera();
  vtkNew<vtkCamera> saved;
  saved->DeepCopy(camera);
  const SceneSummary summary = builder.populate(*d_->renderer, spec, w, h);
  points_ = summary.points;
  d_->bounds = summary.bounds;
  if (fitted_ && !refit) {
    camera->DeepCopy(saved);
    d_->renderer->ResetCameraClippingRange();
  }
  fitted_ = fitted_ || !summary.bounds.isEmpty();
  render();
}

void SceneView::setCameraPreset(CameraPreset preset) {
  if (d_->bounds.isEmpty())
    return;
  const double aspect =
      static_cast<double>(std::max(1, d_->widget->width())) / std::max(1, d_->widget->height());
  fitCamera(*d_->renderer->GetActiveCamera(), preset, d_->bounds, aspect);
  d_->renderer->ResetCameraClippingRange();
  render();
  emit cameraInteraction();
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

void SceneView::render() {
  d_->renderer->ResetCameraClippingRange();
  d_->widget->renderWindow()->Render();
  d_->widget->update();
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
