#pragma once
/// \file OpenAction.h
/// Opening an input (dataset folder, dataset.json, 3DTK folder, sweep CSV, PCD/PLY/XYZ cloud):
/// loads on a worker thread with a progress dialog and a Cancel that works; on failure shows a
/// clear error and keeps what was open.

#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>

class QWidget;

namespace pvgrid::widgets {

class WorkbenchSession;

/// The File > Open action and its entry points.
class OpenAction : public QObject {
  Q_OBJECT
 public:
  /// `dialog_parent` parents the progress and error dialogs.
  OpenAction(WorkbenchSession& session, QWidget* dialog_parent);

  /// Loads `path` synchronously into `session`. Returns an empty string on success, else the
  /// error message (and `session` is left as it was). For tests and scripted starts.
  static QString openBlocking(WorkbenchSession& session, const QString& path);

  /// Loads `path` on a worker thread, showing progress; emits finished() when done.
  void open(const QString& path);
  /// Asks for a file (a scan of a 3DTK folder or a dataset.json stands for its folder), then
  /// open()s it.
  void chooseAndOpen();
  /// Asks for a folder (a dataset or a 3DTK scan folder), then open()s it.
  void chooseFolderAndOpen();
  /// Recently opened paths, newest first (persisted with QSettings).
  static QStringList recentFiles();

  /// Shows error messages; defaults to a modal QMessageBox. Tests replace it.
  std::function<void(const QString& message)> report_error;

 signals:
  /// Emitted after open(): `ok` false when loading failed or was cancelled.
  void finished(bool ok);

 private:
  static void rememberRecent(const QString& path);

  WorkbenchSession& session_;
  QWidget* dialog_parent_;
};

}  // namespace pvgrid::widgets
