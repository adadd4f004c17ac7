#pragma once
/// \file GuiInput.h
/// Mouse input for the workbench's QtTest executables that never touches the display's pointer.
///
/// QTest::mouseMove(QWidget*, ...) in Qt 5 does not send an event: it calls QCursor::setPos and
/// waits for the X server to report the motion. The GUI tests run two at a time on one Xvfb
/// display, so the other test's window may be under the pointer, the motion may arrive as a
/// leave event, or the other test may move the pointer again before the event is read. A test
/// that needs a move sends it straight to the widget, as QTest's press and release do.

#include <QApplication>
#include <QMouseEvent>
#include <QPoint>
#include <QWidget>

namespace pvgrid::test {

/// Delivers a mouse move to `widget` at its local position `pos` with `buttons` held, at once
/// and without moving the shared pointer.
inline void sendMouseMove(QWidget* widget, const QPoint& pos,
                          Qt::MouseButtons buttons = Qt::NoButton) {
  QMouseEvent event(QEvent::MouseMove, pos, widget->mapToGlobal(pos), Qt::NoButton, buttons,
                    Qt::NoModifier);
  QApplication::sendEvent(widget, &event);
}

}  // namespace pvgrid::test
