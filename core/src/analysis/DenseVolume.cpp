#include "pvgrid/analysis/DenseVolume.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>

#include "pvgrid/Error.h"

namespace pvgrid {
namespace {

/// A cell box widened by `pad` on every side, checked against the int32 key range.
CellBox padded(const CellBox& box, int pad) {
  CellBox out = box;
  for (int a = 0; a < 3; ++a) {
    const std::int64_t lo = std::int64_t(box.min[a]) - pad;
    const std::int64_t hi = std::int64_t(box.max[a]) + pad;
    if (lo < -std::int64_t(kMaxCellIndex) || hi > std::int64_t(kMaxCellIndex)) {
      throw InvalidArgument("dense volume: padded box leaves the grid's index range");
    }
    out.min[a] = static_cast<std::int32_t>(lo);
    out.max[a] = static_cast<std::int32_t>(hi);
  }
  return out;
}

/// Refuses boxes above the cell limit, naming the requested dims.
Eigen::Vector3i checkedDims(const CellBox& box, std::size_t max_cells) {
  std::int64_t n[3];
  double total = 1.0;
  for (int a = 0; a < 3; ++a) {
    n[a] = std::int64_t(box.max[a]) - box.min[a] + 1;
    total *= static_cast<double>(n[a]);
  }
  if (total > static_cast<double>(max_cells)) {
    throw InvalidArgument("dense volume of " + std::to_string(n[0]) + " x " + std::to_string(n[1]) +
                          " x " + std::to_string(n[2]) + " cells exceeds the limit of " +
                          std::to_string(max_cells) + " cells");
  }
  return {static_cast<int>(n[0]), static_cast<int>(n[1]), static_cast<int>(n[2])};
}

bool blockInRange(const BlockKey& k, const BlockKey& lo, const BlockKey& hi) {
  return k.x >= lo.x && k.y >= lo.y && k.z >= lo.z && k.x <= hi.x && k.y <= hi.y && k.z <= hi.z;
}

/// Writes the observed cells of `block` that lie in `box` into `volume`.
void copyBlock(const Block& block, const CellBox& box, double tau, DenseVolume& volume) {
  const Lattice& l = volume.lattice;
  block.forEachObserved([&](int offset, float log_odds) {
    const VoxelKey k = cellKeyOf(block.key(), offset);
    if (k.x < box.min.x || k.y < box.min.y || k.z < box.min.z || k.x > box.max.x ||
        k.y > box.max.y || k.z > box.max.z)
      return;
    const std::size_t n = l.index(k.x - box.min.x, k.y - box.min.y, k.z - box.min.z);
    volume.probability[n] = static_cast<float>(probabilityOf(log_odds, tau));
    volume.unknown[n] = 0;
  });
}

}  // namespace

DenseVolume DenseVolume::filled(const Lattice& lattice, float p, bool unknown) {
  DenseVolume v;
  v.lattice = lattice;
  v.probability.assign(lattice.cellCount(), p);
  v.unknown.assign(lattice.cellCount(), unknown ? 1 : 0);
  return v;
}

std::size_t DenseVolume::unknownCount() const {
  return static_cast<std::size_t>(std::count(unknown.begin(), unknown.end(), std::uint8_t(1)));
}

Aabb metricBoundsOf(const CellBox& box, double resolution) {
  Aabb a;
  if (box.isEmpty())
    return a;
  a.min = Eigen::Vector3d(box.min.x, box.min.y, box.min.z) * resolution;
  a.max = Eigen::Vector3d(double(box.max.x) + 1, double(box.max.y) + 1, double(box.max.z) + 1) *
          resolution;
  return a;
}

DenseVolume exportDenseVolume(const VoxelGrid& grid, const CellBox& requested,
                              const DenseExportOptions& options) {
  if (options.padding_cells < 0)
    throw InvalidArgument("dense volume: padding_cells must be >= 0");
  if (requested.isEmpty())
    return {};
  const CellBox box = padded(requested, options.padding_cells);
  Lattice lattice;
  lattice.dims = checkedDims(box, options.max_cells);
  lattice.spacing = grid.resolution();
  lattice.first_key = box.min;
  lattice.origin = grid.centerOf(box.min);
  DenseVolume volume = DenseVolume::filled(lattice, 0.5f, true);

  const double tau = grid.options().tau;
  const BlockKey lo = blockKeyOf(box.min);
  const BlockKey hi = blockKeyOf(box.max);
  const double range_blocks =
      (double(hi.x) - lo.x + 1) * (double(hi.y) - lo.y + 1) * (double(hi.z) - lo.z + 1);
  if (range_blocks <= static_cast<double>(grid.blockCount())) {
    // Small box in a large map: look up the blocks of the box.
    for (std::int32_t z = lo.z; z <= hi.z; ++z)
      for (std::int32_t y = lo.y; y <= hi.y; ++y)
        for (std::int32_t x = lo.x; x <= hi.x; ++x)
          if (const Block* block = grid.findBlock({x, y, z}))
            copyBlock(*block, box, tau, volume);
  } else {
    // Box larger than the map: visit the allocated blocks once.
    for (const Block& block : grid.blocks())
      if (blockInRange(block.key(), lo, hi))
        copyBlock(block, box, tau, volume);
  }
  return volume;
}

DenseVolume exportDenseVolume(const VoxelGrid& grid, const Aabb& region,
                              const DenseExportOptions& options) {
  if (region.isEmpty())
    return {};
  return exportDenseVolume(grid, cellBoxOf(region, grid.resolution()), options);
}

CellBox cellBoxOf(const Aabb& region, double resolution) {
  const double inv = 1.0 / resolution;
  CellBox box;
  for (int a = 0; a < 3; ++a) {
    if (!cellIndexChecked(region.min[a], inv, box.min[a]) ||
        !cellIndexChecked(region.max[a], inv, box.max[a]))
      throw InvalidArgument("dense volume: region leaves the grid's index range");
  }
  return box;
}

DenseVolume exportObservedVolume(const VoxelGrid& grid, const DenseExportOptions& options) {
  return exportDenseVolume(grid, grid.bounds(), options);
}

}  // namespace pvgrid
