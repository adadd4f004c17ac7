#pragma once
/// \file MainWindow.h
/// The workbench's main window: assembles the session, the views, the panels and the actions;
/// holds no logic of its own beyond wiring them.

#include <QMainWindow>

#include "pvgrid/scene/ColorMap.h"

namespace pvgrid::widgets {
class CellPickPanel;
class MapLayersPanel;
class OpenAction;
class PlotsPanel;
class PosesPanel;
class RegistrationPanel;
class ThresholdPanel;
class SideBySideView;
class SlicePanel;
class SliceView2D;
class StepperPanel;
class WorkbenchSession;
}  // namespace pvgrid::widgets

class QDockWidget;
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
  /// The poses table and the plots of the steps.
  widgets::PosesPanel& posesPanel() const { return *poses_; }
  /// See posesPanel().
  widgets::PlotsPanel& plotsPanel() const { return *plots_; }
  /// The "Pick a cell" panel.
  widgets::CellPickPanel& pickPanel() const { return *pick_; }
  /// The map layers panel (arrows, streamlines, path, trajectory).
  widgets::MapLayersPanel& mapLayersPanel() const { return *layers_; }
  /// The slice panel (plane presets, offset, the plane widget in the map view).
  widgets::SlicePanel& slicePanel() const { return *slice_; }
  /// The 2D view of the slice.
  widgets::SliceView2D& sliceView() const { return *slice_view_; }
  /// Hides (or shows again) the top of the map and the clouds: a room's ceiling.
  void setCeilingHidden(bool hidden);
  /// Entry point of View > Colour map: both views, the slice and the arrows, remembered for
  /// the next session unless `remember` is false (`--colormap` lasts for its session only).
  void setColorMap(ColorMapName map, bool remember = true);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildMenus();
  QDockWidget* addDock(QWidget* panel, const QString& title, const char* name,
                       Qt::DockWidgetArea area);
  void refreshRecentMenu();
  void refreshStatus();
  void showAbout();

  widgets::WorkbenchSession* session_ = nullptr;
  widgets::SideBySideView* views_ = nullptr;
  widgets::StepperPanel* stepper_ = nullptr;
  widgets::OpenAction* open_ = nullptr;
  widgets::ThresholdPanel* threshold_ = nullptr;
  widgets::RegistrationPanel* registration_ = nullptr;
  widgets::PosesPanel* poses_ = nullptr;
  widgets::PlotsPanel* plots_ = nullptr;
  widgets::CellPickPanel* pick_ = nullptr;
  widgets::MapLayersPanel* layers_ = nullptr;
  widgets::SlicePanel* slice_ = nullptr;
  widgets::SliceView2D* slice_view_ = nullptr;
  QMenu* panels_menu_ = nullptr;
  bool ceiling_hidden_ = false;
  QMenu* recent_menu_ = nullptr;
  QLabel* status_step_ = nullptr;
  QLabel* status_points_ = nullptr;
};

}  // namespace pvgrid::workbench
