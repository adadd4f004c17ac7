#pragma once
/// \file PosesPanel.h
/// The "Poses" table: one row per registered step with its pose, one-sigma, match, times,
/// cells, compression and (with ground truth) errors. Selecting a row goes to that step;
/// Ctrl+C copies the selected rows as tab-separated text (and CSV for applications that ask).

#include <QChar>
#include <QString>
#include <QWidget>

class QTableView;

namespace pvgrid::widgets {

class PoseTableModel;
class WorkbenchSession;

/// The poses table of the session's steps.
class PosesPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PosesPanel(WorkbenchSession& session, QWidget* parent = nullptr);

  /// The table's model (row and column access for tests).
  PoseTableModel& model() const { return *model_; }
  /// The table view.
  QTableView& view() const { return *view_; }
  /// Selects the rows first..last (clamped), which makes `first` the session's current step.
  void selectRows(int first, int last);
  /// The selected rows (the shown columns, numbers at full precision, a header line first) as
  /// text, one line per row,
  /// fields separated by `separator` (',' quotes fields that need it, '\t' does not).
  QString selectionText(QChar separator) const;
  /// Puts the selection on the clipboard: text/plain tab-separated, text/csv comma-separated.
  void copySelection() const;

 private:
  void refreshColumns();

  WorkbenchSession& session_;
  PoseTableModel* model_ = nullptr;
  QTableView* view_ = nullptr;
};

}  // namespace pvgrid::widgets
