#include "pvgrid/widgets/WorkbenchSession.h"

#include <algorithm>

namespace pvgrid::widgets {

WorkbenchSession::WorkbenchSession(QObject* parent) : QObject(parent) {}

WorkbenchSession::~WorkbenchSession() = default;

void WorkbenchSession::setDataset(std::shared_ptr<const Dataset> dataset, const QString& path) {
  dataset_ = std::move(dataset);
  path_ = path;
  const std::size_t n = dataset_ ? dataset_->stops.size() : 0;
  raw_clouds_.assign(n, nullptr);
  world_clouds_.assign(n, nullptr);
  step_ = static_cast<int>(n) - 1;
  emit datasetChanged();
  emit stepChanged(step_);
}

int WorkbenchSession::stepCount() const {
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

std::shared_ptr<const Cloud> WorkbenchSession::stopCloudRaw(int k) const {
  if (k < 0 || k >= stepCount())
    return nullptr;
  auto& cached = raw_clouds_[k];
  if (!cached)
    cached = std::make_shared<const Cloud>(dataset_->stopCloud(k));
  return cached;
}

std::shared_ptr<const Cloud> WorkbenchSession::stopCloudWorld(int k) const {
  if (k < 0 || k >= stepCount())
    return nullptr;
  auto& cached = world_clouds_[k];
  if (!cached) {
    Cloud world = stopCloudRaw(k)->transformed(stopPose(k));
    world.stop_indices.assign(world.size(), k);
    cached = std::make_shared<const Cloud>(std::move(world));
  }
  return cached;
}

Pose WorkbenchSession::stopPose(int k) const {
  return dataset_->odometryPose(k);
}

}  // namespace pvgrid::widgets
