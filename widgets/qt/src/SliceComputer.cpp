#include "pvgrid/widgets/SliceComputer.h"

#include <QCoreApplication>
#include <QThread>
#include <QtConcurrent>

#include <chrono>
#include <exception>

#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid::widgets {

SliceComputer::SliceComputer(QObject* parent) : QObject(parent) {
  start_timer_.setSingleShot(true);
  connect(&start_timer_, &QTimer::timeout, this, &SliceComputer::schedule);
  connect(&watcher_, &QFutureWatcher<SliceResult>::finished, this, &SliceComputer::onFinished);
}

SliceComputer::~SliceComputer() {
  watcher_.disconnect(this);
  watcher_.waitForFinished();
}

void SliceComputer::request(std::shared_ptr<const VoxelGrid> map, const SlicePlane& plane) {
  pending_ = Request{std::move(map), plane};
  schedule();
}

void SliceComputer::cancel() {
  ++generation_;
  pending_.reset();
  start_timer_.stop();
}

bool SliceComputer::waitForIdle(int timeout_ms) {
  QElapsedTimer timer;
  timer.start();
  while (isBusy()) {
    if (timer.elapsed() > timeout_ms)
      return false;
    if (running_)
      watcher_.waitForFinished();
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    if (isBusy() && !running_)
      QThread::msleep(1);  // the start timer is counting down
  }
  return true;
}

void SliceComputer::schedule() {
  if (running_ || !pending_)
    return;
  const qint64 since = since_start_.isValid() ? since_start_.elapsed() : interval_ms_;
  if (since >= interval_ms_) {
    start();
  } else if (!start_timer_.isActive()) {
    start_timer_.start(static_cast<int>(interval_ms_ - since));
  }
}

void SliceComputer::start() {
  const Request request = std::move(*pending_);
  pending_.reset();
  running_ = true;
  since_start_.restart();
  const std::uint64_t generation = generation_;
  watcher_.setFuture(QtConcurrent::run([request, generation] {
    SliceResult result;
    result.map = request.map;
    result.plane = request.plane;
    result.generation = generation;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      result.slice = std::make_shared<const SliceImage>(sliceGrid(*request.map, request.plane));
    } catch (const std::exception& e) {
      result.error = QString::fromUtf8(e.what());
    }
    const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - t0;
    result.milliseconds = took.count();
    return result;
  }));
}

void SliceComputer::onFinished() {
  running_ = false;
  const SliceResult result = watcher_.result();
  if (result.generation == generation_)
    emit finished(result);
  schedule();
}

}  // namespace pvgrid::widgets
