#pragma once
/// \file ValueBoxes.h
/// The panels' number boxes, made one way: a value is taken when the user presses Enter, leaves
/// the box or steps it (not at every keystroke, which rewrote the text being typed); Enter also
/// gives up the focus, so the window's single-key shortcuts work again; and the mouse wheel
/// changes a box only when it has the focus (scrolling a panel leaves its values alone).
/// Private to pvgrid_widgets.

#include <QString>

class QAbstractSpinBox;
class QDoubleSpinBox;
class QWidget;

namespace pvgrid::widgets {

/// Gives `box` the behaviour above.
void guardValueBox(QAbstractSpinBox* box);

/// A guarded QDoubleSpinBox over [min, max] with `decimals` and `step`, and tooltip `tip`.
QDoubleSpinBox* valueBox(QWidget* parent, double min, double max, int decimals, double step,
                         const QString& tip = {});

}  // namespace pvgrid::widgets
