#pragma once
/// \file Parallel.h
/// Runs a function on a fixed number of threads and rethrows the first exception in the caller.
/// Private to the map code.

#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace pvgrid::detail {

/// Calls f(t) for t = 0 .. threads-1, f(0) on the calling thread; waits for all of them.
template <class F>
void runParallel(int threads, F&& f) {
  if (threads <= 1) {
    f(0);
    return;
  }
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto guarded = [&](int t) {
    try {
      f(t);
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure)
        failure = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  workers.reserve(threads - 1);
  for (int t = 1; t < threads; ++t)
    workers.emplace_back(guarded, t);
  guarded(0);
  for (std::thread& w : workers)
    w.join();
  if (failure)
    std::rethrow_exception(failure);
}

/// Hands out the items 0 .. n-1 in chunks of consecutive items to whichever thread asks next, so
/// that threads whose items are cheap (short rays) take more of them and all finish together.
/// Consecutive items stay together (neighbouring beams cross the same cells).
class ChunkQueue {
 public:
  /// n items in chunks of `chunk` (> 0).
  ChunkQueue(std::size_t n, std::size_t chunk) : n_(n), chunk_(chunk) {}
  /// The next chunk [begin, end); false when all items are handed out.
  bool next(std::size_t& begin, std::size_t& end) {
    begin = next_.fetch_add(chunk_, std::memory_order_relaxed);
    if (begin >= n_)
      return false;
    end = begin + chunk_ < n_ ? begin + chunk_ : n_;
    return true;
  }

 private:
  std::atomic<std::size_t> next_{0};
  std::size_t n_;
  std::size_t chunk_;
};

/// The [begin, end) share of thread t of n items split into `threads` contiguous parts.
inline void shareOf(std::size_t n, int threads, int t, std::size_t& begin, std::size_t& end) {
  begin = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
  end = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(threads);
}

}  // namespace pvgrid::detail
