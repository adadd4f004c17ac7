#include "pvgrid/widgets/CellPickPanel.h"

#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>

#include "pvgrid/scene/SceneSpec.h"
#include "pvgrid/widgets/SceneView.h"
#include "pvgrid/widgets/SideBySideView.h"
#include "pvgrid/widgets/ViewPicking.h"
#include "pvgrid/widgets/WorkbenchSession.h"

namespace pvgrid::widgets {
namespace {

/// The outline of a cell: its 12 edges, 4 % outside the faces so they are not hidden by them.
SceneSpec outlineOf(const Eigen::Vector3d& center, double resolution) {
  const double h = 0.52 * resolution;
  const auto corner = [&](int i) {
    return Eigen::Vector3d(center.x() + ((i & 1) ? h : -h), center.y() + ((i & 2) ? h : -h),
                           center.z() + ((i & 4) ? h : -h));
  };
  auto lines = std::make_shared<std::vector<Streamline>>();
  for (int i = 0; i < 8; ++i) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (i & bit)
        continue;  // Each edge once: from the corner with the bit clear.
      Streamline edge;
      edge.points = {corner(i), corner(i | bit)};
      edge.length = 2.0 * h;
      lines->push_back(std::move(edge));
    }
  }
  StreamlineLayer layer;
  layer.lines = lines;
  layer.color = {1.0, 0.05, 0.85};
  layer.line_width = 4.0;
  SceneSpec spec;
  spec.streamlines.push_back(layer);
  return spec;
}

}  // namespace

CellPickPanel::CellPickPanel(WorkbenchSession& session, SideBySideView& views, QWidget* parent)
    : QWidget(parent), session_(session), views_(views) {
  auto* layout = new QVBoxLayout(this);
  info_ = new QLabel(this);
  info_->setObjectName("pickInfo");
  info_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  info_->setWordWrap(true);
  layout->addWidget(info_);
  clear_ = new QPushButton(tr("Clear pick"), this);
  layout->addWidget(clear_);
  layout->addStretch(1);

  clicks_ = new ClickWatcher(views_.mapView(), this);
  connect(clicks_, &ClickWatcher::clicked, this, [this](const QPoint& p) { pickAt(p); });
  connect(clear_, &QPushButton::clicked, this, &CellPickPanel::clearPick);
  connect(&session_, &WorkbenchSession::stepChanged, this, &CellPickPanel::refreshForStep);
  connect(&session_, &WorkbenchSession::stepCompleted, this, [this](int k) {
    if (k == session_.currentStep())
      refreshForStep();
  });
  connect(&session_, &WorkbenchSession::datasetChanged, this, [this] {
    clouds_.clear();
    sources_.clear();
    clearPick();
  });
  info_->setText(pickedCellText(picked_));
}

CellPickPanel::~CellPickPanel() = default;

PickedCell CellPickPanel::pickCell(const Eigen::Vector3d& world) {
  const auto map = session_.currentMap();
  if (!map) {
    clearPick();
    return picked_;
  }
  show(describe(map->keyOf(world)));
  return picked_;
}

PickedCell CellPickPanel::pickAt(const QPoint& view_pixel) {
  const auto map = session_.currentMap();
  if (!map) {
    clearPick();
    return picked_;
  }
  const ProbabilityRange range = views_.threshold();
  const SceneSpec& scene = views_.mapView().scene();
  const std::optional<double> max_z =
      scene.voxels.empty() ? std::nullopt : scene.voxels.front().max_z;
  const double res = map->resolution();
  VoxelKey key;
  // The cell behind the face: half a cell into the surface across the face (the direction of
  // the view ray's component into it). Of the two cells the face separates, an exposed face has
  // exactly one the map view draws: the one taken, whichever way the face's normal points (the
  // picker may report a back face at an edge). The picker's tolerance can put the point just
  // beyond the face's edge, so the cells next to it in the face's plane are tried too, nearest
  // first. Only an axis-aligned face on a cell boundary counts, so overlays (outlines, arrows,
  // paths) and the translucent free / unknown hulls are looked through.
  const auto drawn = [&](const VoxelKey& k) {
    return map->cell(k).observed && range.contains(map->probability(k)) &&
           (!max_z || k.z <= highestCellAtOrBelow(*max_z, map->resolution()));
  };
  const auto accept = [&](const SurfaceHit& hit) {
    int axis = 0;
    if (hit.normal.cwiseAbs().maxCoeff(&axis) < 0.99)
      return false;
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    Eigen::Vector3d across = Eigen::Vector3d::Zero();
    across[axis] = hit.ray[axis] >= 0.0 ? 0.5 * res : -0.5 * res;
    double best = 0.25 * res;  // Farthest the point may lie outside the face's rectangle.
    bool found = false;
    for (const Eigen::Vector3d& step : {across, Eigen::Vector3d(-across)}) {
      const VoxelKey behind = map->keyOf(hit.point + step);
      if (std::abs(std::abs(hit.point[axis] - map->centerOf(behind)[axis]) - 0.5 * res) >
          0.01 * res)
        continue;
      for (int du = -1; du <= 1; ++du) {
        for (int dv = -1; dv <= 1; ++dv) {
          VoxelKey k = behind;
          k[u] += du;
          k[v] += dv;
          const Eigen::Vector3d c = map->centerOf(k);
          const double outside =
              std::max(std::abs(hit.point[u] - c[u]), std::abs(hit.point[v] - c[v])) - 0.5 * res;
          if (std::max(outside, 0.0) < best - 1e-12 && drawn(k)) {
            best = std::max(outside, 0.0);
            key = k;
            found = true;
          }
        }
      }
      if (found && best == 0.0)
        break;
    }
    return found;
  };
  std::optional<Eigen::Vector3d> surface;
  if (const std::optional<SurfaceHit> hit = pickFace(views_.mapView(), view_pixel, accept)) {
    surface = hit->point;
  } else if ((surface = surfacePointAt(views_.mapView(), view_pixel))) {
    // The picker's ray can miss a face one pixel thin that the rasteriser drew: then the depth
    // buffer's point, and the first drawn cell from a quarter cell before it along the view ray.
    const Eigen::Vector3d ray = viewRayAt(views_.mapView(), view_pixel);
    bool found = false;
    for (double t = -0.25 * res; t <= 0.75 * res && !found; t += 0.05 * res) {
      key = map->keyOf(*surface + t * ray);
      found = drawn(key);
    }
    if (!found)
      surface.reset();
  }
  if (!surface) {
    clearPick();
    return picked_;
  }
  PickedCell cell = describe(key);
  cell.surface_point = surface;
  show(cell);
  return picked_;
}

void CellPickPanel::clearPick() {
  picked_ = PickedCell{};
  if (!views_.mapView().overlay(kOverlayName).streamlines.empty())
    views_.mapView().setOverlay(kOverlayName, SceneSpec{});
  info_->setText(pickedCellText(picked_));
  emit cellPicked(picked_);
}

QString CellPickPanel::text() const {
  return info_->text();
}

PickedCell CellPickPanel::describe(const VoxelKey& key) {
  const int step = session_.currentStep();
  const auto map = session_.currentMap();
  PickedCell cell = describeCell(*map, key, step);
  if (!session_.hasSweeps()) {
    cell.history_note = tr("stops: not available (a map file alone has no stops)");
  } else {
    cell.history = cellHistory(stopClouds(step), key, map->options());
  }
  return cell;
}

void CellPickPanel::show(const PickedCell& cell) {
  picked_ = cell;
  const auto map = session_.currentMap();
  views_.mapView().setOverlay(kOverlayName, outlineOf(cell.center, map->resolution()));
  info_->setText(pickedCellText(picked_));
  emit cellPicked(picked_);
}

void CellPickPanel::refreshForStep() {
  if (!picked_.valid)
    return;
  if (!session_.currentMap()) {
    info_->setText(tr("no map yet for step %1").arg(session_.currentStep()));
    return;
  }
  const std::optional<Eigen::Vector3d> surface = picked_.surface_point;
  PickedCell cell = describe(picked_.key);
  cell.surface_point = surface;
  show(cell);
}

const std::vector<Cloud>& CellPickPanel::stopClouds(int last_step) {
  const auto count = static_cast<std::size_t>(std::max(0, last_step + 1));
  clouds_.resize(count);
  sources_.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    std::shared_ptr<const Cloud> source = session_.stopCloudWorld(static_cast<int>(k));
    if (source != sources_[k]) {
      clouds_[k] = source ? *source : Cloud{};
      sources_[k] = std::move(source);
    }
  }
  return clouds_;
}

}  // namespace pvgrid::widgets
