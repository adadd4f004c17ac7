#include "pvgrid/widgets/MapLayersPanel.h"

#include <QCheckBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QtConcurrent>

#include <algorithm>

#include "MapLayerJob.h"
#include "ValueBoxes.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/widgets/SceneView.h"
#include "pvgrid/widgets/SideBySideView.h"
#include "pvgrid/widgets/WorkbenchSession.h"

namespace pvgrid::widgets {
namespace {

bool isEmpty(const SceneSpec& s) {
  return s.arrows.empty() && s.streamlines.empty() && s.paths.empty() && s.trajectories.empty();
}

/// Sets an overlay, skipping the re-render when an empty one stays empty.
void setOverlay(SceneView& view, const char* name, const SceneSpec& spec) {
  if (isEmpty(spec) && isEmpty(view.overlay(name)))
    return;
  view.setOverlay(name, spec);
}

SceneSpec sceneOf(std::optional<ArrowLayer> arrows) {
  SceneSpec spec;
  if (arrows)
    spec.arrows.push_back(std::move(*arrows));
  return spec;
}

}  // namespace

MapLayersPanel::MapLayersPanel(WorkbenchSession& session, SideBySideView& views, QWidget* parent)
    : QWidget(parent), session_(session), views_(views) {
  buildUi();
  writeUi();
  watcher_ = new QFutureWatcher<MapLayerResult>(this);
  connect(watcher_, &QFutureWatcher<MapLayerResult>::finished, this,
          &MapLayersPanel::onJobFinished);
  connect(&views_, &SideBySideView::colorMapChanged, this,
          [this] { setOverlay(views_.mapView(), kArrowsOverlay, arrowsScene()); });
  connect(&session_, &WorkbenchSession::stepChanged, this, &MapLayersPanel::recompute);
  connect(&session_, &WorkbenchSession::stepCompleted, this, [this](int k) {
    if (k <= session_.currentStep())
      recompute();
  });
  connect(&session_, &WorkbenchSession::datasetChanged, this, [this] {
    picked_.reset();
    field_map_.reset();
    field_.reset();
    recompute();
  });
}

MapLayersPanel::~MapLayersPanel() {
  watcher_->waitForFinished();
}

void MapLayersPanel::buildUi() {
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  arrows_ = new QCheckBox(tr("gradient arrows (-grad p)"), this);
  spacing_ = new QSpinBox(this);
  spacing_->setRange(0, 50);
  spacing_->setSuffix(tr(" cells"));
  spacing_->setSpecialValueText(tr("auto"));
  spacing_->setToolTip(
      tr("cells between arrows; auto: about a hundredth of the map's extent, at least 3"));
  guardValueBox(spacing_);
  form->addRow(arrows_);
  form->addRow(tr("spacing"), spacing_);
  streamlines_ =
      new QCheckBox(tr("streamlines (around the picked cell, else from the arrows)"), this);
  length_ = valueBox(this, 0.1, 100.0, 1, 0.5);
  length_->setSuffix(tr(" m"));
  form->addRow(streamlines_);
  form->addRow(tr("length"), length_);
  path_ = new QCheckBox(tr("path preview from the current stop"), this);
  form->addRow(path_);
  auto* goal = new QHBoxLayout;
  for (auto*& box : goal_) {
    box = valueBox(this, -1e4, 1e4, 2, 0.1);
    goal->addWidget(box);
  }
  form->addRow(tr("goal x, y, z"), goal);
  goal_note_ = new QLabel(this);
  goal_note_->setWordWrap(true);
  form->addRow(goal_note_);
  trajectory_ = new QCheckBox(tr("trajectory: prior, measurement, posterior"), this);
  sigma_ = valueBox(this, 0.0, 100.0, 1, 0.5);
  sigma_->setSuffix(tr(" sigma"));
  form->addRow(trajectory_);
  form->addRow(tr("ellipsoids"), sigma_);
  layout->addLayout(form);
  status_ = new QLabel(this);
  status_->setObjectName("mapLayersStatus");
  status_->setWordWrap(true);
  layout->addWidget(status_);
  layout->addStretch(1);

  for (QCheckBox* box : {arrows_, streamlines_, path_, trajectory_})
    connect(box, &QCheckBox::toggled, this, &MapLayersPanel::readUi);
  connect(spacing_, qOverload<int>(&QSpinBox::valueChanged), this, &MapLayersPanel::readUi);
  for (QDoubleSpinBox* box : {length_, goal_[0], goal_[1], goal_[2], sigma_})
    connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &MapLayersPanel::readUi);
}

void MapLayersPanel::readUi() {
  MapLayerOptions o = options_;
  o.arrows = arrows_->isChecked();
  o.arrow_spacing_cells = spacing_->value();
  o.streamlines = streamlines_->isChecked();
  o.streamline_length = length_->value();
  o.path = path_->isChecked();
  o.goal = {goal_[0]->value(), goal_[1]->value(), goal_[2]->value()};
  o.trajectory = trajectory_->isChecked();
  o.sigma_scale = sigma_->value();
  options_ = o;
  recompute();
}

void MapLayersPanel::writeUi() {
  const QSignalBlocker blockers[] = {QSignalBlocker(arrows_),      QSignalBlocker(spacing_),
                                     QSignalBlocker(streamlines_), QSignalBlocker(length_),
                                     QSignalBlocker(path_),        QSignalBlocker(goal_[0]),
                                     QSignalBlocker(goal_[1]),     QSignalBlocker(goal_[2]),
                                     QSignalBlocker(trajectory_),  QSignalBlocker(sigma_)};
  arrows_->setChecked(options_.arrows);
  spacing_->setValue(options_.arrow_spacing_cells);
  streamlines_->setChecked(options_.streamlines);
  length_->setValue(options_.streamline_length);
  path_->setChecked(options_.path);
  for (int i = 0; i < 3; ++i)
    goal_[i]->setValue(options_.goal[i]);
  trajectory_->setChecked(options_.trajectory);
  sigma_->setValue(options_.sigma_scale);
  goal_note_->setText(picked_ ? tr("goal: the picked cell (%1, %2, %3)")
                                    .arg(picked_->center.x(), 0, 'f', 2)
                                    .arg(picked_->center.y(), 0, 'f', 2)
                                    .arg(picked_->center.z(), 0, 'f', 2)
                              : tr("goal: the point above (pick a cell to use it instead)"));
}

void MapLayersPanel::setOptions(const MapLayerOptions& options) {
  options_ = options;
  writeUi();
  recompute();
}

void MapLayersPanel::setPickedCell(const PickedCell& cell) {
  const bool had = picked_.has_value();
  if (cell.valid)
    picked_ = cell;
  else
    picked_.reset();
  writeUi();
  if ((had || cell.valid) && (options_.path || options_.streamlines))
    recompute();
}

std::optional<double> MapLayersPanel::clipZ() const {
  const SceneSpec& scene = views_.mapView().scene();
  return scene.voxels.empty() ? std::nullopt : scene.voxels.front().max_z;
}

void MapLayersPanel::recompute() {
  refreshTrajectory();
  ++requested_;
  SceneView& view = views_.mapView();
  const bool analysis = options_.arrows || options_.streamlines || options_.path;
  if (!analysis || !session_.currentMap()) {
    // Nothing to compute: drop the overlays now (a running job's result is stale by its id).
    pending_ = false;
    setOverlay(view, kArrowsOverlay, {});
    setOverlay(view, kStreamlinesOverlay, {});
    setOverlay(view, kPathOverlay, {});
    job_status_ = analysis ? tr("no map yet for this step") : QString();
    status_->setText(status());
    emit layersUpdated();
    return;
  }
  if (in_flight_) {
    pending_ = true;  // Started when the running job ends: the newest request wins.
    return;
  }
  startJob();
}

void MapLayersPanel::startJob() {
  pending_ = false;
  MapLayerJob job;
  job.id = requested_;
  job.map = session_.currentMap();
  job.clip_z = clipZ();
  job.options = options_;
  if (const auto cloud = session_.stopCloudWorld(session_.currentStep()))
    job.start = scannerPositionOf(*cloud);
  job.goal = picked_ ? picked_->center : options_.goal;
  if (picked_)
    job.picked = picked_->key;
  if (field_ && field_map_ == job.map && field_clip_ == job.clip_z)
    job.field = field_;
  job_status_ = tr("computing...");
  status_->setText(status());
  in_flight_ = true;
  watcher_->setFuture(QtConcurrent::run([job] { return computeMapLayers(job); }));
}

void MapLayersPanel::onJobFinished() {
  in_flight_ = false;
  const MapLayerResult result = watcher_->result();
  if (result.field) {
    field_map_ = result.map;
    field_clip_ = result.clip_z;
    field_ = result.field;
  }
  if (result.id == requested_)
    apply(result);
  else if (pending_)
    startJob();
}

void MapLayersPanel::apply(const MapLayerResult& result) {
  SceneView& view = views_.mapView();
  last_arrows_ = result.arrows;
  setOverlay(view, kArrowsOverlay, arrowsScene());
  SceneSpec lines;
  if (result.streamlines)
    lines.streamlines.push_back(*result.streamlines);
  setOverlay(view, kStreamlinesOverlay, lines);
  SceneSpec path;
  if (result.path)
    path.paths.push_back(*result.path);
  setOverlay(view, kPathOverlay, path);
  job_status_ = result.message;
  status_->setText(status());
  emit layersUpdated();
}

SceneSpec MapLayersPanel::arrowsScene() const {
  std::optional<ArrowLayer> arrows = options_.arrows ? last_arrows_ : std::nullopt;
  if (arrows)
    arrows->color_map = views_.colorMap();  // the map view's colour map
  return sceneOf(arrows);
}

double trajectoryMarkerRadius(const VoxelGrid* map) {
  if (!map)
    return 0.0;  // the layer's own choice, from the trajectory's extent
  const Aabb box = metricBoundsOf(map->bounds(), map->resolution());
  const double extent = box.isEmpty() ? 0.0 : (box.max - box.min).maxCoeff();
  // Sized from the map, not from the stops' few metres, and at least 2.5 cells: the poses lie
  // at the robot's base, inside the floor cells, and a smaller sphere stays hidden in them.
  return std::max({0.02, 0.012 * extent, 2.5 * map->resolution()});
}

void MapLayersPanel::refreshTrajectory() {
  SceneSpec spec;
  trajectory_status_.clear();
  if (options_.trajectory) {
    if (!session_.hasSweeps()) {
      trajectory_status_ = tr("trajectory: needs the stops (a map file alone has none)");
    } else {
      auto stops = std::make_shared<std::vector<TrajectoryStop>>();
      const int last = std::min(session_.currentStep(), session_.completedSteps() - 1);
      for (int k = 0; k <= last; ++k)
        stops->push_back(trajectoryStopOf(session_.result(k)->record));
      trajectory_status_ = tr("trajectory: %1 registered stops").arg(stops->size());
      if (!stops->empty()) {
        TrajectoryLayer layer;
        layer.stops = stops;
        layer.sigma_scale = options_.sigma_scale;
        layer.marker_radius = trajectoryMarkerRadius(session_.currentMap().get());
        spec.trajectories.push_back(layer);
      }
    }
  }
  setOverlay(views_.mapView(), kTrajectoryOverlay, spec);
}

bool MapLayersPanel::isBusy() const {
  return in_flight_ || pending_;
}

void MapLayersPanel::waitForIdle() {
  while (isBusy()) {
    watcher_->waitForFinished();
    QCoreApplication::processEvents();
  }
  QCoreApplication::processEvents();
}

QString MapLayersPanel::status() const {
  QStringList parts;
  for (const QString& s : {job_status_, trajectory_status_}) {
    if (!s.isEmpty())
      parts << s;
  }
  return parts.join('\n');
}

}  // namespace pvgrid::widgets
