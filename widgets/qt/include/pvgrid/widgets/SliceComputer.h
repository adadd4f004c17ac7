#pragma once
/// \file SliceComputer.h
/// Slices of a map computed off the GUI thread (QtConcurrent): at most one running, started at
/// most ~30 times a second, and the newest request replaces any that has not started yet.

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <memory>
#include <optional>

#include "pvgrid/analysis/Slice.h"

namespace pvgrid {
class VoxelGrid;
}

namespace pvgrid::widgets {

/// One computed slice and what it was computed from.
struct SliceResult {
  /// The image (nullptr when sliceGrid failed).
  std::shared_ptr<const SliceImage> slice;
  /// The map it samples.
  std::shared_ptr<const VoxelGrid> map;
  /// The plane it lies on.
  SlicePlane plane;
  /// Wall time of sliceGrid, milliseconds.
  double milliseconds = 0.0;
  /// sliceGrid's message when it failed (e.g. too many pixels), else empty.
  QString error;
  /// Generation of the request (results of cancelled generations are dropped).
  std::uint64_t generation = 0;
};

/// Runs sliceGrid on a worker thread, throttled, the newest request winning.
class SliceComputer : public QObject {
  Q_OBJECT
 public:
  explicit SliceComputer(QObject* parent = nullptr);
  /// Waits for the running slice (its result is dropped).
  ~SliceComputer() override;

  /// Asks for the slice of `map` on `plane`, replacing a request that has not started yet.
  void request(std::shared_ptr<const VoxelGrid> map, const SlicePlane& plane);
  /// Drops the waiting request and the result of the running one.
  void cancel();
  /// True while a slice is being computed or waits to start.
  bool isBusy() const { return running_ || pending_.has_value(); }
  /// Processes events until every request is done; false after `timeout_ms`.
  bool waitForIdle(int timeout_ms = 30000);
  /// Smallest time between the starts of two slices, ms (33 by default: ~30 a second).
  void setMinimumInterval(int milliseconds) { interval_ms_ = milliseconds; }

 signals:
  /// A requested slice is ready (emitted on the GUI thread).
  void finished(const pvgrid::widgets::SliceResult& result);

 private:
  struct Request {
    std::shared_ptr<const VoxelGrid> map;
    SlicePlane plane;
  };
  void schedule();
  void start();
  void onFinished();

  QFutureWatcher<SliceResult> watcher_;
  QTimer start_timer_;
  QElapsedTimer since_start_;
  std::optional<Request> pending_;
  bool running_ = false;
  std::uint64_t generation_ = 0;
  int interval_ms_ = 33;
};

}  // namespace pvgrid::widgets
