// The menu layer of ExportActions (ExportActions.h): file dialogs, the scale of screenshots,
// progress while an export runs and the dialog of a failed one. The entry points it calls are
// what tests call.

#include <QFileDialog>
#include <QInputDialog>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>
#include <QStatusBar>

#include <cmath>

#include "pvgrid/widgets/ExportActions.h"
#include "pvgrid/widgets/ScreenshotAction.h"

namespace pvgrid::widgets {

void ExportActions::askAndRun(const QString& title, const QString& name, const QString& filter,
                              const std::function<bool(const QString&)>& run) {
  const QString path = QFileDialog::getSaveFileName(&window_, title, name, filter);
  if (!path.isEmpty())
    run(path);
}

void ExportActions::askAndScreenshot(const QString& title, const QString& name,
                                     const std::function<bool(const QString&, double)>& run) {
  const QString path =
      QFileDialog::getSaveFileName(&window_, title, name, tr("PNG images (*.png)"));
  if (path.isEmpty())
    return;
  bool ok = false;
  const double scale = QInputDialog::getDouble(
      &window_, title, tr("Scale (the 3D views are rendered again at this resolution):"), 1.0, 0.1,
      kMaxScreenshotScale, 2, &ok);
  if (ok)
    run(path, scale);
}

void ExportActions::addTo(QMenu* menu) {
  QMenu* out = menu->addMenu(tr("E&xport"));
  out->addAction(tr("Screenshot of the &cloud view..."), this, [this] {
    askAndScreenshot(tr("Screenshot of the cloud view"), "cloud-view.png",
                     [this](const QString& p, double s) { return saveCloudViewScreenshot(p, s); });
  });
  out->addAction(tr("Screenshot of the &map view..."), this, [this] {
    askAndScreenshot(tr("Screenshot of the map view"), "map-view.png",
                     [this](const QString& p, double s) { return saveMapViewScreenshot(p, s); });
  });
  out->addAction(tr("Screenshot of the &window..."), this, [this] {
    askAndScreenshot(tr("Screenshot of the window"), "pvgrid.png",
                     [this](const QString& p, double s) { return saveWindowScreenshot(p, s); });
  });
  out->addSeparator();
  out->addAction(tr("M&esh of the shown cells..."), this, [this] {
    askAndRun(tr("Export mesh"), "map.ply", tr("Meshes (*.ply *.stl *.obj *.gltf *.glb)"),
              [this](const QString& p) { return exportMesh(p); });
  });
  out->addAction(tr("Dense &volume (ParaView)..."), this, [this] {
    askAndRun(tr("Export volume"), "map.vti", tr("VTK images (*.vti)"),
              [this](const QString& p) { return exportVolume(p); });
  });
  out->addAction(tr("This stop's c&loud..."), this, [this] {
    askAndRun(tr("Export cloud"), "stop.ply", tr("Point clouds (*.pcd *.ply *.xyz)"),
              [this](const QString& p) { return exportCloud(p); });
  });
  out->addAction(tr("M&ap file..."), this, [this] {
    askAndRun(tr("Export map"), "map.pvg", tr("Maps (*.pvg *.bt *.ot)"),
              [this](const QString& p) { return exportMap(p); });
  });
  out->addAction(tr("Shown cells as CS&V..."), this, [this] {
    askAndRun(tr("Export cells"), "cells.csv", tr("CSV files (*.csv)"),
              [this](const QString& p) { return exportCells(p); });
  });
  out->addSeparator();
  out->addAction(tr("Evaluation &report..."), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(&window_, tr("Report folder"));
    if (!dir.isEmpty())
      exportReport(dir);
  });

  connect(this, &ExportActions::exportStarted, this, [this](const QString&, const QString& path) {
    if (!progress_dialog_) {
      progress_dialog_ = new QProgressDialog(&window_);
      progress_dialog_->setWindowTitle(tr("Export"));
      progress_dialog_->setCancelButton(nullptr);
      progress_dialog_->setMinimumDuration(300);
      progress_dialog_->setRange(0, 100);
      progress_dialog_->setWindowModality(Qt::NonModal);
    }
    progress_dialog_->setLabelText(tr("Writing %1...").arg(path));
    progress_dialog_->setValue(0);
  });
  connect(this, &ExportActions::progressChanged, this, [this](double fraction, const QString&) {
    if (progress_dialog_ && isBusy())
      progress_dialog_->setValue(static_cast<int>(std::lround(99.0 * fraction)));
  });
  const auto done = [this] {
    if (progress_dialog_ && !isBusy())
      progress_dialog_->reset();
  };
  connect(this, &ExportActions::exportFinished, this,
          [this, done](const QString&, const QString& s) {
            done();
            if (auto* main = qobject_cast<QMainWindow*>(&window_))
              main->statusBar()->showMessage(s, 8000);
          });
  connect(this, &ExportActions::exportFailed, this, [this, done](const QString&, const QString& m) {
    done();
    QMessageBox::critical(&window_, tr("Export failed"), m);
  });
}

}  // namespace pvgrid::widgets
