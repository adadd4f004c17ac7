#pragma once
/// \file MapLayersPanel.h
/// Toggles and options of the map view's analysis overlays: gradient arrows of p, streamlines,
/// the path preview from the current stop to a goal, and the trajectory of the registered stops
/// with their covariance ellipsoids. Each is recomputed for the map after the current step when
/// the step changes; the dense volume, gradient and what is drawn from them are computed off the
/// GUI thread (the newest request wins), with the same functions `pvgrid render` uses
/// (scene/AnalysisLayers.h).

#include <QFutureWatcher>
#include <QWidget>

#include <memory>
#include <optional>

#include <Eigen/Core>

#include "pvgrid/scene/AnalysisLayers.h"
#include "pvgrid/scene/SceneSpec.h"
#include "pvgrid/widgets/PickedCell.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace pvgrid {
class VoxelGrid;
}

namespace pvgrid::widgets {

class SideBySideView;
class WorkbenchSession;
struct MapLayerResult;

/// The trajectory markers' radius over `map` (metres): 1.2 % of its extent, at least 2.5 cells
/// (the poses lie inside the floor cells, one or two thick) and 2 cm; 0 without a map (the
/// layer's own choice).
double trajectoryMarkerRadius(const VoxelGrid* map);

/// The options of the map layers, defaults written once.
struct MapLayerOptions {
  /// Draw the gradient arrows (-grad p).
  bool arrows = false;
  /// Spacing of the arrows in cells (sampleArrows' stride); 0 = automatic (autoArrowStride:
  /// about a hundredth of the map's extent, at least 3 cells).
  int arrow_spacing_cells = 0;
  /// Keep arrows above this share of the largest |grad p|.
  double min_magnitude_share = 0.35;
  /// Draw streamlines: seeded around the picked cell when there is one, else at up to
  /// max_seeds arrow samples spread over the map.
  bool streamlines = false;
  /// Most seeds from the arrow samples.
  int max_seeds = 32;
  /// Longest streamline, metres.
  double streamline_length = 2.0;
  /// Draw the path preview from the current stop's scanner position (scannerPositionOf its
  /// cloud) to the goal (the picked cell when there is one, else `goal`).
  bool path = false;
  /// The goal without a picked cell, metres.
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  /// Draw the trajectory of the registered stops up to the current step.
  bool trajectory = false;
  /// Ellipsoid semi-axes in sigmas.
  double sigma_scale = 1.0;
};

/// The map layers panel.
class MapLayersPanel : public QWidget {
  Q_OBJECT
 public:
  /// Overlay names in the map view.
  static constexpr const char* kArrowsOverlay = "arrows";
  /// See kArrowsOverlay.
  static constexpr const char* kStreamlinesOverlay = "streamlines";
  /// See kArrowsOverlay.
  static constexpr const char* kPathOverlay = "path";
  /// See kArrowsOverlay.
  static constexpr const char* kTrajectoryOverlay = "trajectory";

  MapLayersPanel(WorkbenchSession& session, SideBySideView& views, QWidget* parent = nullptr);
  ~MapLayersPanel() override;

  /// Entry point: sets every option at once and recomputes.
  void setOptions(const MapLayerOptions& options);
  /// The options.
  const MapLayerOptions& options() const { return options_; }
  /// Entry point: the picked cell (goal of the path, seeds of the streamlines); invalid = none.
  void setPickedCell(const PickedCell& cell);
  /// True while a computation runs or waits.
  bool isBusy() const;
  /// Blocks (processing events) until the newest request is drawn; for tests and scripts.
  void waitForIdle();
  /// The status text (counts, the path's outcome or an error).
  QString status() const;

 signals:
  /// The overlays were redrawn for the newest request.
  void layersUpdated();

 private:
  void buildUi();
  void readUi();
  void writeUi();
  void recompute();
  void startJob();
  void onJobFinished();
  void apply(const MapLayerResult& result);
  /// The overlay of the newest arrows, in the map view's colour map.
  SceneSpec arrowsScene() const;
  void refreshTrajectory();
  std::optional<double> clipZ() const;

  WorkbenchSession& session_;
  SideBySideView& views_;
  MapLayerOptions options_;
  std::optional<PickedCell> picked_;
  std::optional<ArrowLayer> last_arrows_;
  QFutureWatcher<MapLayerResult>* watcher_ = nullptr;
  int requested_ = 0;
  /// A job runs (its finished signal not handled yet).
  bool in_flight_ = false;
  /// A newer request waits for the running job to end.
  bool pending_ = false;
  /// The field of the last map computed, for the next request on the same map.
  std::shared_ptr<const VoxelGrid> field_map_;
  std::optional<double> field_clip_;
  std::optional<AnalysisField> field_;

  QCheckBox* arrows_ = nullptr;
  QSpinBox* spacing_ = nullptr;
  QCheckBox* streamlines_ = nullptr;
  QDoubleSpinBox* length_ = nullptr;
  QCheckBox* path_ = nullptr;
  QDoubleSpinBox* goal_[3] = {nullptr, nullptr, nullptr};
  QLabel* goal_note_ = nullptr;
  QCheckBox* trajectory_ = nullptr;
  QDoubleSpinBox* sigma_ = nullptr;
  QLabel* status_ = nullptr;
  QString trajectory_status_;
  QString job_status_;
};

}  // namespace pvgrid::widgets
