#pragma once
/// \file MainWindow.h
/// The workbench's main window: assembles the session, the views, the panels and the actions;
/// holds no logic of its own beyond wiring them.

#include <QMainWindow>

namespace pvgrid::widgets {
class OpenAction;
class RegistrationPanel;
class ThresholdPanel;
class SideBySideView;
class StepperPanel;
class WorkbenchSession;
}  // namespace pvgrid::widgets

class QLabel;
class QMenu;

namespace pvgrid::workbench {

/// The pvgrid-workbench window.
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// The open session.
  widgets::WorkbenchSession& session() const { return *session_; }
  /// The central side-by-side view.
  widgets::SideBySideView& views() const { return *views_; }
  /// The stepper.
  widgets::StepperPanel& stepper() const { return *stepper_; }
  /// The open action (entry points for scripted starts and tests).
  widgets::OpenAction& openAction() const { return *open_; }
  /// The threshold panel.
  widgets::ThresholdPanel& thresholdPanel() const { return *threshold_; }
  /// The registration options panel.
  widgets::RegistrationPanel& registrationPanel() const { return *registration_; }
  /// Hides (or shows again) the top of the map and the clouds: a room's ceiling.
  void setCeilingHidden(bool hidden);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildMenus();
  void addDock(QWidget* panel, const QString& title, const char* name, Qt::DockWidgetArea area);
  void refreshRecentMenu();
  void refreshStatus();
  void showAbout();

  widgets::WorkbenchSession* session_ = nullptr;
  widgets::SideBySideView* views_ = nullptr;
  widgets::StepperPanel* stepper_ = nullptr;
  widgets::OpenAction* open_ = nullptr;
  widgets::ThresholdPanel* threshold_ = nullptr;
  widgets::RegistrationPanel* registration_ = nullptr;
  QMenu* panels_menu_ = nullptr;
  bool ceiling_hidden_ = false;
  QMenu* recent_menu_ = nullptr;
  QLabel* status_step_ = nullptr;
  QLabel* status_points_ = nullptr;
};

}  // namespace pvgrid::workbench
