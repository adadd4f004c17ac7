#pragma once
/// \file OccupancyOptions.h
/// The parameters of the probabilistic voxel grid (method.md, "Occupancy"), defaults written once.
/// The occupancy defaults are OctoMap's own values, so a crisp grid can be checked against
/// liboctomap cell by cell.

namespace pvgrid {

/// How sweeps are integrated into the grid.
enum class OccupancyMode : unsigned char {
  Crisp,    ///< OctoMap-equivalent: one miss per crossed cell, one hit per end-point cell.
  Relaxed,  ///< The hit is spread as N(p, sigma^2 I) over nearby cells; misses stop before it.
};

/// Options of a VoxelGrid. Probabilities are in (0, 1), lengths in metres.
struct OccupancyOptions {
  /// Edge length of one cell, metres (0.01 to 1).
  double resolution = 0.05;
  /// Crisp (OctoMap-equivalent) or relaxed integration.
  OccupancyMode mode = OccupancyMode::Crisp;
  /// Probability of a cell holding an end point ("hit"), as OctoMap's setProbHit.
  double prob_hit = 0.7;
  /// Probability of a cell crossed by a beam ("miss"), as OctoMap's setProbMiss.
  double prob_miss = 0.4;
  /// Lower clamping bound (OctoMap's default 0.1192, about 0.12).
  double clamp_min = 0.1192;
  /// Upper clamping bound (OctoMap's default 0.971, about 0.97).
  double clamp_max = 0.971;
  /// A cell is occupied when its probability is above this.
  double occupancy_threshold = 0.5;
  /// Relaxation tau of the relaxed logit p = 1 / (1 + exp(-L / tau)); 1 is the plain logistic.
  double tau = 1.0;
  /// Beams longer than this are cut there and mark free space only; -1 = unlimited (OctoMap's
  /// maxrange).
  double max_range = -1.0;
  /// Free space marked along a no-return beam, metres; 0 = none.
  double no_return_free_length = 3.0;
  /// Pose uncertainty sigma_pose added to sigma_range(r) in relaxed mode:
  /// sigma^2 = sigma_range(r)^2 + sigma_pose^2.
  double sigma_pose = 0.0;
  /// Relaxed mode: a hit is spread over cells within this many sigmas of the end point.
  double spread_sigmas = 3.0;
  /// Relaxed mode: misses stop this many sigmas before the end point.
  double free_stop_sigmas = 2.0;
  /// Worker threads for integration; 0 = all cores. Results do not depend on it.
  int threads = 0;

  /// Throws InvalidArgument naming the first option outside its allowed range.
  void validate() const;
};

/// logit(p) = ln(p / (1 - p)) rounded to float, exactly as OctoMap's logodds().
float logOddsOf(double probability);

/// The relaxed logit p = 1 / (1 + exp(-L / tau)).
double probabilityOf(double log_odds, double tau = 1.0);

}  // namespace pvgrid
