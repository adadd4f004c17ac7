#pragma once
/// \file WorkbenchSession.h
/// What the workbench has open: the dataset, its registration (run step by step off the GUI
/// thread), the current step, and the per-step data the views show. Views and panels observe it
/// through signals; they never own data.

#include <QObject>
#include <QString>

#include <memory>
#include <vector>

#include "pvgrid/dataset/Dataset.h"
#include "pvgrid/registration/RegistrationOptions.h"
#include "pvgrid/widgets/RegistrationRunner.h"

namespace pvgrid::widgets {

/// The open dataset, its registration and the step the user is looking at.
class WorkbenchSession : public QObject {
  Q_OBJECT
 public:
  explicit WorkbenchSession(QObject* parent = nullptr);
  ~WorkbenchSession() override;

  /// Replaces the open dataset (the previous one is dropped), goes to step 0 and starts
  /// registering it with registrationOptions().
  void setDataset(std::shared_ptr<const Dataset> dataset, const QString& path);
  /// Opens a map file's grid alone (no sweeps): one step whose map is `map`, no registration.
  /// The previous dataset or map is dropped.
  void setMap(std::shared_ptr<const VoxelGrid> map, const QString& path);
  /// True when the session has sweeps (a dataset), false for a map file alone or nothing.
  bool hasSweeps() const { return dataset_ != nullptr; }
  /// The open dataset, or nullptr.
  const Dataset* dataset() const { return dataset_.get(); }
  /// The path it was opened from.
  const QString& path() const { return path_; }
  /// Number of steps (stops); 1 for a map file alone; 0 when nothing is open.
  int stepCount() const;
  /// Steps registered so far (0..completedSteps()-1 have results).
  int completedSteps() const { return static_cast<int>(results_.size()); }
  /// The current step k (0-based), -1 when nothing is open.
  int currentStep() const { return step_; }
  /// Goes to step k (clamped to the valid range); emits stepChanged when it changes.
  void setCurrentStep(int k);

  /// The result of step k, or nullptr while it is not registered yet.
  const StepResult* result(int k) const;
  /// The map as it stood after step k, or nullptr while step k is not registered yet.
  std::shared_ptr<const VoxelGrid> mapAfter(int k) const;
  /// The map the user is looking at: the map after the current step (nullptr while that step is
  /// not registered yet), or the map file's grid.
  std::shared_ptr<const VoxelGrid> currentMap() const { return mapAfter(step_); }
  /// Stop k's beams in the world frame: at its posterior once registered, else at odometry;
  /// nullptr without sweeps.
  std::shared_ptr<const Cloud> stopCloudWorld(int k) const;
  /// Stop k's raw beams in its own robot frame (cached); nullptr without sweeps.
  std::shared_ptr<const Cloud> stopCloudRaw(int k) const;
  /// The pose of stop k in the world frame: its posterior once registered, else odometry.
  Pose stopPose(int k) const;

  /// Options the registration runs with.
  const RegistrationOptions& registrationOptions() const { return options_; }
  /// Sets the options for the next run (does not re-run).
  void setRegistrationOptions(const RegistrationOptions& options) { options_ = options; }
  /// Keeps the steps before `k`, then registers k.. again with registrationOptions().
  void rerunFrom(int k);
  /// The runner (progress, cancel, waiting in tests).
  RegistrationRunner& runner() const { return *runner_; }

 signals:
  /// A new dataset was opened.
  void datasetChanged();
  /// The current step changed.
  void stepChanged(int step);
  /// Step k was registered (its map and pose are available).
  void stepCompleted(int step);
  /// Registration ended: `completed` false when cancelled or failed.
  void registrationFinished(bool completed);
  /// Registration of a step failed with this message.
  void registrationFailed(const QString& message);

 private:
  void onStepFinished(const StepResult& result);

  std::shared_ptr<const Dataset> dataset_;
  std::shared_ptr<const VoxelGrid> map_file_;
  QString path_;
  int step_ = -1;
  RegistrationOptions options_;
  RegistrationRunner* runner_ = nullptr;
  std::vector<StepResult> results_;
  mutable std::vector<std::shared_ptr<const Cloud>> raw_clouds_;
  mutable std::vector<std::shared_ptr<const Cloud>> odometry_clouds_;
};

}  // namespace pvgrid::widgets
