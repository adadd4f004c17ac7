/// \file WorkerPool.cpp
/// The kept worker threads of a grid's parallel phases.

#include "WorkerPool.h"

#include <chrono>
#include <string>

#include "pvgrid/Error.h"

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

/// Spins until done() or kSpinTime has passed; true when done() became true. Yields the core
/// between rounds of pauses: the thread it waits for may be queued on this very core (a newly
/// started worker is), and without the yield it would wait for the whole spin.
template <class Done>
bool spinUntil(Done&& done) {
  const auto until = std::chrono::steady_clock::now() + kSpinTime;
  for (;;) {
    for (int i = 0; i < 64; ++i) {
      if (done())
        return true;
      cpuRelax();
    }
    std::this_thread::yield();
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
  if (static_cast<std::uint64_t>(threads) > kThreadMask)
    throw InvalidArgument("too many threads for one run: " + std::to_string(threads));
  // The workers of the previous run have finished, so its fields may be set.
  call_ = call;
  function_ = function;
  failure_ = nullptr;
  const std::uint64_t generation = generationOf(run_.load(std::memory_order_relaxed)) + 1;
  while (static_cast<int>(workers_.size()) < threads - 1) {
    const int t = static_cast<int>(workers_.size()) + 1;
    workers_.emplace_back([this, t, generation] { workerLoop(t, generation - 1); });
  }
  remaining_.store(threads - 1, std::memory_order_relaxed);
  {
    // Under the lock, so that a worker about to sleep either sees the new run or is woken by
    // the notification.
    std::lock_guard<std::mutex> lock(mutex_);
    run_.store(generation << kThreadBits | static_cast<std::uint64_t>(threads),
               std::memory_order_release);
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
  // A worker spins for the next run only after taking part in one: one left out of a run
  // (fewer threads than workers) goes back to sleep at once.
  bool spin = true;
  for (;;) {
    const auto woken = [this, &seen] {
      return stopping_.load(std::memory_order_acquire) ||
             generationOf(run_.load(std::memory_order_acquire)) != seen;
    };
    if (!spin || !spinUntil(woken)) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, woken);
    }
    if (stopping_.load(std::memory_order_acquire))
      return;
    // Generation and thread count in one load: a worker left out of a run reads none of its
    // fields, and the caller waits only for the workers it takes.
    const std::uint64_t run = run_.load(std::memory_order_acquire);
    seen = generationOf(run);
    spin = static_cast<std::uint64_t>(t) < (run & kThreadMask);
    if (!spin)
      continue;
    callGuarded(t);
    if (remaining_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_one();
    }
  }
}

}  // namespace pvgrid::detail
