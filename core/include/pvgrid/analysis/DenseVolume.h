#pragma once
/// \file DenseVolume.h
/// Dense export of a box of the voxel grid into a regular array (x fastest, VTK / ParaView image
/// order): float probability per cell, unknown cells at the prior 0.5, plus an unknown mask.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "pvgrid/analysis/Lattice.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid {

/// The probability field of a box of cells as dense arrays.
struct DenseVolume {
  /// Origin (centre of the first cell), spacing (= resolution) and dimensions.
  Lattice lattice;
  /// p per cell, index lattice.index(i, j, k); never-observed cells hold the prior 0.5.
  std::vector<float> probability;
  /// 1 where the cell was never observed, 0 where it was.
  std::vector<std::uint8_t> unknown;

  /// A volume on `lattice` with every cell at `p`, unknown or observed as given.
  static DenseVolume filled(const Lattice& lattice, float p = 0.5f, bool unknown = true);
  /// Probability of cell (i, j, k) (must be inside).
  float at(int i, int j, int k) const { return probability[lattice.index(i, j, k)]; }
  /// True when cell (i, j, k) (must be inside) was never observed.
  bool isUnknown(int i, int j, int k) const { return unknown[lattice.index(i, j, k)] != 0; }
  /// Sets cell (i, j, k) to an observed probability `p`.
  void setObserved(int i, int j, int k, float p) {
    const std::size_t n = lattice.index(i, j, k);
    probability[n] = p;
    unknown[n] = 0;
  }
  /// Number of never-observed cells.
  std::size_t unknownCount() const;
};

/// Options of the dense export.
struct DenseExportOptions {
  /// Cells added on every side of the requested box (>= 0).
  int padding_cells = 0;
  /// Larger requests are refused with InvalidArgument (512 Mi cells = 2.5 GiB of arrays).
  std::size_t max_cells = std::size_t(512) << 20;
};

/// The cells of `box` (inclusive, padded by options.padding_cells); empty box -> empty volume.
/// Throws InvalidArgument naming the dims when the volume would exceed options.max_cells.
/// Reads only the grid's blocks overlapping the box.
DenseVolume exportDenseVolume(const VoxelGrid& grid, const CellBox& box,
                              const DenseExportOptions& options = {});
/// The cells overlapping the metric box `region` (from keyOf(min) to keyOf(max)), padded.
DenseVolume exportDenseVolume(const VoxelGrid& grid, const Aabb& region,
                              const DenseExportOptions& options = {});
/// The cells of grid.bounds() (every observed cell), padded.
DenseVolume exportObservedVolume(const VoxelGrid& grid, const DenseExportOptions& options = {});

/// The cells overlapping the metric box `region` (from keyOf(min) to keyOf(max), not padded).
/// Throws InvalidArgument when a corner leaves the grid's index range.
CellBox cellBoxOf(const Aabb& region, double resolution);

/// The metric box covered by the cells of `box` (cell faces, not centres); empty when box is.
Aabb metricBoundsOf(const CellBox& box, double resolution);

}  // namespace pvgrid
