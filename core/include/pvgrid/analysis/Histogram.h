#pragma once
/// \file Histogram.h
/// Histogram of the probability p over the observed cells of a grid, with the unknown cells in
/// the grid's bounds counted separately.

#include <cstddef>
#include <string>
#include <vector>

namespace pvgrid {

class VoxelGrid;

/// Options of probabilityHistogram.
struct HistogramOptions {
  /// Number of equal bins over [0, 1] (1 to 100000).
  int bins = 50;
};

/// Counts of observed cells per probability bin.
struct ProbabilityHistogram {
  /// counts[b] = observed cells with b / N <= p < (b + 1) / N (p = 1 falls in the last bin).
  std::vector<std::size_t> counts;
  /// Sum of counts: every observed cell.
  std::size_t observed = 0;
  /// Never-observed cells inside grid.bounds() (not in any bin).
  double unknown_in_bounds = 0.0;
  /// The smallest and the largest p of an observed cell (1 and 0 when none is observed).
  double min_p = 1.0;
  /// See min_p.
  double max_p = 0.0;
  /// Bin width 1 / N.
  double binWidth() const { return counts.empty() ? 0.0 : 1.0 / counts.size(); }
  /// Lower edge of bin b.
  double binLower(int b) const { return b * binWidth(); }
  /// Upper edge of bin b.
  double binUpper(int b) const { return (b + 1) * binWidth(); }
};

/// The histogram of p over the observed cells (throws InvalidArgument for bins out of range).
ProbabilityHistogram probabilityHistogram(const VoxelGrid& grid,
                                          const HistogramOptions& options = {});

/// "[0.1192, 0.971]", the observed range of p for messages, or "none (no observed cell)".
std::string observedRangeText(const ProbabilityHistogram& histogram);

}  // namespace pvgrid
