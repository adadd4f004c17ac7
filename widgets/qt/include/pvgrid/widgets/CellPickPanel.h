#pragma once
/// \file CellPickPanel.h
/// "Pick a cell": a click without drag on a voxel of the map view picks the face under the
/// cursor (vtkCellPicker), then the cell just behind it (half a cell into the surface). The
/// panel shows the cell's key, centre, p, L and state in the map after the current step and the
/// stops that hit or crossed it (CellHistory, recomputed from the session's stop clouds at their
/// registered poses); the map view outlines the cell (overlay "pick").

#include <QWidget>

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "pvgrid/sweep/Cloud.h"
#include "pvgrid/widgets/PickedCell.h"

class QLabel;
class QPushButton;

namespace pvgrid::widgets {

class ClickWatcher;
class SideBySideView;
class WorkbenchSession;

/// Picks a cell of the map view and shows what the map and the stops say about it.
class CellPickPanel : public QWidget {
  Q_OBJECT
 public:
  /// The name of the map view's overlay outlining the picked cell.
  static constexpr const char* kOverlayName = "pick";

  CellPickPanel(WorkbenchSession& session, SideBySideView& views, QWidget* parent = nullptr);
  ~CellPickPanel() override;

  /// Entry point: picks the cell holding `world` in the map after the current step (invalid
  /// when there is no map yet).
  PickedCell pickCell(const Eigen::Vector3d& world);
  /// Entry point: picks the cell behind the voxel face drawn at `view_pixel` of the map view
  /// (Qt coordinates); invalid (and the previous pick cleared) over background.
  PickedCell pickAt(const QPoint& view_pixel);
  /// Forgets the pick and removes the outline.
  void clearPick();
  /// The current pick (valid false when none).
  const PickedCell& picked() const { return picked_; }
  /// The text the panel shows.
  QString text() const;

 signals:
  /// A cell was picked, re-described after a step change, or the pick was cleared (invalid).
  void cellPicked(const PickedCell& cell);

 private:
  PickedCell describe(const VoxelKey& key);
  void show(const PickedCell& cell);
  void refreshForStep();
  const std::vector<Cloud>& stopClouds(int last_step);

  WorkbenchSession& session_;
  SideBySideView& views_;
  ClickWatcher* clicks_ = nullptr;
  QLabel* info_ = nullptr;
  QPushButton* clear_ = nullptr;
  PickedCell picked_;
  /// World clouds of stops 0..n-1 copied for CellHistory, and the session's clouds they came
  /// from (a copy is refreshed when its source changes: re-registration).
  std::vector<Cloud> clouds_;
  std::vector<std::shared_ptr<const Cloud>> sources_;
};

}  // namespace pvgrid::widgets
