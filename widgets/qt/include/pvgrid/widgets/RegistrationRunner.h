#pragma once
/// \file RegistrationRunner.h
/// Runs a RegistrationSession off the GUI thread, one step at a time, so the window never
/// freezes: after each step the worker snapshots what the views need (the map after the step,
/// the stop's world cloud, its record) and hands it to the GUI thread. Cancel stops within the
/// current part of a step; the completed steps stay.

#include <QObject>
#include <QString>

#include <memory>

#include "pvgrid/registration/RegistrationOptions.h"
#include "pvgrid/registration/StepRecord.h"

namespace pvgrid {
struct Dataset;
class RegistrationSession;
class VoxelGrid;
struct Cloud;
}  // namespace pvgrid

namespace pvgrid::widgets {

class QtProgress;

/// What one completed step gives the views.
struct StepResult {
  /// Stop index k.
  int step = -1;
  /// The session's record of the step.
  StepRecord record;
  /// The map as it stood after the step.
  std::shared_ptr<const VoxelGrid> map;
  /// Stop k's beams in the world frame at its posterior pose.
  std::shared_ptr<const Cloud> world_cloud;
};

/// Drives one RegistrationSession from a worker thread.
class RegistrationRunner : public QObject {
  Q_OBJECT
 public:
  explicit RegistrationRunner(QObject* parent = nullptr);
  ~RegistrationRunner() override;

  /// Starts a new session over `dataset` and runs every step (asynchronously).
  void start(std::shared_ptr<const Dataset> dataset, const RegistrationOptions& options);
  /// Keeps steps 0..k-1, then runs steps k.. with `options` (asynchronously).
  void rerunFrom(int k, const RegistrationOptions& options);
  /// Asks the running step to stop; finished(false) follows.
  void cancel();
  /// True while a step runs.
  bool isRunning() const { return running_; }
  /// The options of the current session.
  const RegistrationOptions& options() const { return options_; }
  /// Blocks until the current run ends (tests and scripted starts).
  void waitForFinished();
  /// Fraction of the current step done, in [0, 1].
  double stepFraction() const;

 signals:
  /// A step completed; results arrive in step order.
  void stepFinished(const pvgrid::widgets::StepResult& result);
  /// The run ended: `completed` false when cancelled or failed.
  void finished(bool completed);
  /// A step failed with this message (the steps before it stay).
  void failed(const QString& message);

 private:
  void runNext();

  std::shared_ptr<RegistrationSession> session_;
  std::shared_ptr<QtProgress> progress_;
  RegistrationOptions options_;
  bool running_ = false;
  int generation_ = 0;
};

}  // namespace pvgrid::widgets

Q_DECLARE_METATYPE(pvgrid::widgets::StepResult)
