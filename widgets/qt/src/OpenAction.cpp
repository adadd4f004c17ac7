#include "pvgrid/widgets/OpenAction.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSettings>
#include <QTimer>
#include <QtConcurrent>

#include <memory>

#include "pvgrid/Error.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/map/MapFiles.h"
#include "pvgrid/widgets/QtProgress.h"
#include "pvgrid/widgets/WorkbenchSession.h"

namespace pvgrid::widgets {
namespace {

constexpr int kMaxRecent = 10;

/// The result of loading on a worker thread: a dataset, a map file's grid, or an error message.
struct LoadResult {
  std::shared_ptr<const Dataset> dataset;
  std::shared_ptr<const VoxelGrid> map;
  QString error;

  bool loaded() const { return dataset || map; }
  void applyTo(WorkbenchSession& session, const QString& path) const {
    if (map) {
      session.setMap(map, path);
    } else {
      session.setDataset(dataset, path);
    }
  }
};

LoadResult load(const QString& path, Progress& progress) {
  LoadResult result;
  try {
    const std::string file = path.toStdString();
    if (isMapFile(file)) {
      result.map = std::make_shared<const VoxelGrid>(readMapFile(file));
    } else {
      result.dataset = std::make_shared<const Dataset>(loadDataset(file, progress));
    }
  } catch (const Cancelled&) {
    result.error = QObject::tr("Opening %1 was cancelled.").arg(path);
  } catch (const std::exception& e) {
    result.error = QString::fromStdString(e.what());
  }
  return result;
}

}  // namespace

OpenAction::OpenAction(WorkbenchSession& session, QWidget* dialog_parent)
    : QObject(dialog_parent), session_(session), dialog_parent_(dialog_parent) {
  report_error = [this](const QString& message) {
    QMessageBox::critical(dialog_parent_, tr("Cannot open"), message);
  };
}

QString OpenAction::openBlocking(WorkbenchSession& session, const QString& path) {
  LoadResult result = load(path, nullProgress());
  if (!result.loaded())
    return result.error;
  rememberRecent(path);  // before applyTo: its datasetChanged refreshes the recent menu
  result.applyTo(session, path);
  return {};
}

void OpenAction::open(const QString& path) {
  auto progress = std::make_shared<QtProgress>();
  auto* dialog = new QProgressDialog(tr("Opening %1 ...").arg(QFileInfo(path).fileName()),
                                     tr("Cancel"), 0, 100, dialog_parent_);
  dialog->setWindowModality(Qt::WindowModal);
  dialog->setMinimumDuration(300);
  dialog->setAutoClose(false);
  dialog->setAutoReset(false);
  auto* poll = new QTimer(dialog);
  connect(poll, &QTimer::timeout, dialog,
          [dialog, progress] { dialog->setValue(static_cast<int>(progress->fraction() * 100)); });
  poll->start(50);
  connect(dialog, &QProgressDialog::canceled, dialog, [progress] { progress->cancel(); });

  auto* watcher = new QFutureWatcher<LoadResult>(this);
  connect(watcher, &QFutureWatcher<LoadResult>::finished, this, [=] {
    const LoadResult result = watcher->result();
    watcher->deleteLater();
    // Gone now, not deleted later: inside the error box's event loop the window-modal progress
    // dialog stayed on top of it (or its show timer brought it back), holding the box's input.
    delete dialog;  // with its poll timer; nothing of it runs after this slot

    if (!result.loaded()) {
      if (!progress->isCancelled())
        report_error(result.error);
      emit finished(false);
      return;
    }
    rememberRecent(path);  // before applyTo: its datasetChanged refreshes the recent menu
    result.applyTo(session_, path);
    emit finished(true);
  });
  watcher->setFuture(QtConcurrent::run([path, progress] { return load(path, *progress); }));
}

void OpenAction::chooseFolderAndOpen() {
  const QString folder =
      QFileDialog::getExistingDirectory(dialog_parent_, tr("Open a dataset or 3DTK scan folder"),
                                        QString(), QFileDialog::ShowDirsOnly);
  if (!folder.isEmpty())
    open(folder);
}

void OpenAction::chooseAndOpen() {
  QFileDialog dialog(dialog_parent_, tr("Open a dataset, 3DTK folder, sweep, cloud or map"));
  dialog.setFileMode(QFileDialog::AnyFile);
  dialog.setNameFilters(
      {tr("pvgrid inputs (dataset.json *.csv *.pcd *.ply *.xyz *.txt *.3d *.pvg *.bt *.ot)"),
       tr("Maps (*.pvg *.bt *.ot)"), tr("All files (*)")});
  dialog.setOption(QFileDialog::DontUseNativeDialog, false);
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty())
    return;
  QString path = dialog.selectedFiles().front();
  // A 3DTK scan file or a dataset.json stands for its folder's dataset.
  if (path.endsWith(".3d"))
    path = QFileInfo(path).absolutePath();
  open(path);
}

QStringList OpenAction::recentFiles() {
  return QSettings().value("recentFiles").toStringList();
}

void OpenAction::rememberRecent(const QString& path) {
  QStringList recent = recentFiles();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kMaxRecent)
    recent.removeLast();
  QSettings().setValue("recentFiles", recent);
}

}  // namespace pvgrid::widgets
