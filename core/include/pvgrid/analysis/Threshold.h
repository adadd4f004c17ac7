#pragma once
/// \file Threshold.h
/// Selection of cells by probability: observed cells with p in [p_min, p_max], optionally with the
/// unknown cells inside the grid's bounds when the range contains the prior 0.5.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "pvgrid/map/VoxelKey.h"

namespace pvgrid {

class VoxelGrid;

/// Options of selectByProbability.
struct ThresholdOptions {
  /// Lower end of the closed range [p_min, p_max].
  double p_min = 0.5;
  /// Upper end.
  double p_max = 1.0;
  /// Also select never-observed cells inside grid.bounds() (at p = 0.5) when
  /// p_min <= 0.5 <= p_max.
  bool include_unknown = false;
  /// Selections with more unknown cells than this are refused with InvalidArgument.
  std::size_t max_unknown_cells = std::size_t(64) << 20;
};

/// The selected cells; keys, centres and probabilities are index-aligned, observed cells first
/// (in the grid's block order), then unknown ones.
struct ThresholdSelection {
  /// Cell keys.
  std::vector<VoxelKey> keys;
  /// Cell centres, metres.
  std::vector<Eigen::Vector3d> centers;
  /// p of each (0.5 for unknown cells).
  std::vector<float> probabilities;
  /// Selected observed cells.
  std::size_t observed_count = 0;
  /// Selected unknown cells.
  std::size_t unknown_count = 0;
  /// All selected cells.
  std::size_t size() const { return keys.size(); }
};

/// Cells of `grid` with p in [options.p_min, options.p_max].
/// Throws InvalidArgument when the range is not within [0, 1] or p_min > p_max.
ThresholdSelection selectByProbability(const VoxelGrid& grid, const ThresholdOptions& options = {});

}  // namespace pvgrid
