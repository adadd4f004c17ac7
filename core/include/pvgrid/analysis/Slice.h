#pragma once
/// \file Slice.h
/// The probability field sampled on an arbitrary plane (point + normal) into a 2D image with its
/// unknown mask, placed in 3D by the position of pixel (0, 0) and the in-plane axes u, v.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "pvgrid/analysis/Sampling.h"

namespace pvgrid {

class VoxelGrid;

/// A plane through `point` with normal `normal` (any length > 0).
struct SlicePlane {
  /// A point of the plane, metres.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// Its normal.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// The in-plane orthonormal axes of a slice.
struct PlaneBasis {
  /// First image axis (pixel column direction).
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();
  /// Second image axis (pixel row direction).
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();
  /// Unit normal.
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
};

/// A deterministic basis for `normal` (throws InvalidArgument when it is zero or not finite).
/// The reference axes depend on the dominant component of the normal: z -> (x, y), x -> (y, z),
/// y -> (x, z); u is the first reference axis made orthogonal to n, v = +-(n x u) pointing along
/// the second. Axis-aligned normals (of either sign) give exactly those axes.
PlaneBasis planeBasis(const Eigen::Vector3d& normal);

/// Options of sliceGrid.
struct SliceOptions {
  /// Pixel edge, metres; 0 = the grid resolution.
  double pixel_size = 0.0;
  /// 0: the image covers the plane's intersection with the metric bounds of grid.bounds().
  /// > 0: a square of this half-size around the plane point (metres).
  double half_size = 0.0;
  /// AsPrior: a pixel is unknown when at least half its interpolation weight is unknown.
  /// Masked: a pixel is unknown when any cell of non-zero weight is unknown.
  UnknownHandling unknown = UnknownHandling::AsPrior;
  /// Larger images are refused with InvalidArgument.
  std::size_t max_pixels = std::size_t(64) << 20;
};

/// What lies under one pixel.
struct SlicePixel {
  /// Column, in [0, width) when inside.
  int i = -1;
  /// Row, in [0, height) when inside.
  int j = -1;
  /// The pixel exists.
  bool inside = false;
  /// Its probability (0.5 when not inside).
  float probability = 0.5f;
  /// Its unknown flag (true when not inside).
  bool unknown = true;
};

/// A sampled slice: row-major, i (along u) fastest: index = i + width * j.
struct SliceImage {
  /// Pixels along u.
  int width = 0;
  /// Pixels along v.
  int height = 0;
  /// Pixel edge, metres.
  double pixel_size = 0.0;
  /// Centre of pixel (0, 0) in 3D, metres.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  /// In-plane axes and normal.
  PlaneBasis basis;
  /// Interpolated p per pixel (unknown cells at the prior 0.5).
  std::vector<float> probability;
  /// 1 where the pixel counts as unknown (see SliceOptions::unknown), 0 otherwise.
  std::vector<std::uint8_t> unknown;

  /// True when the image has no pixel.
  bool isEmpty() const { return width == 0 || height == 0; }
  /// Centre of pixel (i, j) in 3D: origin + pixel_size * (i u + j v).
  Eigen::Vector3d pixelPosition(int i, int j) const {
    return origin + pixel_size * (i * basis.u + j * basis.v);
  }
  /// The pixel (i, j) (inside = false when out of the image).
  SlicePixel pixel(int i, int j) const;
  /// The pixel under `world`: its projection onto the plane, nearest pixel centre.
  SlicePixel pixelAt(const Eigen::Vector3d& world) const;
};

/// Samples `grid` trilinearly on the plane (every pixel centre is one sampleTrilinear(grid, ...)).
/// An empty image when the plane misses the bounds (or the grid is empty and half_size is 0).
/// Throws InvalidArgument for a bad normal, negative sizes, or too many pixels.
SliceImage sliceGrid(const VoxelGrid& grid, const SlicePlane& plane,
                     const SliceOptions& options = {});

}  // namespace pvgrid
