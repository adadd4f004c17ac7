#pragma once
/// \file ExportActions.h
/// The workbench's File > Export: screenshots (re-rendered at a scale), the map's mesh for the
/// current threshold, the dense volume, the current stop's cloud, the map file, the cell list and
/// the evaluation report of the session's steps. Every file export calls the same function as
/// `pvgrid export` / `pvgrid eval` (pvgrid/scene/ExportFiles.h, pvgrid/scene/Report.h) on a
/// worker thread with progress; the entry points take paths, file dialogs live only in addTo's
/// menu layer.

#include <QObject>
#include <QString>

#include <functional>
#include <string>

#include "pvgrid/Progress.h"

class QMenu;
class QProgressDialog;
class QThreadPool;
class QWidget;

namespace pvgrid::widgets {

class SceneView;
class SideBySideView;
class WorkbenchSession;

/// One entry point per export; results arrive as signals (exportFinished / exportFailed).
class ExportActions : public QObject {
  Q_OBJECT
 public:
  /// Exports what `session` holds, as `views` shows it; `window` is what the whole-window
  /// screenshot captures and the parent of the menu layer's dialogs.
  ExportActions(WorkbenchSession& session, SideBySideView& views, QWidget& window,
                QObject* parent = nullptr);
  /// Waits for running exports (their files are complete when the object is gone).
  ~ExportActions() override;

  /// PNG of the cloud view (left), rendered again at `scale`; true when written.
  bool saveCloudViewScreenshot(const QString& path, double scale = 1.0);
  /// PNG of the map view (right), rendered again at `scale`; true when written.
  bool saveMapViewScreenshot(const QString& path, double scale = 1.0);
  /// PNG of the whole window at `scale` (widgets at the scale, views re-rendered); true when
  /// written.
  bool saveWindowScreenshot(const QString& path, double scale = 1.0);

  /// The exposed faces of the current map's cells within the views' threshold, as a mesh by
  /// extension (.ply, .stl, .obj, .gltf, .glb). False when refused at once (no map, unknown
  /// extension); otherwise the result arrives later as a signal.
  bool exportMesh(const QString& path);
  /// The current map's dense observed volume (.vti).
  bool exportVolume(const QString& path);
  /// The current stop's cloud in the world frame (.pcd, .ply, .xyz); needs a dataset.
  bool exportCloud(const QString& path);
  /// The current map as a map file (.pvg, .bt, .ot).
  bool exportMap(const QString& path);
  /// The current map's cells within the threshold as CSV (x,y,z,p).
  bool exportCells(const QString& path);
  /// The evaluation report of the registered steps (index.html, report.md, PNG plots) into
  /// folder `dir`, as `pvgrid eval` writes it for one filter.
  bool exportReport(const QString& dir);

  /// True while a file export runs.
  bool isBusy() const { return running_ > 0; }
  /// Processes events until every running export has reported; false on timeout.
  bool waitForFinished(int timeout_ms = -1);
  /// The summary line of the last export that succeeded ("wrote FILE (...)").
  const QString& lastSummary() const { return last_summary_; }
  /// The message of the last export that failed (it names the file); empty when none failed.
  const QString& lastError() const { return last_error_; }

  /// The menu layer: adds an "Export" submenu to `menu` whose actions ask for a file (and a
  /// scale for screenshots), show progress while an export runs and a dialog naming the file
  /// when one fails.
  void addTo(QMenu* menu);

 signals:
  /// A file export started (`what`: "mesh", "volume", ...).
  void exportStarted(const QString& what, const QString& path);
  /// Progress of the running export, from its worker thread.
  void progressChanged(double fraction, const QString& stage);
  /// An export wrote `path`; `summary` is its one-line description.
  void exportFinished(const QString& path, const QString& summary);
  /// An export failed; `message` names the file. The session is left as it was.
  void exportFailed(const QString& path, const QString& message);

 private:
  /// The job a file export runs on the worker thread: writes the file, returns the summary.
  using Job = std::function<std::string(Progress&)>;
  void start(const QString& what, const QString& path, Job job);
  bool fail(const QString& path, const QString& message);
  bool screenshot(SceneView* view, const QString& path, double scale);
  void askAndRun(const QString& title, const QString& name, const QString& filter,
                 const std::function<bool(const QString&)>& run);
  void askAndScreenshot(const QString& title, const QString& name,
                        const std::function<bool(const QString&, double)>& run);

  WorkbenchSession& session_;
  SideBySideView& views_;
  QWidget& window_;
  QThreadPool* pool_ = nullptr;
  int running_ = 0;
  QString last_summary_;
  QString last_error_;
  QProgressDialog* progress_dialog_ = nullptr;
};

}  // namespace pvgrid::widgets
