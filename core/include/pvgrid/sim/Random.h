#pragma once
/// \file Random.h
/// pvgrid's own deterministic random numbers: xoshiro256** seeded through splitmix64, normal
/// deviates by Marsaglia's polar method. Unlike std::normal_distribution (whose output is
/// implementation-defined), the same seed gives the same numbers with every standard library, so
/// simulated datasets are reproducible everywhere.

#include <array>
#include <cstdint>

namespace pvgrid {

/// One splitmix64 step: advances `state` and returns the next output.
std::uint64_t splitMix64(std::uint64_t& state);

/// A xoshiro256** generator with uniform and normal deviates.
class Random {
 public:
  /// Seeds the four state words from `seed` through splitmix64.
  explicit Random(std::uint64_t seed = 1);

  /// An independent stream for (`seed`, `index`): the same pair always gives the same stream.
  static Random stream(std::uint64_t seed, std::uint64_t index);

  /// The next 64 random bits.
  std::uint64_t next();
  /// A uniform deviate in [0, 1) with 53 random bits.
  double uniform();
  /// A standard normal deviate N(0, 1).
  double normal();
  /// A normal deviate N(mean, sigma^2).
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

 private:
  std::array<std::uint64_t, 4> state_{};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace pvgrid
