#pragma once
/// \file Lattice.h
/// The geometry of a regular 3D array of cells: origin (centre of the first cell), spacing and
/// dimensions, x fastest (VTK / ParaView image order). Shared by the dense volume, the gradient
/// field and everything sampled from them.

#include <cmath>
#include <cstddef>

#include <Eigen/Core>

#include "pvgrid/map/VoxelKey.h"

namespace pvgrid {

/// A regular lattice of cell centres: position(i, j, k) = origin + spacing * (i, j, k).
struct Lattice {
  /// Centre of cell (0, 0, 0), metres.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  /// Distance between neighbouring centres, metres (the grid resolution).
  double spacing = 1.0;
  /// Number of cells along x, y, z.
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  /// Grid key of cell (0, 0, 0) when the lattice was cut out of a VoxelGrid.
  VoxelKey first_key;

  /// Number of cells, nx * ny * nz.
  std::size_t cellCount() const {
    return static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y()) *
           static_cast<std::size_t>(dims.z());
  }
  /// True when there is no cell.
  bool isEmpty() const { return cellCount() == 0; }
  /// True when (i, j, k) is a cell of the lattice.
  bool contains(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < dims.x() && j < dims.y() && k < dims.z();
  }
  /// Linear index i + nx * (j + ny * k).
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(dims.x()) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(dims.y()) * k);
  }
  /// Centre of cell (i, j, k), metres.
  Eigen::Vector3d position(int i, int j, int k) const {
    return origin + spacing * Eigen::Vector3d(i, j, k);
  }
  /// Continuous index of a metric point: (p - origin) / spacing (cell centres are integers).
  Eigen::Vector3d fractionalIndex(const Eigen::Vector3d& p) const { return (p - origin) / spacing; }
  /// The cell holding `p` (nearest centre); may lie outside the lattice (p within the int range).
  Eigen::Vector3i nearestCell(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d f = fractionalIndex(p);
    return {static_cast<int>(std::floor(f.x() + 0.5)), static_cast<int>(std::floor(f.y() + 0.5)),
            static_cast<int>(std::floor(f.z() + 0.5))};
  }
  /// True when `p` lies inside the box covered by the cells (half a cell beyond the centres on
  /// each side; the upper faces excluded, so nearestCell(p) is then a cell of the lattice).
  bool containsPoint(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d f = fractionalIndex(p);
    return !isEmpty() && (f.array() >= -0.5).all() &&
           (f.array() < dims.cast<double>().array() - 0.5).all();
  }
};

}  // namespace pvgrid
