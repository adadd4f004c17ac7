#include "ValueBoxes.h"

#include <QAbstractSpinBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QObject>

namespace pvgrid::widgets {
namespace {

/// Drops wheel events of a box without the focus, so that they scroll the panel instead.
class WheelGuard : public QObject {
 public:
  using QObject::QObject;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Wheel) {
      auto* box = qobject_cast<QAbstractSpinBox*>(watched);
      if (box && !box->hasFocus()) {
        event->ignore();
        return true;
      }
    }
    return QObject::eventFilter(watched, event);
  }
};

}  // namespace

void guardValueBox(QAbstractSpinBox* box) {
  box->setKeyboardTracking(false);
  box->setFocusPolicy(Qt::StrongFocus);
  box->installEventFilter(new WheelGuard(box));
  // Enter takes the value and gives the keys back to the window: the step and view shortcuts
  // (Home, End, comma, period, digits) would otherwise keep editing the box.
  QObject::connect(box, &QAbstractSpinBox::editingFinished, box, [box] {
    if (box->hasFocus())
      box->clearFocus();
  });
}

QDoubleSpinBox* valueBox(QWidget* parent, double min, double max, int decimals, double step,
                         const QString& tip) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(min, max);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  if (!tip.isEmpty())
    box->setToolTip(tip);
  guardValueBox(box);
  return box;
}

}  // namespace pvgrid::widgets
