#pragma once
/// \file Gradient.h
/// The vector field of method.md: grad p of the probability field by central differences over
/// the cells of a dense volume, its magnitude, and trilinear sampling of it.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "pvgrid/analysis/Lattice.h"
#include "pvgrid/analysis/Sampling.h"

namespace pvgrid {

struct DenseVolume;

/// Which way a field line or arrow points.
enum class FieldDirection : unsigned char {
  Descent,  ///< Along -grad p: away from obstacles, toward free space.
  Ascent,   ///< Along +grad p: toward obstacles.
};

/// Options of computeGradient.
struct GradientOptions {
  /// AsPrior: unknown cells enter the differences at p = 0.5 and every cell is valid.
  /// Masked: an unknown cell is invalid (gradient 0); along each axis a known cell uses its known
  /// neighbours only (central with both, one-sided with one, component 0 with none).
  UnknownHandling unknown = UnknownHandling::AsPrior;
};

/// grad p per cell on the lattice of the volume it came from, in probability per metre.
struct GradientField {
  /// Same lattice as the source volume.
  Lattice lattice;
  /// grad p = ((p[i+1] - p[i-1]) / 2h, ...); one-sided (p[1] - p[0]) / h at the border.
  std::vector<Eigen::Vector3f> gradient;
  /// |grad p| per cell.
  std::vector<float> magnitude;
  /// 1 where the gradient is defined (always in AsPrior mode), 0 where masked.
  std::vector<std::uint8_t> valid;
  /// The source volume's unknown mask (1 = never observed), for stopping criteria.
  std::vector<std::uint8_t> unknown;
  /// How unknown cells were handled.
  UnknownHandling unknown_handling = UnknownHandling::AsPrior;

  /// Largest magnitude over the valid cells (0 when none).
  float maxMagnitude() const;
};

/// Central differences over `volume` (see GradientOptions for unknown cells).
GradientField computeGradient(const DenseVolume& volume, const GradientOptions& options = {});

/// The gradient interpolated trilinearly at a metric point.
struct GradientSample {
  /// Interpolated grad p, per metre (zero when not inside).
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
  /// Within the lattice (half a cell beyond the outermost centres).
  bool inside = false;
  /// Inside and every corner of non-zero weight is valid.
  bool valid = false;
};

/// Trilinear interpolation of the field at `p` (clamped to the outermost centres, as
/// sampleTrilinear of a DenseVolume).
GradientSample sampleGradient(const GradientField& field, const Eigen::Vector3d& p);

}  // namespace pvgrid
