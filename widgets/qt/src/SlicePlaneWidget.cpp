#include "pvgrid/widgets/SlicePlaneWidget.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkImplicitPlaneWidget2.h>
#include <vtkNew.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "pvgrid/widgets/SceneView.h"

namespace pvgrid::widgets {
namespace {

/// Priority of the clipping-range observer: above the widgets' default of 0.5.
constexpr float kBeforeWidgets = 1.0f;

}  // namespace

struct SlicePlaneWidget::Private {
  vtkSmartPointer<vtkRenderer> renderer;
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkImplicitPlaneWidget2> widget;
  vtkNew<vtkImplicitPlaneRepresentation> representation;
  vtkNew<vtkCallbackCommand> on_interaction;
  vtkNew<vtkCallbackCommand> on_render;
  vtkNew<vtkCallbackCommand> on_pointer;
  bool visible = false;
};

SlicePlaneWidget::SlicePlaneWidget(SceneView& view, QObject* parent)
    : QObject(parent), d_(std::make_unique<Private>()) {
  d_->renderer = view.renderer();
  d_->window = view.renderer()->GetRenderWindow();
  d_->interactor = view.interactor();
  vtkImplicitPlaneRepresentation* rep = d_->representation;
  rep->SetPlaceFactor(1.0);
  rep->SetOutlineTranslation(false);  // the outline is the map's bounds: it stays
  rep->SetScaleEnabled(false);
  rep->SetOutsideBounds(false);
  rep->SetConstrainToWidgetBounds(true);
  rep->SetTubing(false);
  rep->GetPlaneProperty()->SetOpacity(0.15);
  rep->GetSelectedPlaneProperty()->SetOpacity(0.25);
  d_->widget->SetRepresentation(rep);
  d_->widget->SetInteractor(d_->interactor);
  d_->widget->SetCurrentRenderer(d_->renderer);

  d_->on_interaction->SetClientData(this);
  d_->on_interaction->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* self = static_cast<SlicePlaneWidget*>(client);
    emit self->planeMoved(self->plane());
  });
  d_->widget->AddObserver(vtkCommand::InteractionEvent, d_->on_interaction);

  // SceneView::showScene removes every prop of its renderer: the representation is put back
  // before the next frame while the widget is shown.
  d_->on_render->SetClientData(d_.get());
  d_->on_render->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* d = static_cast<Private*>(client);
    if (d->visible && !d->renderer->HasViewProp(d->representation))
      d->renderer->AddViewProp(d->representation);
  });
  d_->window->AddObserver(vtkCommand::StartEvent, d_->on_render);

  // The map view shares its camera with the cloud view, whose last render leaves the camera's
  // clipping range fitted to the cloud view's props: the widget's picking (hover and press)
  // would miss the parts of the plane outside that range. Fitted to this view first.
  d_->on_pointer->SetClientData(d_.get());
  d_->on_pointer->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* d = static_cast<Private*>(client);
    if (d->visible)
      d->renderer->ResetCameraClippingRange();
  });
  for (const unsigned long event :
       {vtkCommand::MouseMoveEvent, vtkCommand::LeftButtonPressEvent,
        vtkCommand::MiddleButtonPressEvent, vtkCommand::RightButtonPressEvent}) {
    d_->interactor->AddObserver(event, d_->on_pointer, kBeforeWidgets);
  }
}

SlicePlaneWidget::~SlicePlaneWidget() {
  d_->window->RemoveObserver(d_->on_render);
  d_->interactor->RemoveObserver(d_->on_pointer);
  d_->widget->RemoveObserver(d_->on_interaction);
  d_->widget->Off();
}

void SlicePlaneWidget::placeOn(const Aabb& box) {
  if (box.isEmpty())
    return;
  const SlicePlane current = plane();
  box_ = box;
  double bounds[6] = {box.min.x(), box.max.x(), box.min.y(), box.max.y(), box.min.z(), box.max.z()};
  d_->representation->PlaceWidget(bounds);
  setPlane(current);
}

void SlicePlaneWidget::setPlane(const SlicePlane& plane) {
  const Eigen::Vector3d n = plane.normal.normalized();
  Eigen::Vector3d origin = plane.point;
  if (!box_.isEmpty() && !box_.contains(origin)) {
    const Eigen::Vector3d c = 0.5 * (box_.min + box_.max);
    origin = c - (c - plane.point).dot(n) * n;
  }
  d_->representation->SetNormal(n.x(), n.y(), n.z());
  d_->representation->SetOrigin(origin.x(), origin.y(), origin.z());
}

SlicePlane SlicePlaneWidget::plane() const {
  SlicePlane p;
  double origin[3];
  double normal[3];
  d_->representation->GetOrigin(origin);
  d_->representation->GetNormal(normal);
  p.point = {origin[0], origin[1], origin[2]};
  p.normal = Eigen::Vector3d(normal[0], normal[1], normal[2]).normalized();
  return p;
}

void SlicePlaneWidget::setVisible(bool visible) {
  if (visible == d_->visible)
    return;
  d_->visible = visible;
  d_->widget->SetEnabled(visible);
}

bool SlicePlaneWidget::isVisible() const {
  return d_->visible;
}

void SlicePlaneWidget::setPlaneOpacity(double opacity) {
  d_->representation->GetPlaneProperty()->SetOpacity(opacity);
}

}  // namespace pvgrid::widgets
