#pragma once
/// \file WorkerPool.h
/// Worker threads kept by a grid from phase to phase and sweep to sweep, so that the four
/// parallel phases of a sweep do not each start and join new threads (about 45 us per thread on
/// this VM, and each new thread starts with cold caches). Private to the map code.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace pvgrid::detail {

/// Runs f(0) .. f(threads-1) on the calling thread and on workers it keeps (runParallel is a
/// pool kept for one call). A worker that finished its part waits briefly (spinning) for the
/// next run, then sleeps; a run with fewer threads wakes the other workers only to let them
/// sleep again. Not for use by two callers at once, nor across fork(): a grid owns its own pool.
class WorkerPool {
 public:
  WorkerPool() = default;
  /// Stops and joins the workers.
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Calls f(t) for t = 0 .. threads-1, f(0) on the calling thread, the others on the pool's
  /// workers (started on first need); waits for all of them and rethrows the first exception.
  template <class F>
  void run(int threads, F&& f) {
    if (threads <= 1) {
      f(0);
      return;
    }
    using Function = std::remove_reference_t<F>;
    runErased(
        threads, [](void* function, int t) { (*static_cast<Function*>(function))(t); },
        const_cast<void*>(static_cast<const void*>(&f)));
  }

  /// The number of worker threads started so far (the caller not counted).
  int workerCount() const { return static_cast<int>(workers_.size()); }

 private:
  /// Calls part t of a run: function is the caller's callable.
  using Call = void (*)(void* function, int t);
  /// run() for any callable, through `call`.
  void runErased(int threads, Call call, void* function);
  /// Worker t's loop; `seen` is the generation before its first run.
  void workerLoop(int t, std::uint64_t seen);
  /// Calls part t, keeping the first exception in failure_.
  void callGuarded(int t);

  /// run_ holds the run's generation above its thread count.
  static constexpr int kThreadBits = 24;
  static constexpr std::uint64_t kThreadMask = (std::uint64_t(1) << kThreadBits) - 1;
  static std::uint64_t generationOf(std::uint64_t run) { return run >> kThreadBits; }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  /// The current run: its generation (incremented by each run) and its thread count.
  std::atomic<std::uint64_t> run_{0};
  /// Workers of the current run that have not finished it.
  std::atomic<int> remaining_{0};
  /// The current run's callable (set by the caller while no worker runs a part).
  Call call_ = nullptr;
  void* function_ = nullptr;
  /// Set by the destructor (under mutex_, so that no worker misses it on its way to sleep).
  std::atomic<bool> stopping_{false};
  std::exception_ptr failure_;
};

}  // namespace pvgrid::detail
