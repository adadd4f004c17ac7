#include "CoreScaling.h"

#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

namespace pvgrid::bench {
namespace {

using Clock = std::chrono::steady_clock;

/// A dependent chain of integer operations the compiler cannot fold (the result is returned).
std::uint64_t spin(std::uint64_t iterations) {
  std::uint64_t x = 0x9E3779B97F4A7C15ull;
  for (std::uint64_t i = 0; i < iterations; ++i)
    x = x * 6364136223846793005ull + 1442695040888963407ull;
  return x;
}

double secondsOf(const std::vector<std::uint64_t>& work) {
  std::vector<std::uint64_t> results(work.size());
  const Clock::time_point start = Clock::now();
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < work.size(); ++t)
    threads.emplace_back([&, t] { results[t] = spin(work[t]); });
  results[0] = spin(work[0]);
  for (std::thread& thread : threads)
    thread.join();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  // Keep the results alive.
  volatile std::uint64_t sink = 0;
  for (std::uint64_t r : results)
    sink = sink ^ r;
  (void)sink;
  return seconds;
}

}  // namespace

double coreScaling(int threads, double loop_ms) {
  if (threads <= 1)
    return 1.0;
  // Calibrate the loop to about loop_ms on this core.
  std::uint64_t iterations = 1u << 20;
  double one = secondsOf({iterations});
  while (one < loop_ms / 4000.0) {
    iterations *= 2;
    one = secondsOf({iterations});
  }
  iterations = static_cast<std::uint64_t>(double(iterations) * (loop_ms / 1000.0) / one);
  one = secondsOf({iterations});
  const double all = secondsOf(std::vector<std::uint64_t>(std::size_t(threads), iterations));
  return all > 0.0 ? double(threads) * one / all : 1.0;
}

}  // namespace pvgrid::bench
