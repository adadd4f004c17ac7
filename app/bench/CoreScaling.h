#pragma once
/// \file CoreScaling.h
/// How many cores' worth of CPU a number of threads gets right now. On a shared or virtual
/// machine (steal time is often not reported inside a VM) this decides whether a multi-threaded
/// timing says anything about scaling, so the benchmarks print it beside their figures.

namespace pvgrid::bench {

/// Runs one fixed compute loop (about `loop_ms` milliseconds on one idle core) on one thread,
/// then one copy of it on each of `threads` threads at once, and returns
/// threads * time(one) / time(all): `threads` on as many idle cores, 1 when the threads share
/// one core's worth. 1 for threads <= 1.
double coreScaling(int threads, double loop_ms = 40.0);

}  // namespace pvgrid::bench
