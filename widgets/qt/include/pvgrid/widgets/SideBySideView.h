#pragma once
/// \file SideBySideView.h
/// The workbench's central view: stop k's raw cloud on the left, the map as it stood after step k
/// on the right, cameras linked (a toggle).

#include <QWidget>

#include <optional>
#include <utility>

#include "pvgrid/scene/SceneSpec.h"

namespace pvgrid::widgets {

class SceneView;
class WorkbenchSession;

/// Two SceneViews that follow the session's current step.
class SideBySideView : public QWidget {
  Q_OBJECT
 public:
  explicit SideBySideView(WorkbenchSession& session, QWidget* parent = nullptr);

  /// The raw cloud view (left).
  SceneView& cloudView() const { return *cloud_view_; }
  /// The map view (right).
  SceneView& mapView() const { return *map_view_; }
  /// Links or unlinks the two cameras.
  void setCamerasLinked(bool linked);
  /// True when the cameras are linked.
  bool camerasLinked() const { return linked_; }
  /// Moves both cameras to a preset.
  void setCameraPreset(CameraPreset preset);
  /// The scene the left view shows for step k.
  SceneSpec cloudScene(int step) const;
  /// The scene the right view shows for step k: the voxel map after step k once registered,
  /// the stops' clouds at their odometry poses until then.
  SceneSpec mapScene(int step) const;

  /// The cells the map view draws: p in `range` (default (0.5, 1], occupied).
  void setThreshold(const ProbabilityRange& range);
  /// The threshold range.
  const ProbabilityRange& threshold() const { return range_; }
  /// Shows free and unknown space as translucent hulls around the selection.
  void setContextVisible(bool free, bool unknown);
  /// Hides cells and points above this height (metres; none: all), e.g. a room's ceiling.
  void setMaxHeight(std::optional<double> max_z);
  /// The height above which nothing is shown (none: all).
  std::optional<double> maxHeight() const { return max_z_; }
  /// Colours both views (the cloud's heights, the cells' p) and, through colorMapChanged(), the
  /// slice and the gradient layers with `color_map` (viridis by default).
  void setColorMap(ColorMapName color_map);
  /// The colour map of both views.
  ColorMapName colorMap() const { return color_map_; }
  /// Cells of the map after the current step that the map view draws (threshold and height).
  std::size_t shownCellCount() const { return shown_cells_; }
  /// Shows the current step again (after an option changed).
  void refresh();

 signals:
  /// Both views show the current step with the current options (shownCellCount() is up to
  /// date): after every step change, threshold, height or context change.
  void shown();
  /// setColorMap() chose another colour map (both views are redrawn already).
  void colorMapChanged(ColorMapName color_map);

 private:
  void showStep(int step, bool refit);
  /// What both views' cameras fit to (their dataBounds together).
  Aabb bothViewsBounds() const;

  WorkbenchSession& session_;
  SceneView* cloud_view_ = nullptr;
  SceneView* map_view_ = nullptr;
  bool linked_ = true;
  ColorMapName color_map_ = ColorMapName::Viridis;
  /// True once the shared camera was fitted to both views' data.
  bool fitted_both_ = false;
  ProbabilityRange range_;
  bool show_free_ = false;
  bool show_unknown_ = false;
  std::optional<double> max_z_;
  std::size_t shown_cells_ = 0;
  /// What shown_cells_ was counted for (counting a 1M-cell map takes a while).
  struct CountKey {
    std::shared_ptr<const VoxelGrid> map;
    ProbabilityRange range;
    std::optional<double> max_z;
  } counted_;
  /// The height range of the cloud colours: the occupied cells' z range of the map after the
  /// last completed step (every stop's cloud then shares one scale), computed once per map.
  std::optional<std::pair<double, double>> heightRange() const;
  mutable struct HeightRange {
    /// The map it was computed for (not kept alive by the cache).
    std::weak_ptr<const VoxelGrid> map;
    std::optional<std::pair<double, double>> z;
  } height_;
};

}  // namespace pvgrid::widgets
