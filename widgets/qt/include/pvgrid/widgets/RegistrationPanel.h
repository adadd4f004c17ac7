#pragma once
/// \file RegistrationPanel.h
/// The registration options (filter, resolution, crisp/relaxed, hit, miss, clamping, tau,
/// epsilon) and "re-run from the current step", plus the run's progress and Cancel.

#include <QWidget>

#include "pvgrid/registration/RegistrationOptions.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTimer;

namespace pvgrid::widgets {

class WorkbenchSession;

/// Edits the session's RegistrationOptions and re-runs registration from the current step.
class RegistrationPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RegistrationPanel(WorkbenchSession& session, QWidget* parent = nullptr);

  /// The options as the panel shows them.
  RegistrationOptions options() const;
  /// Shows `options` in the panel (does not re-run).
  void setOptions(const RegistrationOptions& options);
  /// Entry point: applies the panel's options and re-runs from the current step.
  void rerunFromCurrentStep();
  /// Entry point: cancels the running registration.
  void cancel();

 private:
  void refreshState();

  WorkbenchSession& session_;
  QComboBox* filter_ = nullptr;
  QComboBox* mode_ = nullptr;
  QComboBox* method_ = nullptr;
  QDoubleSpinBox* resolution_ = nullptr;
  QDoubleSpinBox* hit_ = nullptr;
  QDoubleSpinBox* miss_ = nullptr;
  QDoubleSpinBox* clamp_min_ = nullptr;
  QDoubleSpinBox* clamp_max_ = nullptr;
  QDoubleSpinBox* tau_ = nullptr;
  QDoubleSpinBox* epsilon_ = nullptr;
  /// Odometry and measurement floors: metres and degrees.
  QDoubleSpinBox* odometry_floor_m_ = nullptr;
  QDoubleSpinBox* odometry_floor_deg_ = nullptr;
  QDoubleSpinBox* measurement_floor_m_ = nullptr;
  QDoubleSpinBox* measurement_floor_deg_ = nullptr;
  /// match_max_range, metres (0 = every hit).
  QDoubleSpinBox* match_range_ = nullptr;
  QPushButton* rerun_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* state_ = nullptr;
  QTimer* poll_ = nullptr;
  /// True while the fields show a map file's own options (nothing to register).
  bool showing_map_ = false;
};

}  // namespace pvgrid::widgets
