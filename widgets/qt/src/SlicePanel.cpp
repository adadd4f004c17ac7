#include "pvgrid/widgets/SlicePanel.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ValueBoxes.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/dataset/Dataset.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/scene/SceneSpec.h"
#include "pvgrid/sweep/Cloud.h"
#include "pvgrid/widgets/SceneView.h"
#include "pvgrid/widgets/SideBySideView.h"
#include "pvgrid/widgets/SliceComputer.h"
#include "pvgrid/widgets/SlicePlaneWidget.h"
#include "pvgrid/widgets/SliceView2D.h"
#include "pvgrid/widgets/WorkbenchSession.h"

namespace pvgrid::widgets {
namespace {

/// Steps of the offset slider over the offset range.
constexpr int kSliderSteps = 1000;
/// The name of the overlay in the map view.
const char* const kOverlay = "slice";
/// Opacity of the plane widget's plane without the slice, and over it.
constexpr double kPlane = 0.15;
constexpr double kFaintPlane = 0.04;

QString vectorText(const Eigen::Vector3d& v, int decimals) {
  return QStringLiteral("(%1, %2, %3)")
      .arg(v.x(), 0, 'f', decimals)
      .arg(v.y(), 0, 'f', decimals)
      .arg(v.z(), 0, 'f', decimals);
}

}  // namespace

SlicePanel::SlicePanel(WorkbenchSession& session, SideBySideView& views, SliceView2D& view_2d,
                       QWidget* parent)
    : QWidget(parent), session_(session), views_(views), view_2d_(view_2d) {
  auto* layout = new QVBoxLayout(this);
  auto* axes = new QHBoxLayout;
  axes->addWidget(new QLabel(tr("Normal:"), this));
  presets_ = new QButtonGroup(this);
  const char* names[] = {"X", "Y", "Z"};
  for (int k = 0; k < 3; ++k) {
    auto* button = new QPushButton(tr(names[k]), this);
    button->setCheckable(true);
    button->setToolTip(
        tr("Slice normal to %1 through the centre of the map (z: at the sensor's height)")
            .arg(names[k]));
    presets_->addButton(button, k);
    axes->addWidget(button);
  }
  layout->addLayout(axes);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(0, kSliderSteps);
  slider_->setToolTip(tr("Offset of the plane along its normal, over the map's bounds"));
  layout->addWidget(slider_);
  offset_ = new QDoubleSpinBox(this);
  offset_->setPrefix(tr("offset "));
  offset_->setSuffix(tr(" m"));
  offset_->setDecimals(3);
  guardValueBox(offset_);
  layout->addWidget(offset_);
  show_3d_ = new QCheckBox(tr("Show in 3D"), this);
  // Off at first: over the map view the slice hides what lies below it (the floor, the
  // trajectory) and keeps the view full when the threshold selects nothing.
  show_3d_->setChecked(false);
  layout->addWidget(show_3d_);
  show_widget_ = new QCheckBox(tr("Plane handle in the map view"), this);
  show_widget_->setToolTip(tr("Drag the plane to move it, its arrow to rotate it"));
  show_widget_->setChecked(false);  // its translucent plane washes out the colours under it
  layout->addWidget(show_widget_);
  info_ = new QLabel(this);
  info_->setWordWrap(true);
  layout->addWidget(info_);
  layout->addStretch(1);

  computer_ = new SliceComputer(this);
  plane_widget_ = new SlicePlaneWidget(views_.mapView(), this);
  connect(computer_, &SliceComputer::finished, this, &SlicePanel::showResult);
  connect(plane_widget_, &SlicePlaneWidget::planeMoved, this, [this](const SlicePlane& plane) {
    point_ = plane.point;
    normal_ = plane.normal;
    has_plane_ = true;
    applyPlane(true);
  });
  connect(presets_, &QButtonGroup::idClicked, this,
          [this](int id) { setAxisPreset(static_cast<SliceAxis>(id)); });
  connect(slider_, &QSlider::valueChanged, this, [this](int step) {
    const auto [lo, hi] = offsetRange();
    setOffset(lo + (hi - lo) * step / kSliderSteps);
  });
  connect(offset_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &SlicePanel::setOffset);
  connect(show_3d_, &QCheckBox::toggled, this, &SlicePanel::setShownIn3D);
  connect(show_widget_, &QCheckBox::toggled, this, &SlicePanel::refreshOverlay);
  connect(&session_, &WorkbenchSession::datasetChanged, this, [this] {
    new_source_ = true;
    followMap();
  });
  connect(&session_, &WorkbenchSession::stepChanged, this, &SlicePanel::followMap);
  connect(&views_, &SideBySideView::colorMapChanged, this, [this](ColorMapName color_map) {
    if (!slice_)
      return;
    view_2d_.setSlice(slice_, color_map);
    if (slice_->isEmpty())
      view_2d_.setNote(tr("the plane misses the map"));
    refreshOverlay();
  });
  followMap();
  refreshControls();
}

SlicePanel::~SlicePanel() = default;

void SlicePanel::setPlane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  const double length = normal.norm();
  if (!(length > 0.0) || !std::isfinite(length) || !point.allFinite())
    return;
  point_ = point;
  normal_ = normal / length;
  has_plane_ = true;
  applyPlane(false);
}

void SlicePanel::setAxisPreset(SliceAxis axis) {
  normal_ = Eigen::Vector3d::Unit(static_cast<int>(axis));
  if (!bounds_.isEmpty())
    point_ = defaultPoint();
  has_plane_ = true;
  applyPlane(false);
}

Eigen::Vector3d SlicePanel::defaultPoint() const {
  if (bounds_.isEmpty())
    return point_;
  Eigen::Vector3d point = 0.5 * (bounds_.min + bounds_.max);
  // A plain cloud's origins are where its rays are cast from, not a scanner: keep the centre.
  const Dataset* dataset = session_.dataset();
  if (!dataset || dataset->kind == DatasetKind::Cloud)
    return point;
  const std::shared_ptr<const Cloud> cloud = session_.stopCloudWorld(session_.currentStep());
  if (!cloud || cloud->origins.empty())
    return point;
  double z = 0.0;
  for (const Eigen::Vector3f& origin : cloud->origins)
    z += origin.z();
  z /= static_cast<double>(cloud->origins.size());
  if (z >= bounds_.min.z() && z <= bounds_.max.z())
    point.z() = z;
  return point;
}

void SlicePanel::setOffset(double metres) {
  if (!std::isfinite(metres))
    return;
  if (!bounds_.isEmpty()) {
    const auto [lo, hi] = offsetRange();
    metres = std::clamp(metres, lo, hi);
  }
  point_ += (metres - offset()) * normal_;
  has_plane_ = true;
  applyPlane(false);
}

double SlicePanel::offset() const {
  return normal_.dot(point_);
}

std::pair<double, double> SlicePanel::offsetRange() const {
  if (bounds_.isEmpty())
    return {0.0, 0.0};
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? bounds_.max.x() : bounds_.min.x(),
                                 (c & 2) ? bounds_.max.y() : bounds_.min.y(),
                                 (c & 4) ? bounds_.max.z() : bounds_.min.z());
    lo = std::min(lo, normal_.dot(corner));
    hi = std::max(hi, normal_.dot(corner));
  }
  return {lo, hi};
}

void SlicePanel::setShownIn3D(bool shown) {
  shown_in_3d_ = shown;
  {
    const QSignalBlocker block(show_3d_);
    show_3d_->setChecked(shown);
  }
  refreshOverlay();
}

bool SlicePanel::isShownIn3D() const {
  return shown_in_3d_;
}

void SlicePanel::setPlaneHandleShown(bool shown) {
  show_widget_->setChecked(shown);  // toggled() refreshes the overlay
}

bool SlicePanel::isPlaneHandleShown() const {
  return show_widget_->isChecked();
}

bool SlicePanel::waitForSlice(int timeout_ms) {
  return computer_->waitForIdle(timeout_ms);
}

void SlicePanel::followMap() {
  const std::shared_ptr<const VoxelGrid> map = session_.currentMap();
  const QString no_map_note =
      session_.stepCount() ? tr("no map yet for this step") : tr("no slice: open a map");
  if (map == map_) {
    if (!map_)
      view_2d_.setNote(no_map_note);  // still none, but a dataset may have been opened
    return;
  }
  map_ = map;
  if (!map_) {
    computer_->cancel();
    slice_.reset();
    view_2d_.setSlice(nullptr);
    view_2d_.setNote(no_map_note);
    refreshOverlay();
    refreshControls();
    emit sliceChanged();
    return;
  }
  bounds_ = metricBoundsOf(map_->bounds(), map_->resolution());
  plane_widget_->placeOn(bounds_);
  const auto [lo, hi] = offsetRange();
  const bool cuts = offset() >= lo && offset() <= hi;
  if (!bounds_.isEmpty() && (!has_plane_ || (new_source_ && !cuts))) {
    // A first map, or a new one the old plane misses: horizontal, at the sensor's height.
    point_ = defaultPoint();
    normal_ = Eigen::Vector3d::UnitZ();
    has_plane_ = true;
  }
  new_source_ = false;
  applyPlane(false);
}

void SlicePanel::applyPlane(bool from_widget) {
  if (!from_widget)
    plane_widget_->setPlane({point_, normal_});
  refreshControls();
  if (map_)
    computer_->request(map_, {point_, normal_});
}

void SlicePanel::showResult(const SliceResult& result) {
  if (result.map != map_)
    return;  // computed for a map the session has left
  if (!result.error.isEmpty()) {
    info_->setText(tr("Slice failed: %1").arg(result.error));
    return;
  }
  slice_ = result.slice;
  view_2d_.setSlice(slice_, views_.colorMap());
  if (slice_->isEmpty())
    view_2d_.setNote(tr("the plane misses the map"));
  refreshOverlay();
  refreshControls();
  info_->setText(info_->text() + tr("\n%1 x %2 pixels of %3 m, sliced in %4 ms")
                                     .arg(slice_->width)
                                     .arg(slice_->height)
                                     .arg(slice_->pixel_size, 0, 'g', 3)
                                     .arg(result.milliseconds, 0, 'f', 1));
  emit sliceChanged();
}

void SlicePanel::refreshControls() {
  const QSignalBlocker b1(slider_);
  const QSignalBlocker b2(offset_);
  presets_->setExclusive(false);
  for (int k = 0; k < 3; ++k)
    presets_->button(k)->setChecked(std::abs(normal_[k]) == 1.0);
  presets_->setExclusive(true);
  const auto [lo, hi] = offsetRange();
  const bool have_map = map_ && !bounds_.isEmpty();
  slider_->setEnabled(have_map);
  offset_->setEnabled(have_map);
  offset_->setRange(lo, hi);
  offset_->setSingleStep(map_ ? map_->resolution() : 0.05);
  offset_->setValue(offset());
  slider_->setValue(
      hi > lo ? static_cast<int>(std::lround((offset() - lo) / (hi - lo) * kSliderSteps)) : 0);
  info_->setText(
      tr("Plane through %1 m, normal %2").arg(vectorText(point_, 3), vectorText(normal_, 3)));
}

void SlicePanel::refreshOverlay() {
  const bool drawn = shown_in_3d_ && slice_ && !slice_->isEmpty();
  SceneSpec overlay;
  if (drawn) {
    SliceLayer layer;
    layer.slice = slice_;
    layer.color_map = view_2d_.colorMap();
    overlay.slices.push_back(layer);
  }
  plane_widget_->setPlaneOpacity(drawn ? kFaintPlane : kPlane);
  plane_widget_->setVisible(show_widget_->isChecked() && map_ != nullptr);
  views_.mapView().setOverlay(kOverlay, overlay);
}

}  // namespace pvgrid::widgets
