#include "pvgrid/widgets/ExportActions.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QPointer>
#include <QThread>
#include <QThreadPool>
#include <QtConcurrent>

#include <exception>
#include <memory>
#include <string_view>
#include <vector>

#include "pvgrid/Error.h"
#include "pvgrid/map/MapFiles.h"
#include "pvgrid/map/OctomapFile.h"
#include "pvgrid/scene/Export.h"
#include "pvgrid/scene/ExportFiles.h"
#include "pvgrid/scene/Report.h"
#include "pvgrid/widgets/ScreenshotAction.h"
#include "pvgrid/widgets/SideBySideView.h"
#include "pvgrid/widgets/WorkbenchSession.h"

namespace pvgrid::widgets {
namespace {

/// What a worker job returned: the summary line, or the error message.
struct Outcome {
  bool ok = false;
  std::string text;
};

/// Forwards a worker's progress to the GUI thread as ExportActions::progressChanged (queued;
/// reports closer than 1 % within one stage are dropped).
class SignalProgress : public Progress {
 public:
  explicit SignalProgress(ExportActions& owner) : owner_(owner) {}
  void update(double fraction, std::string_view stage) override {
    if (stage == stage_ && fraction - last_ < 0.01)
      return;
    stage_ = std::string(stage);
    last_ = fraction;
    const QString text = QString::fromStdString(stage_);
    QMetaObject::invokeMethod(
        &owner_, [owner = &owner_, fraction, text] { emit owner->progressChanged(fraction, text); },
        Qt::QueuedConnection);
  }

 private:
  ExportActions& owner_;
  std::string stage_;
  double last_ = -1.0;
};

/// The lower-case extension of `path` with its dot (".ply").
QString extensionOf(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  return suffix.isEmpty() ? QString() : "." + suffix;
}

}  // namespace

ExportActions::ExportActions(WorkbenchSession& session, SideBySideView& views, QWidget& window,
                             QObject* parent)
    : QObject(parent),
      session_(session),
      views_(views),
      window_(window),
      pool_(new QThreadPool(this)) {
  pool_->setMaxThreadCount(1);  // one export at a time, in the order asked
}

ExportActions::~ExportActions() {
  // The jobs post progress to this object: let them end first.
  pool_->waitForDone();
}

bool ExportActions::fail(const QString& path, const QString& message) {
  last_error_ = message;
  emit exportFailed(path, message);
  return false;
}

bool ExportActions::screenshot(SceneView* view, const QString& path, double scale) {
  const QString error = view ? pvgrid::widgets::saveViewScreenshot(*view, path, scale)
                             : pvgrid::widgets::saveWindowScreenshot(window_, path, scale);
  if (!error.isEmpty())
    return fail(path, tr("Could not save the screenshot %1:\n%2").arg(path, error));
  last_summary_ = tr("wrote %1 (PNG screenshot, scale %2)").arg(path).arg(scale);
  emit exportFinished(path, last_summary_);
  return true;
}

bool ExportActions::saveCloudViewScreenshot(const QString& path, double scale) {
  return screenshot(&views_.cloudView(), path, scale);
}

bool ExportActions::saveMapViewScreenshot(const QString& path, double scale) {
  return screenshot(&views_.mapView(), path, scale);
}

bool ExportActions::saveWindowScreenshot(const QString& path, double scale) {
  return screenshot(nullptr, path, scale);
}

void ExportActions::start(const QString& what, const QString& path, Job job) {
  ++running_;
  emit exportStarted(what, path);
  auto* watcher = new QFutureWatcher<Outcome>(this);
  connect(watcher, &QFutureWatcher<Outcome>::finished, this, [this, watcher, what, path] {
    const Outcome outcome = watcher->result();
    watcher->deleteLater();
    --running_;
    if (outcome.ok) {
      last_summary_ = QString::fromStdString(outcome.text);
      emit exportFinished(path, last_summary_);
    } else {
      fail(path, tr("Could not export the %1 to %2:\n%3")
                     .arg(what, path, QString::fromStdString(outcome.text)));
    }
  });
  watcher->setFuture(QtConcurrent::run(pool_, [this, job = std::move(job)] {
    SignalProgress progress(*this);
    try {
      return Outcome{true, job(progress)};
    } catch (const std::exception& e) {
      return Outcome{false, e.what()};
    }
  }));
}

bool ExportActions::waitForFinished(int timeout_ms) {
  QElapsedTimer timer;
  timer.start();
  while (running_ > 0) {
    if (timeout_ms >= 0 && timer.elapsed() > timeout_ms)
      return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(2);
  }
  return true;
}

bool ExportActions::exportMesh(const QString& path) {
  const std::shared_ptr<const VoxelGrid> map = session_.currentMap();
  if (!map)
    return fail(path, tr("Nothing to export to %1: the current step has no map yet.").arg(path));
  try {
    (void)meshFormatOfPath(path.toStdString());
  } catch (const std::exception& e) {
    return fail(path, tr("Could not export the mesh to %1:\n%2").arg(path, e.what()));
  }
  // What the map view shows: its threshold, its hidden ceiling, its colour map.
  const MeshRequest request{views_.threshold(), std::nullopt, views_.maxHeight()};
  MeshExportOptions options;
  options.color_map = views_.colorMap();
  start(tr("mesh"), path, [map, request, options, file = path.toStdString()](Progress& progress) {
    const BuiltMesh built = buildExportMesh(*map, request, file, progress);
    return writeExportMesh(built, file, options, progress);
  });
  return true;
}

bool ExportActions::exportVolume(const QString& path) {
  const std::shared_ptr<const VoxelGrid> map = session_.currentMap();
  if (!map)
    return fail(path, tr("Nothing to export to %1: the current step has no map yet.").arg(path));
  if (extensionOf(path) != ".vti")
    return fail(path,
                tr("Could not export the volume to %1: the file must end in .vti.").arg(path));
  start(tr("volume"), path, [map, file = path.toStdString()](Progress& progress) {
    if (map->counts().observed() == 0)
      throw InvalidArgument("the map has no observed cell; nothing to write to '" + file + "'");
    return exportVolumeFile(*map, file, progress);
  });
  return true;
}

bool ExportActions::exportCloud(const QString& path) {
  const int step = session_.currentStep();
  const std::shared_ptr<const Cloud> cloud = step >= 0 ? session_.stopCloudWorld(step) : nullptr;
  if (!cloud) {
    return fail(path, tr("Nothing to export to %1: a stop's cloud needs an open dataset (a map "
                         "file holds no points).")
                          .arg(path));
  }
  const QString ext = extensionOf(path);
  if (ext != ".pcd" && ext != ".ply" && ext != ".xyz") {
    return fail(
        path,
        tr("Could not export the cloud to %1: the file must end in .pcd, .ply or .xyz.").arg(path));
  }
  const std::string origin = "stop " + std::to_string(step) + ", world frame";
  const std::optional<double> max_z = views_.maxHeight();  // as the cloud view shows it
  start(tr("cloud"), path, [cloud, origin, max_z, file = path.toStdString()](Progress& progress) {
    return exportCloudFile(*cloud, file, origin, progress, max_z);
  });
  return true;
}

bool ExportActions::exportMap(const QString& path) {
  const std::shared_ptr<const VoxelGrid> map = session_.currentMap();
  if (!map)
    return fail(path, tr("Nothing to export to %1: the current step has no map yet.").arg(path));
  const std::string format = mapFormatOf(path.toStdString());
  if (format.empty()) {
    return fail(
        path,
        tr("Could not export the map to %1: the file must end in .pvg, .bt or .ot.").arg(path));
  }
  if (format != "pvg" && !octomapSupported()) {
    return fail(path, tr("Could not export the map to %1: this pvgrid was built without OctoMap; "
                         "write a .pvg.")
                          .arg(path));
  }
  start(tr("map"), path, [map, file = path.toStdString()](Progress& progress) {
    if (map->counts().observed() == 0)
      throw InvalidArgument("the map has no observed cell; nothing to write to '" + file + "'");
    return exportMapFile(*map, file, progress);
  });
  return true;
}

bool ExportActions::exportCells(const QString& path) {
  const std::shared_ptr<const VoxelGrid> map = session_.currentMap();
  if (!map)
    return fail(path, tr("Nothing to export to %1: the current step has no map yet.").arg(path));
  if (extensionOf(path) != ".csv")
    return fail(path, tr("Could not export the cells to %1: the file must end in .csv.").arg(path));
  const ProbabilityRange range = views_.threshold();
  const std::optional<double> max_z = views_.maxHeight();  // the cells the map view shows
  start(tr("cells"), path, [map, range, max_z, file = path.toStdString()](Progress& progress) {
    const std::vector<VoxelKey> cells = selectExportCells(*map, range, file, progress, max_z);
    return exportCellsFile(*map, cells, range, file, progress);
  });
  return true;
}

bool ExportActions::exportReport(const QString& dir) {
  const int steps = session_.completedSteps();
  if (steps == 0) {
    return fail(dir,
                tr("Nothing to report in %1: no step of a dataset is registered yet.").arg(dir));
  }
  report::ReportInput input;
  input.input = session_.path().toStdString();
  const Dataset* dataset = session_.dataset();
  input.dataset_name = dataset && !dataset->name.empty() ? dataset->name : input.input;
  report::FilterRun run;
  run.options = session_.registrationOptions();
  for (int k = 0; k < steps; ++k)
    run.records.push_back(session_.result(k)->record);
  run.filter = run.records.front().filter.empty() ? run.options.filter : run.records.front().filter;
  input.runs.push_back(std::move(run));
  start(tr("report"), dir,
        [input = std::move(input), folder = dir.toStdString(), steps](Progress& progress) {
          progress.update(0.0, "writing report");
          const std::vector<std::string> files = report::writeReport(input, folder);
          return "wrote " + folder + "/index.html, report.md and " +
                 std::to_string(files.size() - 2) + " plots (" + std::to_string(steps) + " steps)";
        });
  return true;
}

}  // namespace pvgrid::widgets
