#pragma once
/// \file Parallel.h
/// Runs a function on a fixed number of threads and rethrows the first exception in the caller.
/// Private to the map code.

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

/// The [begin, end) share of thread t of n items split into `threads` contiguous parts.
inline void shareOf(std::size_t n, int threads, int t, std::size_t& begin, std::size_t& end) {
  begin = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
  end = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(threads);
}

}  // namespace pvgrid::detail
