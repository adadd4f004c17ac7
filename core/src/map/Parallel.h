#pragma once
/// \file Parallel.h
/// Runs a function on a fixed number of threads and rethrows the first exception in the caller;
/// splits items into shares and chunks for them. Private to the map code.

#include <atomic>
#include <cstddef>
#include <vector>

#include "WorkerPool.h"

namespace pvgrid::detail {

/// Calls f(t) for t = 0 .. threads-1, f(0) on the calling thread; waits for all of them and
/// rethrows the first exception. The other threads live for this call only (a WorkerPool of its
/// own); work that runs again and again keeps a WorkerPool instead.
template <class F>
void runParallel(int threads, F&& f) {
  WorkerPool pool;
  pool.run(threads, f);
}

/// The [begin, end) share of thread t of n items split into `threads` contiguous parts.
inline void shareOf(std::size_t n, int threads, int t, std::size_t& begin, std::size_t& end) {
  begin = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
  end = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(threads);
}

/// Hands out the items 0 .. n-1 in chunks of consecutive items to whichever worker asks next, so
/// that workers whose items are cheap (short rays) take more of them and all finish together.
/// Each worker first takes the chunks of its own contiguous share of the items, in order, and only
/// then the remaining chunks of the other shares: consecutive items stay with one worker
/// (neighbouring beams cross the same cells, and the parts of a sweep seen by different workers
/// overlap little, so each worker marks fewer blocks that another one marks too).
class ChunkQueue {
 public:
  /// n items in chunks of `chunk` (> 0), shared by `workers` (> 0) workers.
  ChunkQueue(std::size_t n, std::size_t chunk, int workers)
      : n_(n), chunk_(chunk), shares_(static_cast<std::size_t>(workers)) {
    const std::size_t chunks = (n + chunk - 1) / chunk;
    for (int w = 0; w < workers; ++w) {
      std::size_t first = 0;
      std::size_t last = 0;
      shareOf(chunks, workers, w, first, last);
      shares_[w].next.store(first, std::memory_order_relaxed);
      shares_[w].end = last;
    }
  }
  /// The next chunk [begin, end) for `worker` (0 .. workers-1); false when all items are handed
  /// out.
  bool next(int worker, std::size_t& begin, std::size_t& end) {
    const std::size_t count = shares_.size();
    for (std::size_t i = 0; i < count; ++i) {
      Share& share = shares_[(static_cast<std::size_t>(worker) + i) % count];
      if (share.next.load(std::memory_order_relaxed) >= share.end)
        continue;
      const std::size_t c = share.next.fetch_add(1, std::memory_order_relaxed);
      if (c >= share.end)
        continue;
      begin = c * chunk_;
      end = begin + chunk_ < n_ ? begin + chunk_ : n_;
      return true;
    }
    return false;
  }

 private:
  /// One worker's chunk indices [next, end), on a cache line of its own.
  struct alignas(64) Share {
    std::atomic<std::size_t> next{0};
    std::size_t end = 0;
  };
  std::size_t n_;
  std::size_t chunk_;
  std::vector<Share> shares_;
};

}  // namespace pvgrid::detail
