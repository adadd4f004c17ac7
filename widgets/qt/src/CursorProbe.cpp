#include "pvgrid/widgets/CursorProbe.h"

#include <QEvent>
#include <QMouseEvent>
#include <QPointer>
#include <QWidget>

#include <vector>

#include "pvgrid/widgets/SceneView.h"
#include "pvgrid/widgets/SideBySideView.h"
#include "pvgrid/widgets/ViewPicking.h"

namespace pvgrid::widgets {

struct CursorProbe::Private {
  /// One watched view: VTK's widget inside it (where the mouse events arrive) and its name.
  struct Watched {
    /// The SceneView, held as a QWidget: a QPointer<SceneView> downcasts on every read, also
    /// while the view is being destroyed (its children's ChildRemoved events pass the filter
    /// then; UBSan reports the downcast).
    QPointer<QWidget> view;
    QPointer<QWidget> target;
    QString name;
  };
  std::vector<Watched> views;
};

CursorProbe::CursorProbe(SideBySideView& views, QObject* parent)
    : QObject(parent), d_(std::make_unique<Private>()) {
  watch(views.cloudView(), tr("cloud"));
  watch(views.mapView(), tr("map"));
}

CursorProbe::~CursorProbe() {
  for (const auto& w : d_->views) {
    if (w.target)
      w.target->removeEventFilter(this);
  }
}

void CursorProbe::watch(SceneView& view, const QString& name) {
  Private::Watched w;
  w.view = &view;
  w.target = vtkWidgetOf(view);
  w.name = name;
  w.target->setMouseTracking(true);
  w.target->installEventFilter(this);
  d_->views.push_back(w);
}

bool CursorProbe::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::MouseMove && event->type() != QEvent::Leave)
    return false;
  for (const auto& w : d_->views) {
    if (w.target != watched || !w.view)
      continue;
    if (event->type() == QEvent::MouseMove) {
      const QPoint pixel = w.target->mapTo(w.view, static_cast<QMouseEvent*>(event)->pos());
      report(surfacePointAt(*static_cast<SceneView*>(w.view.data()), pixel), w.name);
    } else {
      report(std::nullopt, w.name);
    }
  }
  return false;
}

std::optional<Eigen::Vector3d> CursorProbe::probe(SceneView& view, const QPoint& view_pixel) {
  QString name;
  for (const auto& w : d_->views) {
    if (w.view.data() == static_cast<QWidget*>(&view))
      name = w.name;
  }
  const std::optional<Eigen::Vector3d> position = surfacePointAt(view, view_pixel);
  report(position, name);
  return position;
}

QString CursorProbe::textOf(const std::optional<Eigen::Vector3d>& position,
                            const QString& view_name) {
  if (!position)
    return {};
  return tr("%1: x %2  y %3  z %4 m")
      .arg(view_name)
      .arg(position->x(), 0, 'f', 3)
      .arg(position->y(), 0, 'f', 3)
      .arg(position->z(), 0, 'f', 3);
}

void CursorProbe::report(const std::optional<Eigen::Vector3d>& position, const QString& name) {
  position_ = position;
  emit positionChanged(position.has_value(), position.value_or(Eigen::Vector3d::Zero()));
  const QString text = textOf(position, name);
  if (text != text_) {
    text_ = text;
    emit textChanged(text_);
  }
}

}  // namespace pvgrid::widgets
