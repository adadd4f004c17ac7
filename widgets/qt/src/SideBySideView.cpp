#include "pvgrid/widgets/SideBySideView.h"

#include <algorithm>
#include <limits>

#include <QHBoxLayout>
#include <QSplitter>

#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/widgets/SceneView.h"
#include "pvgrid/widgets/WorkbenchSession.h"

namespace pvgrid::widgets {

SideBySideView::SideBySideView(WorkbenchSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* splitter = new QSplitter(Qt::Horizontal, this);
  cloud_view_ = new SceneView(splitter);
  map_view_ = new SceneView(splitter);
  cloud_view_->setObjectName("cloudView");
  map_view_->setObjectName("mapView");
  splitter->addWidget(cloud_view_);
  splitter->addWidget(map_view_);
  layout->addWidget(splitter);

  map_view_->shareCamera(cloud_view_);
  connect(cloud_view_, &SceneView::cameraInteraction, this, [this] {
    if (linked_)
      map_view_->render();
  });
  connect(map_view_, &SceneView::cameraInteraction, this, [this] {
    if (linked_)
      cloud_view_->render();
  });
  connect(&session_, &WorkbenchSession::datasetChanged, this,
          [this] { showStep(session_.currentStep(), true); });
  connect(&session_, &WorkbenchSession::stepChanged, this,
          [this](int step) { showStep(step, false); });
}

void SideBySideView::setThreshold(const ProbabilityRange& range) {
  range_ = range;
  refresh();
}

void SideBySideView::setContextVisible(bool free, bool unknown) {
  show_free_ = free;
  show_unknown_ = unknown;
  refresh();
}

void SideBySideView::setMaxHeight(std::optional<double> max_z) {
  max_z_ = max_z;
  refresh();
}

void SideBySideView::refresh() {
  showStep(session_.currentStep(), false);
}

void SideBySideView::setCamerasLinked(bool linked) {
  if (linked == linked_)
    return;
  linked_ = linked;
  map_view_->shareCamera(linked ? cloud_view_ : nullptr);
}

void SideBySideView::setCameraPreset(CameraPreset preset) {
  if (!linked_) {
    cloud_view_->setCameraPreset(preset);
    map_view_->setCameraPreset(preset);
    return;
  }
  // One camera for both views: fitted to both views' data, so neither is cut off.
  cloud_view_->fitCameraTo(preset, bothViewsBounds());
  map_view_->render();
}

Aabb SideBySideView::bothViewsBounds() const {
  Aabb both = cloud_view_->dataBounds();
  both.extend(map_view_->dataBounds());
  return both;
}

SceneSpec SideBySideView::cloudScene(int step) const {
  SceneSpec spec;
  if (step < 0 || step >= session_.stepCount())
    return spec;
  CloudLayer layer;
  layer.cloud = session_.stopCloudWorld(step);
  if (!layer.cloud) {
    spec.title = "no sweeps: a map file alone";
    spec.show_axes = false;  // axes around nothing would be a lone dot
    return spec;
  }
  layer.max_z = max_z_;
  layer.color_by = ColorBy::Height;
  layer.color_map = color_map_;
  layer.color_range = heightRange();
  layer.name = "height";
  spec.clouds.push_back(layer);
  spec.title = "stop " + std::to_string(step) + ": raw cloud";
  return spec;
}

std::optional<std::pair<double, double>> SideBySideView::heightRange() const {
  const int last = session_.completedSteps() - 1;
  const std::shared_ptr<const VoxelGrid> map = last >= 0 ? session_.mapAfter(last) : nullptr;
  if (!map)
    return std::nullopt;
  if (map != height_.map.lock()) {
    height_ = {map, std::nullopt};
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    map->forEachCell([&](const VoxelKey& key, float log_odds) {
      if (log_odds > 0.0f) {
        const double z = map->centerOf(key).z();
        lo = std::min(lo, z);
        hi = std::max(hi, z);
      }
    });
    const double half = 0.5 * map->resolution();
    if (lo <= hi)
      height_.z = std::make_pair(lo - half, hi + half);
  }
  std::optional<std::pair<double, double>> z = height_.z;
  if (z && max_z_)
    z->second = std::max(z->first, std::min(z->second, *max_z_));
  return z;
}

void SideBySideView::setColorMap(ColorMapName color_map) {
  if (color_map == color_map_)
    return;
  color_map_ = color_map;
  refresh();
  emit colorMapChanged(color_map);
}

SceneSpec SideBySideView::mapScene(int step) const {
  SceneSpec spec;
  if (step < 0 || step >= session_.stepCount())
    return spec;
  if (auto map = session_.mapAfter(step)) {
    VoxelLayer layer;
    layer.grid = map;
    layer.range = range_;
    layer.max_z = max_z_;
    layer.show_free = show_free_;
    layer.show_unknown = show_unknown_;
    layer.color_map = color_map_;
    spec.voxels.push_back(layer);
    if (const StepResult* result = session_.result(step)) {
      spec.title = "map after step " + std::to_string(step) + " (" + result->record.filter + ")";
    } else {
      spec.title = "map file";
    }
    return spec;
  }
  auto merged = std::make_shared<Cloud>();
  for (int k = 0; k <= step; ++k)
    merged->append(*session_.stopCloudWorld(k), k);
  CloudLayer layer;
  layer.cloud = merged;
  layer.color_by = ColorBy::Stop;
  layer.name = "stop";
  layer.point_size = 1.5;
  spec.clouds.push_back(layer);
  spec.title = "registering... stops 0-" + std::to_string(step) + " at odometry";
  return spec;
}

void SideBySideView::showStep(int step, bool refit) {
  const SceneSpec cloud_scene = cloudScene(step);
  cloud_view_->showScene(cloud_scene, refit);
  const SceneSpec map_scene = mapScene(step);
  const std::shared_ptr<const VoxelGrid> map =
      map_scene.voxels.empty() ? nullptr : map_scene.voxels.front().grid;
  const bool same_count =
      map == counted_.map && range_ == counted_.range && max_z_ == counted_.max_z;
  if (!same_count) {
    shown_cells_ = 0;
    if (map) {
      const std::int32_t top = max_z_ ? highestCellAtOrBelow(*max_z_, map->resolution())
                                      : std::numeric_limits<std::int32_t>::max();
      map->forEachCell([&](const VoxelKey& key, float log_odds) {
        if (key.z > top)
          return;
        if (range_.contains(probabilityOf(log_odds, map->options().tau)))
          ++shown_cells_;
      });
    }
    counted_ = {map, range_, max_z_};
  }
  map_view_->showScene(map_scene, refit);
  if (linked_ && (refit || !fitted_both_)) {
    // Each view fitted the shared camera to its own data: fit it to both.
    const Aabb both = bothViewsBounds();
    if (!both.isEmpty()) {
      cloud_view_->fitCameraTo(cloud_scene.camera, both);
      fitted_both_ = true;
    }
  }
  emit shown();
}

}  // namespace pvgrid::widgets
