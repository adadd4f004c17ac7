/// \file WorkerPool.cpp
/// The kept worker threads of a grid's parallel phases.

#include "WorkerPool.h"

#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace pvgrid::detail {
namespace {

/// How long a worker spins for the next phase before it sleeps: a sweep's phases follow each
/// other within tens of microseconds (the serial creation of new blocks between them), while
/// waking a sleeping thread costs about as much as starting one.
constexpr auto kSpinTime = std::chrono::microseconds(200);

inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

/// Spins until done() or kSpinTime has passed; true when done() became true.
template <class Done>
bool spinUntil(Done&& done) {
  const auto until = std::chrono::steady_clock::now() + kSpinTime;
  for (;;) {
    for (int i = 0; i < 64; ++i) {
      if (done())
        return true;
      cpuRelax();
    }
    if (std::chrono::steady_clock::now() >= until)
      return done();
  }
}

}  // namespace

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_.store(true, std::memory_order_release);
  }
  wake_.notify_all();
  for (std::thread& w : workers_)
    w.join();
}

void WorkerPool::callGuarded(int t) {
  try {
    call_(function_, t);
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!failure_)
      failure_ = std::current_exception();
  }
}

void WorkerPool::runErased(int threads, Call call, void* function) {
  // Workers are idle here (the previous run waited for them), so the run's fields may be set.
  call_ = call;
  function_ = function;
  threads_ = threads;
  failure_ = nullptr;
  const std::uint64_t current = generation_.load(std::memory_order_relaxed);
  while (static_cast<int>(workers_.size()) < threads - 1) {
    const int t = static_cast<int>(workers_.size()) + 1;
    workers_.emplace_back([this, t, current] { workerLoop(t, current); });
  }
  // Every worker takes part in every run (those beyond `threads` only report back), so no worker
  // can still be reading this run's fields when the next run sets them.
  remaining_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
  {
    // Under the lock, so that a worker about to sleep either sees the new generation or is
    // woken by the notification.
    std::lock_guard<std::mutex> lock(mutex_);
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  callGuarded(0);
  const auto finished = [this] { return remaining_.load(std::memory_order_acquire) == 0; };
  if (!spinUntil(finished)) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, finished);
  }
  if (failure_) {
    std::exception_ptr failure = failure_;
    failure_ = nullptr;
    std::rethrow_exception(failure);
  }
}

void WorkerPool::workerLoop(int t, std::uint64_t seen) {
  for (;;) {
    const auto woken = [this, &seen] {
      return stopping_.load(std::memory_order_acquire) ||
             generation_.load(std::memory_order_acquire) != seen;
    };
    if (!spinUntil(woken)) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, woken);
    }
    if (stopping_.load(std::memory_order_acquire))
      return;
    seen = generation_.load(std::memory_order_acquire);
    if (t < threads_)
      callGuarded(t);
    if (remaining_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_one();
    }
  }
}

}  // namespace pvgrid::detail
