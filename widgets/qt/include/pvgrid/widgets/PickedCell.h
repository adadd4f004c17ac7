#pragma once
/// \file PickedCell.h
/// What the workbench knows about a picked cell: its key and centre, probability, log-odds and
/// state in the map after the current step, and which stops hit or crossed it (CellHistory).

#include <QString>

#include <optional>

#include <Eigen/Core>

#include "pvgrid/map/CellHistory.h"
#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid::widgets {

/// A picked cell of the map after one step.
struct PickedCell {
  /// False when nothing was picked (background, no map).
  bool valid = false;
  /// The cell.
  VoxelKey key;
  /// Its centre, metres.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  /// Where the view ray met the cell's face (picks from a pixel only).
  std::optional<Eigen::Vector3d> surface_point;
  /// The step whose map was asked (the current step).
  int step = -1;
  /// True once the cell was observed.
  bool observed = false;
  /// p = 1 / (1 + exp(-L / tau)); 0.5 when unknown.
  double probability = 0.5;
  /// L (0 when unknown).
  float log_odds = 0.0f;
  /// Unknown, Free or Occupied.
  CellState state = CellState::Unknown;
  /// The evidence of stops 0..step, when the session has the stops' clouds.
  std::optional<CellHistory> history;
  /// Why there is no history (e.g. "a map file alone has no stops"); empty when there is one.
  QString history_note;
};

/// The cell `key` of `grid` (the map after `step`): centre, p, L and state; no history.
PickedCell describeCell(const VoxelGrid& grid, const VoxelKey& key, int step);

/// "occupied", "free" or "unknown".
QString cellStateName(CellState state);

/// The stops of `history` that hit the cell ("0, 2, 5"; "none").
QString hitStopList(const CellHistory& history);
/// The stops of `history` that crossed the cell.
QString crossingStopList(const CellHistory& history);

/// The lines the pick panel shows for `cell`.
QString pickedCellText(const PickedCell& cell);

}  // namespace pvgrid::widgets
