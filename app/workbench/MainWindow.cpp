#include "MainWindow.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTimer>

#include <tuple>

#include <vtkVersion.h>

#include "pvgrid/Version.h"
#include "pvgrid/analysis/Ceiling.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/scene/ColorMap.h"
#include "pvgrid/widgets/CellPickPanel.h"
#include "pvgrid/widgets/CursorProbe.h"
#include "pvgrid/widgets/ExportActions.h"
#include "pvgrid/widgets/MapLayersPanel.h"
#include "pvgrid/widgets/OpenAction.h"
#include "pvgrid/widgets/PlotsPanel.h"
#include "pvgrid/widgets/PosesPanel.h"
#include "pvgrid/widgets/RegistrationPanel.h"
#include "pvgrid/widgets/SceneView.h"
#include "pvgrid/widgets/SideBySideView.h"
#include "pvgrid/widgets/SlicePanel.h"
#include "pvgrid/widgets/SliceView2D.h"
#include "pvgrid/widgets/StepperPanel.h"
#include "pvgrid/widgets/ThresholdPanel.h"
#include "pvgrid/widgets/WorkbenchSession.h"

namespace pvgrid::workbench {

using namespace pvgrid::widgets;

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("pvgrid workbench"));
  setAcceptDrops(true);
  session_ = new WorkbenchSession(this);
  views_ = new SideBySideView(*session_, this);
  setCentralWidget(views_);

  panels_menu_ = new QMenu(tr("&Panels"), this);
  stepper_ = new StepperPanel(*session_, this);
  QDockWidget* stepper_dock =
      addDock(stepper_, tr("Registration steps"), "stepperDock", Qt::BottomDockWidgetArea);
  threshold_ = new ThresholdPanel(*session_, *views_, this);
  QDockWidget* inspect =
      addDock(threshold_, tr("Threshold"), "thresholdDock", Qt::RightDockWidgetArea);
  registration_ = new RegistrationPanel(*session_, this);
  QDockWidget* run =
      addDock(registration_, tr("Registration"), "registrationDock", Qt::RightDockWidgetArea);
  slice_view_ = new SliceView2D(this);  // the slice panel draws into it
  slice_ = new SlicePanel(*session_, *views_, *slice_view_, this);
  QDockWidget* slice_view_dock =
      addDock(slice_view_, tr("Slice view"), "sliceViewDock", Qt::BottomDockWidgetArea);
  pick_ = new CellPickPanel(*session_, *views_, this);
  layers_ = new MapLayersPanel(*session_, *views_, this);
  connect(pick_, &CellPickPanel::cellPicked, layers_, &MapLayersPanel::setPickedCell);
  QDockWidget* poses_dock = addDock(poses_ = new PosesPanel(*session_, this), tr("Poses"),
                                    "posesDock", Qt::BottomDockWidgetArea);

  plots_ = new PlotsPanel(*session_, this);
  // Two tabbed groups on the right: looking at the map, and running the registration.
  for (const auto& [panel, title, name] :
       {std::tuple<QWidget*, QString, const char*>{slice_, tr("Slice"), "sliceDock"},
        {pick_, tr("Pick a cell"), "pickDock"},
        {layers_, tr("Map layers"), "mapLayersDock"}}) {
    tabifyDockWidget(inspect, addDock(panel, title, name, Qt::RightDockWidgetArea));
  }
  tabifyDockWidget(run, addDock(plots_, tr("Plots"), "plotsDock", Qt::RightDockWidgetArea));
  inspect->raise();
  run->raise();

  open_ = new OpenAction(*session_, this);
  status_step_ = new QLabel(this);
  status_points_ = new QLabel(this);
  statusBar()->addWidget(status_step_);
  statusBar()->addPermanentWidget(status_points_);
  auto* cursor = new QLabel(this);  // The surface point under the mouse, in either view.
  statusBar()->addWidget(cursor);
  connect(new CursorProbe(*views_, this), &CursorProbe::textChanged, cursor, &QLabel::setText);
  // A reading belongs to the scene under the mouse: a new step (from the keyboard) clears it.
  connect(session_, &WorkbenchSession::stepChanged, cursor, &QLabel::clear);
  // The views redraw on every step change and on threshold and height changes.
  connect(views_, &SideBySideView::shown, this, &MainWindow::refreshStatus);
  connect(session_, &WorkbenchSession::stepCompleted, this, [this] {
    if (ceiling_hidden_)
      setCeilingHidden(true);
  });
  connect(session_, &WorkbenchSession::datasetChanged, this, [this] {
    setWindowTitle(tr("%1 - pvgrid workbench").arg(QFileInfo(session_->path()).fileName()));
    refreshRecentMenu();
  });

  buildMenus();
  try {
    // The colour map of the last session (viridis at first).
    views_->setColorMap(
        parseColorMap(QSettings().value("view/colorMap", "viridis").toString().toStdString()));
  } catch (const std::exception&) {
  }
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  if (!restoreState(settings.value("window/state").toByteArray())) {
    // First start: the pose table has the most columns, so it gets the largest share of the
    // bottom row (once the window is laid out; the user's own layout is kept after that).
    QTimer::singleShot(0, this, [this, stepper_dock, slice_view_dock, poses_dock] {
      resizeDocks({stepper_dock, slice_view_dock, poses_dock}, {5, 3, 6}, Qt::Horizontal);
      resizeDocks({poses_dock}, {height() / 4}, Qt::Vertical);  // the 3D views keep the most
    });
  }
  refreshStatus();
}

MainWindow::~MainWindow() = default;

QDockWidget* MainWindow::addDock(QWidget* panel, const QString& title, const char* name,
                                 Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(name);
  if (area == Qt::RightDockWidgetArea) {
    // The right column stacks two tab groups of tall panels: in a scroll area a panel can be
    // made smaller than its layout's minimum (scroll bars then), so the column never holds the
    // window above a small screen's height.
    auto* scroll = new QScrollArea(dock);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(panel);
    dock->setWidget(scroll);
  } else {
    dock->setWidget(panel);
  }
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                    QDockWidget::DockWidgetClosable);
  addDockWidget(area, dock);
  panels_menu_->addAction(dock->toggleViewAction());
  return dock;
}

void MainWindow::setColorMap(ColorMapName map, bool remember) {
  views_->setColorMap(map);
  if (remember)
    QSettings().setValue("view/colorMap", QString::fromLatin1(colorMapName(map)));
}

void MainWindow::setCeilingHidden(bool hidden) {
  ceiling_hidden_ = hidden;
  std::optional<double> max_z;
  const int last = session_->completedSteps() - 1;
  if (hidden && last >= 0) {
    // The registered map's ceiling (its top large layer of occupied cells), seen from above.
    max_z = ceilingCut(*session_->mapAfter(last));
    if (!max_z)
      statusBar()->showMessage(tr("Hide the ceiling: this map has no ceiling (no large layer "
                                  "of occupied cells at the top)"),
                               8000);
  }
  views_->setMaxHeight(max_z);
}
void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open..."), open_, &OpenAction::chooseAndOpen, QKeySequence::Open);
  file->addAction(tr("Open &folder..."), open_, &OpenAction::chooseFolderAndOpen,
                  QKeySequence(tr("Ctrl+Shift+O")));
  recent_menu_ = file->addMenu(tr("Open &recent"));
  refreshRecentMenu();
  file->addSeparator();
  (new ExportActions(*session_, *views_, *this, this))->addTo(file);
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  const std::pair<const char*, CameraPreset> presets[] = {{"&Top", CameraPreset::Top},
                                                          {"&Front", CameraPreset::Front},
                                                          {"&Side", CameraPreset::Side},
                                                          {"&Iso", CameraPreset::Iso}};
  int key = Qt::Key_1;
  for (const auto& [name, preset] : presets) {
    view->addAction(
        tr(name), this, [this, p = preset] { views_->setCameraPreset(p); }, QKeySequence(key++));
  }
  view->addSeparator();
  QAction* ceiling = view->addAction(tr("&Hide the ceiling"));
  ceiling->setCheckable(true);
  ceiling->setShortcut(QKeySequence(Qt::Key_H));
  connect(ceiling, &QAction::toggled, this, &MainWindow::setCeilingHidden);
  QMenu* colors = view->addMenu(tr("Colour &map"));
  auto* color_group = new QActionGroup(colors);
  for (const ColorMapName map : allColorMaps()) {
    QAction* action = colors->addAction(QString::fromLatin1(colorMapName(map)));
    action->setCheckable(true);
    action->setData(static_cast<int>(map));
    color_group->addAction(action);
    connect(action, &QAction::triggered, this, [this, map] { setColorMap(map); });
  }
  connect(views_, &SideBySideView::colorMapChanged, colors, [color_group](ColorMapName map) {
    for (QAction* action : color_group->actions())
      action->setChecked(action->data().toInt() == static_cast<int>(map));
  });
  color_group->actions().front()->setChecked(true);
  QAction* link = view->addAction(tr("&Link cameras"));
  link->setCheckable(true);
  link->setChecked(true);
  connect(link, &QAction::toggled, views_, &SideBySideView::setCamerasLinked);
  QAction* smooth = view->addAction(tr("Smooth &edges (multisampling; after a restart)"));
  smooth->setCheckable(true);
  smooth->setChecked(QSurfaceFormat::defaultFormat().samples() > 0);
  connect(smooth, &QAction::toggled, this,
          [](bool on) { QSettings().setValue("view/antialiasing", on); });

  QMenu* step = menuBar()->addMenu(tr("&Step"));
  step->addAction(tr("&First"), stepper_, &StepperPanel::first, QKeySequence(Qt::Key_Home));
  step->addAction(tr("&Previous"), stepper_, &StepperPanel::previous, QKeySequence(Qt::Key_Comma));
  step->addAction(tr("&Next"), stepper_, &StepperPanel::next, QKeySequence(Qt::Key_Period));
  step->addAction(tr("&Last"), stepper_, &StepperPanel::last, QKeySequence(Qt::Key_End));
  step->addAction(
      tr("P&lay / pause"), this, [this] { stepper_->setPlaying(!stepper_->isPlaying()); },
      QKeySequence(Qt::Key_Space));

  menuBar()->addMenu(panels_menu_);
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About pvgrid"), this, &MainWindow::showAbout);
}

void MainWindow::refreshRecentMenu() {
  recent_menu_->clear();
  for (const QString& path : OpenAction::recentFiles()) {
    recent_menu_->addAction(path, this, [this, path] { open_->open(path); });
  }
  recent_menu_->setEnabled(!recent_menu_->isEmpty());
}

void MainWindow::refreshStatus() {
  const int n = session_->stepCount();
  status_step_->setText(n ? tr("step %1 of steps 0-%2").arg(session_->currentStep()).arg(n - 1)
                          : tr("nothing open: File > Open, or drop a dataset here"));
  const std::size_t points = views_->cloudView().pointCount();
  status_points_->setText(n ? (points == 1
                                   ? tr("1 point in this stop, %1 cells shown")
                                   : tr("%1 points in this stop, %2 cells shown").arg(points))
                                  .arg(views_->shownCellCount())
                            : QString());
}

void MainWindow::showAbout() {
  QMessageBox::about(
      this, tr("About pvgrid"),
      tr("<b>pvgrid %1</b><br>Probabilistic voxel grid maps from tilted 2D laser sweeps."
         "<br><br>Qt %2, VTK %3")
          .arg(pvgrid::version(), qVersion(), vtkVersion::GetVTKVersion()));
}

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls())
    event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile())
    open_->open(urls.front().toLocalFile());
}

}  // namespace pvgrid::workbench
