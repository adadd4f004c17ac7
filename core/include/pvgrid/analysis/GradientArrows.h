#pragma once
/// \file GradientArrows.h
/// The gradient field sampled on a coarser lattice, for drawing arrows: every n-th cell (or a
/// target spacing), keeping only samples whose magnitude is above a threshold.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "pvgrid/analysis/Gradient.h"

namespace pvgrid {

/// Which cell of the coarse lattice a sample is taken from.
enum class ArrowPick {
  /// The lattice point itself: every stride-th cell along each axis, from cell 0.
  LatticePoint,
  /// The cell with the largest |grad p| of each stride^3 block of cells (from cell 0), at its
  /// own centre: surfaces one or two cells thick keep their arrows at any spacing, where
  /// lattice points would mostly fall into the flat air beside them.
  Strongest,
};

/// Options of sampleArrows.
struct ArrowOptions {
  /// Take every stride-th cell along each axis, starting at cell 0 (>= 1), or with
  /// ArrowPick::Strongest the strongest cell of each stride^3 block.
  int stride = 2;
  /// When > 0 (metres), overrides stride: stride = max(1, round(target_spacing / spacing)).
  double target_spacing = 0.0;
  /// Keep samples with |grad p| strictly above this (probability per metre); 0 drops flat cells.
  double min_magnitude = 0.0;
  /// Arrows along -grad p (Descent, away from obstacles) or +grad p.
  FieldDirection direction = FieldDirection::Descent;
  /// The cell each sample comes from.
  ArrowPick pick = ArrowPick::LatticePoint;
};

/// Arrow samples: position, vector (+-grad p, per metre) and magnitude, index-aligned.
struct ArrowSamples {
  /// Cell centres of the kept samples, metres.
  std::vector<Eigen::Vector3d> positions;
  /// +-grad p at each, per metre.
  std::vector<Eigen::Vector3d> vectors;
  /// |grad p| at each.
  std::vector<double> magnitudes;
  /// Coarse lattice points (or blocks, ArrowPick::Strongest) visited, kept or not.
  std::size_t visited = 0;
  /// The stride used.
  int stride = 1;
  /// The coarse lattice's spacing: stride times the field's cell size (metres).
  double spacing = 0.0;
  /// Number of kept samples.
  std::size_t size() const { return positions.size(); }
};

/// Samples `field` on the coarse lattice; invalid (masked) cells are never kept.
/// Throws InvalidArgument for stride < 1 or a negative spacing / threshold.
ArrowSamples sampleArrows(const GradientField& field, const ArrowOptions& options = {});

}  // namespace pvgrid
