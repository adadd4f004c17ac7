#pragma once
/// \file StepperPanel.h
/// The registration timeline: first / previous / next / last / play with a speed, and a slider
/// to scrub through the steps of the session.

#include <QWidget>

class QLabel;
class QSlider;
class QSpinBox;
class QTimer;
class QToolButton;

namespace pvgrid::widgets {

class WorkbenchSession;

/// Steps the session's current step; follows it when something else changes the step.
class StepperPanel : public QWidget {
  Q_OBJECT
 public:
  explicit StepperPanel(WorkbenchSession& session, QWidget* parent = nullptr);

  /// Entry points (also bound to the buttons and keyboard shortcuts).
  void first();
  /// Goes one step back.
  void previous();
  /// Goes one step forward.
  void next();
  /// Goes to the last step.
  void last();
  /// Starts or stops playing (one step per 1000 / speed ms, stopping at the last step).
  void setPlaying(bool playing);
  /// True while playing.
  bool isPlaying() const;
  /// Steps per second while playing.
  void setSpeed(int steps_per_second);

 private:
  void refresh();

  WorkbenchSession& session_;
  QSlider* slider_ = nullptr;
  QLabel* label_ = nullptr;
  QToolButton* play_ = nullptr;
  QSpinBox* speed_ = nullptr;
  QTimer* timer_ = nullptr;
};

}  // namespace pvgrid::widgets
