#pragma once
/// \file Sampling.h
/// Trilinear sampling of the probability field at a metric point, between cell centres, on a
/// dense volume or directly on the sparse grid.

#include <Eigen/Core>

namespace pvgrid {

struct DenseVolume;
class VoxelGrid;

/// What to do with never-observed cells when a value is computed from several cells.
enum class UnknownHandling : unsigned char {
  AsPrior,  ///< Unknown cells count with the prior p = 0.5.
  Masked,   ///< A result that depends on an unknown cell is reported as masked (invalid).
};

/// One interpolated probability.
struct ProbabilitySample {
  /// sum_c w_c p_c over the (up to 8) surrounding centres, unknown cells at 0.5.
  double probability = 0.5;
  /// Sum of the weights of the unknown cells among them (0 = all observed, 1 = all unknown).
  double unknown_weight = 1.0;
  /// False outside the volume (dense sampling only; the grid has no outside).
  bool inside = false;
  /// Masked mode: true when a cell of non-zero weight is unknown, or outside. Always false in
  /// AsPrior mode inside the volume.
  bool masked = false;
  /// Inside and not masked.
  bool valid() const { return inside && !masked; }
};

/// Trilinear interpolation of the volume at `p`. Inside means within half a cell of the outermost
/// centres; there the outermost value is held (clamped). A point on a plane of centres reads that
/// plane exactly (fractions within 1e-9 of a whole number are snapped).
ProbabilitySample sampleTrilinear(const DenseVolume& volume, const Eigen::Vector3d& p,
                                  UnknownHandling unknown = UnknownHandling::AsPrior);
/// Trilinear interpolation of the grid at `p` (cell centres at (key + 0.5) * resolution); every
/// point is inside, cells outside the observed region are unknown.
ProbabilitySample sampleTrilinear(const VoxelGrid& grid, const Eigen::Vector3d& p,
                                  UnknownHandling unknown = UnknownHandling::AsPrior);

}  // namespace pvgrid
