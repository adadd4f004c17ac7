#pragma once
/// \file AnalysisFixtures.h
/// Grids and volumes with known content, shared by the analysis tests.

#include <cstdint>
#include <random>
#include <vector>

#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid::test {

/// A grid at `resolution` with `cells` random cells (random p in [0.15, 0.95]) inside the key box
/// [lo, hi], reproducible from `seed`.
inline VoxelGrid randomGrid(std::uint32_t seed, int cells, const VoxelKey& lo, const VoxelKey& hi,
                            double resolution = 0.1) {
  OccupancyOptions o;
  o.resolution = resolution;
  VoxelGrid grid(o);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> x(lo.x, hi.x), y(lo.y, hi.y), z(lo.z, hi.z);
  std::uniform_real_distribution<double> p(0.15, 0.95);
  for (int n = 0; n < cells; ++n)
    grid.setLogOdds({x(rng), y(rng), z(rng)}, logOddsOf(p(rng)));
  return grid;
}

/// A lattice of nx x ny x nz cells at `spacing` with its first centre at `origin`.
inline Lattice makeLattice(int nx, int ny, int nz, double spacing,
                           const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) {
  Lattice l;
  l.dims = Eigen::Vector3i(nx, ny, nz);
  l.spacing = spacing;
  l.origin = origin;
  return l;
}

/// A fully observed volume with p = f(centre) in every cell.
template <class F>
DenseVolume analyticVolume(const Lattice& lattice, F&& f) {
  DenseVolume v = DenseVolume::filled(lattice, 0.5f, false);
  for (int k = 0; k < lattice.dims.z(); ++k)
    for (int j = 0; j < lattice.dims.y(); ++j)
      for (int i = 0; i < lattice.dims.x(); ++i)
        v.setObserved(i, j, k, static_cast<float>(f(lattice.position(i, j, k))));
  return v;
}

}  // namespace pvgrid::test
