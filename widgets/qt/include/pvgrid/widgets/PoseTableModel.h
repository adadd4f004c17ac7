#pragma once
/// \file PoseTableModel.h
/// The per-stop figures of the session's registered steps as a table: one row per step (rows
/// appear as steps complete; a re-run replaces the rows from its first step on), one column per
/// figure of the step's StepRecord.

#include <QAbstractTableModel>
#include <QString>

namespace pvgrid {
struct StepRecord;
}

namespace pvgrid::widgets {

class WorkbenchSession;

/// The columns of the poses table, in order.
enum class PoseColumn {
  Stop,
  Filter,
  X,
  Y,
  Z,
  Roll,
  Pitch,
  Yaw,
  SigmaX,
  SigmaY,
  SigmaZ,
  SigmaRoll,
  SigmaPitch,
  SigmaYaw,
  Fitness,
  InlierPercent,
  Iterations,
  Converged,
  FellBackToPrior,
  StepMs,
  ConversionMs,
  MatchingMs,
  FusionMs,
  IntegrationMs,
  GradientMs,
  TargetMs,
  OccupiedCells,
  FreeCells,
  PointsPerCell,
  MapKilobytes,
  PoseErrorMm,
  PoseErrorDeg,
  F1,
  Count
};

/// The session's StepRecords as a read-only table model. Roles: Qt::DisplayRole gives the
/// formatted text, Qt::EditRole the raw value (double, int, bool or string; invalid when the
/// step has no such figure), Qt::BackgroundRole / Qt::FontRole highlight the current step's row.
class PoseTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  /// Follows `session`: rows for its completed steps.
  explicit PoseTableModel(WorkbenchSession& session, QObject* parent = nullptr);

  /// Completed steps shown.
  int rowCount(const QModelIndex& parent = {}) const override;
  /// PoseColumn::Count.
  int columnCount(const QModelIndex& parent = {}) const override;
  /// See the class comment.
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  /// Column titles with units; row headers are the step numbers.
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

  /// The raw value of a cell (Qt::EditRole): entry point for tests and copying.
  QVariant value(int row, PoseColumn column) const;
  /// The formatted text of a cell (Qt::DisplayRole).
  QString text(int row, PoseColumn column) const;
  /// The column's title with its unit ("x [m]").
  static QString title(PoseColumn column);
  /// False for a ground-truth column (pose error, F1) while no shown step has that figure.
  bool isColumnAvailable(PoseColumn column) const;

 signals:
  /// The set of available columns may have changed (rows were added or removed).
  void availabilityChanged();

 private:
  const StepRecord* record(int row) const;
  void onStepCompleted(int step);
  void onStepChanged(int step);
  void trimTo(int rows);
  void reset();

  WorkbenchSession& session_;
  int rows_ = 0;
  int highlighted_ = -1;
};

}  // namespace pvgrid::widgets
