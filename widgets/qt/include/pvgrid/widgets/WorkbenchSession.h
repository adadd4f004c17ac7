#pragma once
/// \file WorkbenchSession.h
/// What the workbench has open: the dataset, the current step, and the per-step data the views
/// show. Views and panels observe it through signals; they never own data.

#include <QObject>
#include <QString>

#include <memory>
#include <vector>

#include "pvgrid/dataset/Dataset.h"

namespace pvgrid::widgets {

/// The open dataset and the step the user is looking at.
class WorkbenchSession : public QObject {
  Q_OBJECT
 public:
  explicit WorkbenchSession(QObject* parent = nullptr);
  ~WorkbenchSession() override;

  /// Replaces the open dataset (the previous one is dropped) and goes to the last step.
  void setDataset(std::shared_ptr<const Dataset> dataset, const QString& path);
  /// The open dataset, or nullptr.
  const Dataset* dataset() const { return dataset_.get(); }
  /// The path it was opened from.
  const QString& path() const { return path_; }
  /// Number of steps (stops); 0 when nothing is open.
  int stepCount() const;
  /// The current step k (0-based), -1 when nothing is open.
  int currentStep() const { return step_; }
  /// Goes to step k (clamped to the valid range); emits stepChanged when it changes.
  void setCurrentStep(int k);

  /// Stop k's beams in the world frame at its current pose estimate (cached).
  std::shared_ptr<const Cloud> stopCloudWorld(int k) const;
  /// Stop k's raw beams in its own robot frame (cached).
  std::shared_ptr<const Cloud> stopCloudRaw(int k) const;
  /// The pose estimate of stop k in the world frame.
  Pose stopPose(int k) const;

 signals:
  /// A new dataset was opened.
  void datasetChanged();
  /// The current step changed.
  void stepChanged(int step);

 private:
  std::shared_ptr<const Dataset> dataset_;
  QString path_;
  int step_ = -1;
  mutable std::vector<std::shared_ptr<const Cloud>> raw_clouds_;
  mutable std::vector<std::shared_ptr<const Cloud>> world_clouds_;
};

}  // namespace pvgrid::widgets
