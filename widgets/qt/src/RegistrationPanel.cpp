#include "pvgrid/widgets/RegistrationPanel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>

#include <initializer_list>

#include "ValueBoxes.h"
#include "pvgrid/Units.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/pose/PoseFilter.h"
#include "pvgrid/registration/ScanMatcher.h"
#include "pvgrid/widgets/WorkbenchSession.h"

namespace pvgrid::widgets {
RegistrationPanel::RegistrationPanel(WorkbenchSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
  auto* form = new QFormLayout(this);
  filter_ = new QComboBox(this);
  for (const std::string& name : poseFilterNames())
    filter_->addItem(QString::fromStdString(name));
  filter_->setToolTip(
      tr("rbf: recursive Bayesian filter; brf: single Bayes' rule filtering; "
         "odometry: prior only; matching: scan matching only"));
  mode_ = new QComboBox(this);
  mode_->addItems({"relaxed", "crisp"});
  method_ = new QComboBox(this);
  for (const MatchMethod m :
       {MatchMethod::Gicp, MatchMethod::PointToPlane, MatchMethod::PointToPoint})
    method_->addItem(matchMethodName(m));
  method_->setToolTip(
      tr("scan matching cost (pvgrid build --method): gicp (generalized ICP); point-to-plane; "
         "point-to-point"));
  resolution_ = valueBox(this, 0.01, 1.0, 3, 0.01, tr("cell edge length, metres"));
  hit_ = valueBox(this, 0.501, 0.999, 3, 0.01, tr("probability of a hit"));
  miss_ = valueBox(this, 0.001, 0.499, 3, 0.01, tr("probability of a miss"));
  clamp_min_ = valueBox(this, 0.001, 0.499, 4, 0.01, tr("lower clamping bound"));
  clamp_max_ = valueBox(this, 0.501, 0.999, 4, 0.01, tr("upper clamping bound"));
  tau_ = valueBox(this, 0.05, 20.0, 2, 0.1, tr("relaxation tau of p = 1 / (1 + exp(-L / tau))"));
  epsilon_ = valueBox(this, 0.0, 1.0, 3, 0.01, tr("odometry error coefficient epsilon"));
  odometry_floor_m_ =
      valueBox(this, 0.0, 1.0, 4, 0.001, tr("smallest odometry sigma of x, y, z (metres)"));
  odometry_floor_deg_ =
      valueBox(this, 0.0, 30.0, 5, 0.01, tr("smallest odometry sigma of the rotations (degrees)"));
  measurement_floor_m_ = valueBox(
      this, 0.0, 1.0, 4, 0.001,
      tr("added in quadrature to the matcher's x, y, z sigmas (metres); calibrate per sensor"));
  measurement_floor_deg_ =
      valueBox(this, 0.0, 30.0, 5, 0.01,
               tr("added in quadrature to the matcher's rotation sigmas (degrees)"));
  match_range_ = valueBox(this, 0.0, 1000.0, 1, 1.0,
                          tr("match only hits within this range of the sensor (metres; 0: all)"));
  const auto pair = [this](QDoubleSpinBox* metres, QDoubleSpinBox* degrees) {
    auto* row = new QHBoxLayout;
    row->addWidget(metres);
    row->addWidget(new QLabel(tr("m"), this));
    row->addWidget(degrees);
    row->addWidget(new QLabel(tr("deg"), this));
    return row;
  };
  form->addRow(tr("filter"), filter_);
  form->addRow(tr("mode"), mode_);
  form->addRow(tr("matching"), method_);
  form->addRow(tr("resolution (m)"), resolution_);
  form->addRow(tr("hit"), hit_);
  form->addRow(tr("miss"), miss_);
  form->addRow(tr("clamp min"), clamp_min_);
  form->addRow(tr("clamp max"), clamp_max_);
  form->addRow(tr("tau"), tau_);
  form->addRow(tr("epsilon"), epsilon_);
  form->addRow(tr("odometry floor"), pair(odometry_floor_m_, odometry_floor_deg_));
  form->addRow(tr("meas. floor"), pair(measurement_floor_m_, measurement_floor_deg_));
  form->addRow(tr("match range (m)"), match_range_);
  auto* buttons = new QHBoxLayout;
  rerun_ = new QPushButton(tr("Re-run from this step"), this);
  cancel_ = new QPushButton(tr("Cancel"), this);
  buttons->addWidget(rerun_);
  buttons->addWidget(cancel_);
  form->addRow(buttons);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 100);
  state_ = new QLabel(this);
  state_->setWordWrap(true);
  form->addRow(progress_);
  form->addRow(state_);
  poll_ = new QTimer(this);
  poll_->setInterval(100);

  connect(rerun_, &QPushButton::clicked, this, &RegistrationPanel::rerunFromCurrentStep);
  connect(cancel_, &QPushButton::clicked, this, &RegistrationPanel::cancel);
  connect(poll_, &QTimer::timeout, this, &RegistrationPanel::refreshState);
  connect(&session_, &WorkbenchSession::stepCompleted, this, &RegistrationPanel::refreshState);
  connect(&session_, &WorkbenchSession::datasetChanged, this, [this] { poll_->start(); });
  connect(&session_, &WorkbenchSession::registrationFinished, this, [this] {
    poll_->stop();
    refreshState();
  });
  connect(&session_, &WorkbenchSession::registrationFailed, this,
          [this](const QString& message) { state_->setText(tr("failed: %1").arg(message)); });
  setOptions(session_.registrationOptions());
  refreshState();
}

RegistrationOptions RegistrationPanel::options() const {
  RegistrationOptions options = session_.registrationOptions();
  options.filter = filter_->currentText().toStdString();
  options.occupancy.mode =
      mode_->currentText() == "crisp" ? OccupancyMode::Crisp : OccupancyMode::Relaxed;
  options.occupancy.resolution = resolution_->value();
  options.occupancy.prob_hit = hit_->value();
  options.occupancy.prob_miss = miss_->value();
  options.occupancy.clamp_min = clamp_min_->value();
  options.occupancy.clamp_max = clamp_max_->value();
  options.occupancy.tau = tau_->value();
  options.filter_options.odometry_epsilon = epsilon_->value();
  options.filter_options.odometry_floor_translation = odometry_floor_m_->value();
  options.filter_options.odometry_floor_rotation = degToRad(odometry_floor_deg_->value());
  options.filter_options.measurement_floor_translation = measurement_floor_m_->value();
  options.filter_options.measurement_floor_rotation = degToRad(measurement_floor_deg_->value());
  options.match_max_range = match_range_->value();
  options.matcher.method = parseMatchMethod(method_->currentText().toStdString());
  return options;
}

void RegistrationPanel::setOptions(const RegistrationOptions& options) {
  filter_->setCurrentText(QString::fromStdString(options.filter));
  mode_->setCurrentText(options.occupancy.mode == OccupancyMode::Crisp ? "crisp" : "relaxed");
  resolution_->setValue(options.occupancy.resolution);
  hit_->setValue(options.occupancy.prob_hit);
  miss_->setValue(options.occupancy.prob_miss);
  clamp_min_->setValue(options.occupancy.clamp_min);
  clamp_max_->setValue(options.occupancy.clamp_max);
  tau_->setValue(options.occupancy.tau);
  epsilon_->setValue(options.filter_options.odometry_epsilon);
  odometry_floor_m_->setValue(options.filter_options.odometry_floor_translation);
  odometry_floor_deg_->setValue(radToDeg(options.filter_options.odometry_floor_rotation));
  measurement_floor_m_->setValue(options.filter_options.measurement_floor_translation);
  measurement_floor_deg_->setValue(radToDeg(options.filter_options.measurement_floor_rotation));
  match_range_->setValue(options.match_max_range);
  method_->setCurrentText(matchMethodName(options.matcher.method));
}

void RegistrationPanel::rerunFromCurrentStep() {
  const RegistrationOptions next = options();
  try {
    next.validate();
  } catch (const std::exception& e) {
    state_->setText(tr("invalid options: %1").arg(e.what()));
    return;
  }
  // A new resolution or new occupancy options change every map: start from step 0 then.
  const auto& current = session_.registrationOptions().occupancy;
  const bool same_map =
      current.resolution == next.occupancy.resolution && current.mode == next.occupancy.mode &&
      current.prob_hit == next.occupancy.prob_hit &&
      current.prob_miss == next.occupancy.prob_miss &&
      current.clamp_min == next.occupancy.clamp_min &&
      current.clamp_max == next.occupancy.clamp_max && current.tau == next.occupancy.tau;
  session_.setRegistrationOptions(next);
  session_.rerunFrom(same_map ? session_.currentStep() : 0);
  poll_->start();
}

void RegistrationPanel::cancel() {
  session_.runner().cancel();
}

void RegistrationPanel::refreshState() {
  const int n = session_.stepCount();
  const int done = session_.completedSteps();
  const bool running = session_.runner().isRunning();
  const double fraction = n ? (done + (running ? session_.runner().stepFraction() : 0.0)) / n : 0.0;
  const bool map_only = n > 0 && !session_.hasSweeps();
  const std::shared_ptr<const VoxelGrid> map = map_only ? session_.mapAfter(0) : nullptr;
  if (map) {
    // A map file alone: nothing to register. The fields show the map's own options, read-only.
    const OccupancyOptions& o = map->options();
    resolution_->setValue(o.resolution);
    mode_->setCurrentText(o.mode == OccupancyMode::Crisp ? "crisp" : "relaxed");
    hit_->setValue(o.prob_hit);
    miss_->setValue(o.prob_miss);
    clamp_min_->setValue(o.clamp_min);
    clamp_max_->setValue(o.clamp_max);
    tau_->setValue(o.tau);
    // A map file stores no pose filter or matching method: show none rather than defaults.
    filter_->setCurrentIndex(-1);
    method_->setCurrentIndex(-1);
  }
  for (QWidget* field : std::initializer_list<QWidget*>{
           filter_, mode_, method_, resolution_, hit_, miss_, clamp_min_, clamp_max_, tau_,
           epsilon_, odometry_floor_m_, odometry_floor_deg_, measurement_floor_m_,
           measurement_floor_deg_, match_range_})
    field->setEnabled(!map_only);
  if (showing_map_ && !map_only)
    setOptions(session_.registrationOptions());  // a dataset again: the session's options
  showing_map_ = map_only;
  progress_->setValue(map_only ? 100 : static_cast<int>(fraction * 100));
  cancel_->setEnabled(running);
  rerun_->setEnabled(n > 0 && !map_only);
  state_->setText(n == 0     ? tr("nothing open")
                  : map_only ? tr("a map file alone: nothing to register (its options shown)")
                  : running  ? tr("registering step %1 of %2 ...").arg(done + 1).arg(n)
                             : tr("%1 of %2 steps registered").arg(done).arg(n));
}

}  // namespace pvgrid::widgets
