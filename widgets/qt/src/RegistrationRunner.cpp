#include "pvgrid/widgets/RegistrationRunner.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QFutureWatcher>
#include <QtConcurrent>

#include "pvgrid/Error.h"
#include "pvgrid/registration/RegistrationSession.h"
#include "pvgrid/widgets/QtProgress.h"

namespace pvgrid::widgets {
namespace {

/// What the worker returns for one step: a result or an error (or cancellation).
struct WorkerOutcome {
  StepResult result;
  QString error;
  bool cancelled = false;
};

WorkerOutcome runStep(RegistrationSession& session, int k, Progress& progress) {
  WorkerOutcome outcome;
  try {
    session.runTo(k, progress);
    outcome.result.step = k;
    outcome.result.record = session.record(k);
    outcome.result.map = std::make_shared<const VoxelGrid>(session.mapAfter(k));
    outcome.result.world_cloud = std::make_shared<const Cloud>(session.worldCloud(k));
  } catch (const Cancelled&) {
    outcome.cancelled = true;
  } catch (const std::exception& e) {
    outcome.error = QString::fromStdString(e.what());
  }
  return outcome;
}

}  // namespace

RegistrationRunner::RegistrationRunner(QObject* parent) : QObject(parent) {
  qRegisterMetaType<StepResult>();
}

RegistrationRunner::~RegistrationRunner() {
  cancel();
  waitForFinished();
}

void RegistrationRunner::start(std::shared_ptr<const Dataset> dataset,
                               const RegistrationOptions& options) {
  cancel();
  waitForFinished();
  options_ = options;
  ++generation_;
  try {
    session_ = std::make_shared<RegistrationSession>(std::move(dataset), options);
  } catch (const std::exception& e) {
    session_.reset();
    emit failed(QString::fromStdString(e.what()));
    emit finished(false);
    return;
  }
  runNext();
}

void RegistrationRunner::rerunFrom(int k, const RegistrationOptions& options) {
  if (!session_)
    return;
  cancel();
  waitForFinished();
  options_ = options;
  ++generation_;
  try {
    session_->resetAfter(k - 1, options);
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
    emit finished(false);
    return;
  }
  runNext();
}

void RegistrationRunner::cancel() {
  if (progress_)
    progress_->cancel();
}

double RegistrationRunner::stepFraction() const {
  return progress_ ? progress_->fraction() : 0.0;
}

void RegistrationRunner::waitForFinished() {
  if (!running_)
    return;
  QEventLoop loop;
  connect(this, &RegistrationRunner::finished, &loop, &QEventLoop::quit);
  loop.exec();
}

void RegistrationRunner::runNext() {
  if (!session_ || session_->finished()) {
    running_ = false;
    emit finished(true);
    return;
  }
  running_ = true;
  progress_ = std::make_shared<QtProgress>();
  const int k = session_->completedSteps();
  const int generation = generation_;
  auto session = session_;
  auto progress = progress_;
  auto* watcher = new QFutureWatcher<WorkerOutcome>(this);
  connect(watcher, &QFutureWatcher<WorkerOutcome>::finished, this, [=] {
    const WorkerOutcome outcome = watcher->result();
    watcher->deleteLater();
    if (generation != generation_)
      return;
    if (outcome.cancelled || !outcome.error.isEmpty()) {
      running_ = false;
      if (!outcome.error.isEmpty())
        emit failed(outcome.error);
      emit finished(false);
      return;
    }
    emit stepFinished(outcome.result);
    runNext();
  });
  watcher->setFuture(
      QtConcurrent::run([session, progress, k] { return runStep(*session, k, *progress); }));
}

}  // namespace pvgrid::widgets
