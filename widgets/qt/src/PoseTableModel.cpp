#include "pvgrid/widgets/PoseTableModel.h"

#include <QBrush>
#include <QColor>
#include <QFont>

#include <algorithm>
#include <cmath>

#include "pvgrid/pose/PoseDegrees.h"
#include "pvgrid/registration/StepRecord.h"
#include "pvgrid/widgets/WorkbenchSession.h"

namespace pvgrid::widgets {
namespace {

constexpr int kColumnCount = static_cast<int>(PoseColumn::Count);

/// Decimals of a column's text.
int decimalsOf(PoseColumn column) {
  switch (column) {
    case PoseColumn::X:
    case PoseColumn::Y:
    case PoseColumn::Z:
      return 3;
    case PoseColumn::Roll:
    case PoseColumn::Pitch:
    case PoseColumn::Yaw:
    case PoseColumn::SigmaRoll:
    case PoseColumn::SigmaPitch:
    case PoseColumn::SigmaYaw:
    case PoseColumn::PoseErrorDeg:
      return 2;
    case PoseColumn::SigmaX:
    case PoseColumn::SigmaY:
    case PoseColumn::SigmaZ:
    case PoseColumn::F1:
      return 4;
    case PoseColumn::Fitness:
      return 6;
    default:
      return 1;
  }
}

/// 0 for x .. 5 for yaw, or -1.
int poseIndexOf(PoseColumn column, PoseColumn first) {
  const int i = static_cast<int>(column) - static_cast<int>(first);
  return i >= 0 && i < 6 ? i : -1;
}

}  // namespace

PoseTableModel::PoseTableModel(WorkbenchSession& session, QObject* parent)
    : QAbstractTableModel(parent), session_(session) {
  connect(&session_, &WorkbenchSession::datasetChanged, this, &PoseTableModel::reset);
  connect(&session_, &WorkbenchSession::stepCompleted, this, &PoseTableModel::onStepCompleted);
  connect(&session_, &WorkbenchSession::stepChanged, this, &PoseTableModel::onStepChanged);
  reset();
}

int PoseTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : rows_;
}

int PoseTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

const StepRecord* PoseTableModel::record(int row) const {
  if (row < 0 || row >= rows_)
    return nullptr;
  const StepResult* result = session_.result(row);
  return result ? &result->record : nullptr;
}

QVariant PoseTableModel::value(int row, PoseColumn column) const {
  const StepRecord* r = record(row);
  if (!r)
    return {};
  if (const int i = poseIndexOf(column, PoseColumn::X); i >= 0)
    return poseInDegrees(r->posterior.mean)[i];
  if (const int i = poseIndexOf(column, PoseColumn::SigmaX); i >= 0)
    return sigmasInDegrees(r->posterior)[i];
  const StepTimings& t = r->timings;
  switch (column) {
    case PoseColumn::Stop:
      return r->stop;
    case PoseColumn::Filter:
      return QString::fromStdString(r->filter);
    case PoseColumn::Fitness:
      return r->match.attempted && std::isfinite(r->match.fitness) ? QVariant(r->match.fitness)
                                                                   : QVariant();
    case PoseColumn::InlierPercent:
      return r->match.attempted ? QVariant(100.0 * r->match.inlier_share) : QVariant();
    case PoseColumn::Iterations:
      return r->match.attempted ? QVariant(r->match.iterations) : QVariant();
    case PoseColumn::Converged:
      return r->match.attempted ? QVariant(r->match.accepted) : QVariant();
    case PoseColumn::FellBackToPrior:
      return !r->measurement_used;
    case PoseColumn::StepMs:
      return t.step_ms;
    case PoseColumn::ConversionMs:
      return t.conversion_ms;
    case PoseColumn::MatchingMs:
      return t.matching_ms;
    case PoseColumn::FusionMs:
      return t.fusion_ms;
    case PoseColumn::IntegrationMs:
      return t.integration_ms;
    case PoseColumn::GradientMs:
      return t.gradient_ms;
    case PoseColumn::TargetMs:
      return t.target_ms;
    case PoseColumn::OccupiedCells:
      return static_cast<qulonglong>(r->cells.occupied);
    case PoseColumn::FreeCells:
      return static_cast<qulonglong>(r->cells.free);
    case PoseColumn::PointsPerCell:
      return r->compression.occupied_cells > 0
                 ? QVariant(static_cast<double>(r->compression.raw_points) /
                            static_cast<double>(r->compression.occupied_cells))
                 : QVariant();
    case PoseColumn::MapKilobytes:
      return static_cast<double>(r->compression.map_bytes) / 1024.0;
    case PoseColumn::PoseErrorMm:
      return r->pose_error ? QVariant(1000.0 * r->pose_error->translation_m) : QVariant();
    case PoseColumn::PoseErrorDeg:
      return r->pose_error ? QVariant(r->pose_error->rotation_deg) : QVariant();
    case PoseColumn::F1:
      return r->accuracy ? QVariant(r->accuracy->f1) : QVariant();
    default:
      return {};
  }
}

QString PoseTableModel::text(int row, PoseColumn column) const {
  const QVariant v = value(row, column);
  if (!v.isValid())
    return {};
  switch (v.userType()) {
    case QMetaType::Double: {
      QString t = QString::number(v.toDouble(), 'f', decimalsOf(column));
      if (t.startsWith('-') && t.toDouble() == 0.0)
        t.remove(0, 1);  // "-0.00": a tiny negative value rounds to zero
      return t;
    }
    case QMetaType::Bool:
      return v.toBool() ? tr("yes") : tr("no");
    default:
      return v.toString();
  }
}

QString PoseTableModel::title(PoseColumn column) {
  switch (column) {
    case PoseColumn::Stop:
      return tr("stop");
    case PoseColumn::Filter:
      return tr("filter");
    case PoseColumn::X:
      return tr("x [m]");
    case PoseColumn::Y:
      return tr("y [m]");
    case PoseColumn::Z:
      return tr("z [m]");
    case PoseColumn::Roll:
      return tr("roll [deg]");
    case PoseColumn::Pitch:
      return tr("pitch [deg]");
    case PoseColumn::Yaw:
      return tr("yaw [deg]");
    case PoseColumn::SigmaX:
      return tr("sigma x [m]");
    case PoseColumn::SigmaY:
      return tr("sigma y [m]");
    case PoseColumn::SigmaZ:
      return tr("sigma z [m]");
    case PoseColumn::SigmaRoll:
      return tr("sigma roll [deg]");
    case PoseColumn::SigmaPitch:
      return tr("sigma pitch [deg]");
    case PoseColumn::SigmaYaw:
      return tr("sigma yaw [deg]");
    case PoseColumn::Fitness:
      return tr("fitness [m^2]");
    case PoseColumn::InlierPercent:
      return tr("inliers [%]");
    case PoseColumn::Iterations:
      return tr("iterations");
    case PoseColumn::Converged:
      return tr("converged");
    case PoseColumn::FellBackToPrior:
      return tr("prior only");
    case PoseColumn::StepMs:
      return tr("step [ms]");
    case PoseColumn::ConversionMs:
      return tr("conversion [ms]");
    case PoseColumn::MatchingMs:
      return tr("matching [ms]");
    case PoseColumn::FusionMs:
      return tr("fusion [ms]");
    case PoseColumn::IntegrationMs:
      return tr("integration [ms]");
    case PoseColumn::GradientMs:
      return tr("gradient [ms]");
    case PoseColumn::TargetMs:
      return tr("target [ms]");
    case PoseColumn::OccupiedCells:
      return tr("occupied cells");
    case PoseColumn::FreeCells:
      return tr("free cells");
    case PoseColumn::PointsPerCell:
      return tr("points / cell");
    case PoseColumn::MapKilobytes:
      return tr("map [KiB]");
    case PoseColumn::PoseErrorMm:
      return tr("pose error [mm]");
    case PoseColumn::PoseErrorDeg:
      return tr("pose error [deg]");
    case PoseColumn::F1:
      return tr("F1");
    default:
      return {};
  }
}

bool PoseTableModel::isColumnAvailable(PoseColumn column) const {
  if (column != PoseColumn::PoseErrorMm && column != PoseColumn::PoseErrorDeg &&
      column != PoseColumn::F1)
    return true;
  for (int row = 0; row < rows_; ++row) {
    if (value(row, column).isValid())
      return true;
  }
  return false;
}

QVariant PoseTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.column() >= kColumnCount)
    return {};
  const auto column = static_cast<PoseColumn>(index.column());
  switch (role) {
    case Qt::DisplayRole:
      return text(index.row(), column);
    case Qt::EditRole:
      return value(index.row(), column);
    case Qt::TextAlignmentRole:
      return column == PoseColumn::Filter ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                                          : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::ToolTipRole:
      if (const StepRecord* r = record(index.row())) {
        QString tip = QString::fromStdString(r->stop_name);
        if (r->match.attempted && !r->match.accepted)
          tip += tr(": match rejected (%1)").arg(QString::fromStdString(r->match.reason));
        return tip;
      }
      return {};
    case Qt::BackgroundRole:
      return index.row() == highlighted_ ? QVariant(QBrush(QColor(255, 226, 140))) : QVariant();
    case Qt::FontRole:
      if (index.row() == highlighted_) {
        QFont font;
        font.setBold(true);
        return font;
      }
      return {};
    default:
      return {};
  }
}

QVariant PoseTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole)
    return {};
  if (orientation == Qt::Vertical)
    return section;
  return title(static_cast<PoseColumn>(section));
}

void PoseTableModel::trimTo(int rows) {
  if (rows >= rows_)
    return;
  beginRemoveRows({}, rows, rows_ - 1);
  rows_ = rows;
  endRemoveRows();
  emit availabilityChanged();
}

void PoseTableModel::onStepCompleted(int step) {
  // A re-run from `step` replaces the rows from it on.
  trimTo(std::min(step, session_.completedSteps()));
  const int n = session_.hasSweeps() ? session_.completedSteps() : 0;
  if (n > rows_) {
    beginInsertRows({}, rows_, n - 1);
    rows_ = n;
    endInsertRows();
    emit availabilityChanged();
  }
  onStepChanged(session_.currentStep());
}

void PoseTableModel::onStepChanged(int step) {
  // rerunFrom drops the later steps before it says the step changed.
  trimTo(session_.completedSteps());
  const int previous = highlighted_;
  highlighted_ = step;
  for (const int row : {previous, step}) {
    if (row >= 0 && row < rows_)
      emit dataChanged(index(row, 0), index(row, kColumnCount - 1),
                       {Qt::BackgroundRole, Qt::FontRole});
  }
}

void PoseTableModel::reset() {
  beginResetModel();
  rows_ = session_.hasSweeps() ? session_.completedSteps() : 0;
  highlighted_ = session_.currentStep();
  endResetModel();
  emit availabilityChanged();
}

}  // namespace pvgrid::widgets
