#include "pvgrid/widgets/WorkbenchSession.h"

#include <algorithm>

namespace pvgrid::widgets {

WorkbenchSession::WorkbenchSession(QObject* parent)
    : QObject(parent), runner_(new RegistrationRunner(this)) {
  connect(runner_, &RegistrationRunner::stepFinished, this, &WorkbenchSession::onStepFinished);
  connect(runner_, &RegistrationRunner::finished, this, &WorkbenchSession::registrationFinished);
  connect(runner_, &RegistrationRunner::failed, this, &WorkbenchSession::registrationFailed);
}

WorkbenchSession::~WorkbenchSession() = default;

void WorkbenchSession::setDataset(std::shared_ptr<const Dataset> dataset, const QString& path) {
  runner_->cancel();
  runner_->waitForFinished();
  dataset_ = std::move(dataset);
  map_file_.reset();
  path_ = path;
  const std::size_t n = dataset_ ? dataset_->stops.size() : 0;
  results_.clear();
  raw_clouds_.assign(n, nullptr);
  odometry_clouds_.assign(n, nullptr);
  step_ = n ? 0 : -1;
  emit datasetChanged();
  emit stepChanged(step_);
  if (dataset_ && n)
    runner_->start(dataset_, options_);
}

void WorkbenchSession::setMap(std::shared_ptr<const VoxelGrid> map, const QString& path) {
  runner_->cancel();
  runner_->waitForFinished();
  dataset_.reset();
  map_file_ = std::move(map);
  path_ = path;
  results_.clear();
  raw_clouds_.clear();
  odometry_clouds_.clear();
  step_ = map_file_ ? 0 : -1;
  emit datasetChanged();
  emit stepChanged(step_);
  if (map_file_)
    emit stepCompleted(0);
}

int WorkbenchSession::stepCount() const {
  if (map_file_)
    return 1;
  return dataset_ ? static_cast<int>(dataset_->stops.size()) : 0;
}

void WorkbenchSession::setCurrentStep(int k) {
  if (stepCount() == 0)
    return;
  k = std::clamp(k, 0, stepCount() - 1);
  if (k == step_)
    return;
  step_ = k;
  emit stepChanged(step_);
}

const StepResult* WorkbenchSession::result(int k) const {
  return k >= 0 && k < completedSteps() ? &results_[k] : nullptr;
}

std::shared_ptr<const VoxelGrid> WorkbenchSession::mapAfter(int k) const {
  if (map_file_)
    return k == 0 ? map_file_ : nullptr;
  const StepResult* r = result(k);
  return r ? r->map : nullptr;
}

std::shared_ptr<const Cloud> WorkbenchSession::stopCloudRaw(int k) const {
  if (!dataset_ || k < 0 || k >= stepCount())
    return nullptr;
  auto& cached = raw_clouds_[k];
  if (!cached)
    cached = std::make_shared<const Cloud>(dataset_->stopCloud(k));
  return cached;
}

std::shared_ptr<const Cloud> WorkbenchSession::stopCloudWorld(int k) const {
  if (!dataset_ || k < 0 || k >= stepCount())
    return nullptr;
  if (const StepResult* r = result(k))
    return r->world_cloud;
  auto& cached = odometry_clouds_[k];
  if (!cached) {
    cached = std::make_shared<const Cloud>(stopCloudRaw(k)->transformed(dataset_->odometryPose(k)));
  }
  return cached;
}

Pose WorkbenchSession::stopPose(int k) const {
  if (const StepResult* r = result(k))
    return r->record.posterior.mean;
  return dataset_ ? dataset_->odometryPose(k) : Pose{};
}

void WorkbenchSession::rerunFrom(int k) {
  if (!dataset_)
    return;
  k = std::clamp(k, 0, completedSteps());
  runner_->cancel();
  runner_->waitForFinished();
  results_.resize(std::min<std::size_t>(results_.size(), k));
  if (results_.empty()) {
    runner_->start(dataset_, options_);
  } else {
    runner_->rerunFrom(k, options_);
  }
  emit stepChanged(step_);
}

void WorkbenchSession::onStepFinished(const StepResult& result) {
  if (result.step != completedSteps())
    return;
  results_.push_back(result);
  emit stepCompleted(result.step);
  // Follow the registration while the user watches its newest step.
  if (step_ == result.step - 1 || step_ == result.step) {
    if (step_ == result.step) {
      emit stepChanged(step_);
    } else {
      setCurrentStep(result.step);
    }
  }
}

}  // namespace pvgrid::widgets
