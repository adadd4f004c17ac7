#include "pvgrid/scene/vtk/VoxelMesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>

#include "BlockFaces.h"
#include "FaceMeshArrays.h"
#include "pvgrid/Error.h"
#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid {
namespace {

/// Vertices of a block's vertex lattice (9 per axis).
constexpr int kVertexEdge = kBlockEdge + 1;
constexpr int kBlockVertices = kVertexEdge * kVertexEdge * kVertexEdge;

/// Fills `values[offset]` with the colour scalar of every selected cell of selected block b.
using BlockValues = std::function<void(std::size_t b, float* values)>;

/// The face meshes of the selected blocks: one (vertices shared inside a block; direction -1) or,
/// with `by_direction`, the non-empty groups of each direction and opening (four vertices of its
/// own per quad).
template <class Index>
std::vector<VoxelFaceGroup> facesToPolyData(const SelectedBlocks& blocks, double resolution,
                                            const VoxelSelection& selection, bool by_direction,
                                            const BlockValues& values_of, VoxelMeshStats* stats) {
  RectangleOptions options;
  options.merge = selection.merge;
  options.through_solid = selection.merge_through_solid;
  options.by_opening = by_direction && selection.group_by_opening;
  const std::size_t n_blocks = blocks.keys.size();
  std::vector<FaceMasks> masks(n_blocks);
  std::size_t faces = 0;
  std::size_t faces_of[6] = {};
  std::size_t cells = 0;
  for (std::size_t b = 0; b < n_blocks; ++b) {
    masks[b] = exposedFaces(blocks, b);
    for (int d = 0; d < 6; ++d)
      faces_of[d] += static_cast<std::size_t>(masks[b].count_of[d]);
    faces += static_cast<std::size_t>(masks[b].count());
    cells += static_cast<std::size_t>(blocks.masks[b].count());
  }

  // One writer, or one per direction and opening (index 7 d + opening).
  constexpr int kGroups = kOpenWide + 1;
  std::vector<QuadWriter<Index>> writers;
  for (int g = 0; g < (by_direction ? 6 * kGroups : 1); ++g) {
    const bool wide = g % kGroups == kOpenWide;
    writers.emplace_back(by_direction ? (wide ? faces_of[g / kGroups] : 0) : faces, resolution);
  }
  // One mesh: vertex ids of the current block's 9^3 vertex lattice, valid where stamp == block
  // + 1, points at the block's lowest corner plus lattice steps (large indices stay exact).
  // Per group: four points of its own per quad, at global vertex indices.
  std::vector<Index> vertex_id(by_direction ? 0 : kBlockVertices);
  std::vector<std::uint32_t> stamp(by_direction ? 0 : kBlockVertices, 0);
  std::vector<float> cell_values(kBlockCells, 0.0f);
  for (std::size_t b = 0; b < n_blocks; ++b) {
    if (masks[b].count() == 0)
      continue;
    values_of(b, cell_values.data());
    const auto mark = static_cast<std::uint32_t>(b) + 1;
    const BlockKey& key = blocks.keys[b];
    std::array<std::int64_t, 3> lowest{};
    double origin[3] = {0.0, 0.0, 0.0};
    if (!by_direction) {
      lowest = {std::int64_t(key.x) * kBlockEdge, std::int64_t(key.y) * kBlockEdge,
                std::int64_t(key.z) * kBlockEdge};
      for (std::size_t i = 0; i < 3; ++i)
        origin[i] = static_cast<double>(lowest[i]) * resolution;
    }
    blockRectangles(blocks, masks[b], b, cell_values.data(), options, [&](const FaceRect& rect) {
      QuadWriter<Index>& writer =
          writers[by_direction ? static_cast<std::size_t>(kGroups * rect.d + rect.opening) : 0];
      Index ids[4];
      for (int k = 0; k < 4; ++k) {
        std::array<std::int64_t, 3> v = QuadWriter<Index>::corner(rect, k);
        for (std::size_t i = 0; i < 3; ++i)
          v[i] -= lowest[i];
        if (by_direction) {
          ids[k] = writer.addPoint(origin, v);
          continue;
        }
        const auto at = static_cast<std::size_t>(v[0] + kVertexEdge * (v[1] + kVertexEdge * v[2]));
        if (stamp[at] != mark) {
          stamp[at] = mark;
          vertex_id[at] = writer.addPoint(origin, v);
        }
        ids[k] = vertex_id[at];
      }
      writer.addQuad(rect, ids);
    });
  }
  std::vector<VoxelFaceGroup> groups;
  if (stats)
    *stats = VoxelMeshStats{cells, faces, 0, 0, n_blocks};
  for (std::size_t g = 0; g < writers.size(); ++g) {
    QuadWriter<Index>& writer = writers[g];
    if (stats) {
      stats->quads += writer.quads();
      stats->points += writer.points();
    }
    if (!by_direction) {
      groups.push_back({-1, -1, writer.finish()});
    } else if (writer.quads() > 0) {
      const int opening = static_cast<int>(g % kGroups);
      groups.push_back(
          {static_cast<int>(g / kGroups), opening == kOpenWide ? -1 : opening, writer.finish()});
    }
  }
  return groups;
}

std::vector<VoxelFaceGroup> buildFaces(const SelectedBlocks& blocks, double resolution,
                                       const VoxelSelection& selection, bool by_direction,
                                       const BlockValues& values_of, VoxelMeshStats* stats) {
  std::size_t faces_bound = 0;
  for (const BlockMask& m : blocks.masks)
    faces_bound += 6 * static_cast<std::size_t>(m.count());
  if (4 * faces_bound < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    return facesToPolyData<vtkTypeInt32>(blocks, resolution, selection, by_direction, values_of,
                                         stats);
  }
  return facesToPolyData<vtkTypeInt64>(blocks, resolution, selection, by_direction, values_of,
                                       stats);
}

/// The one mesh of buildFaces without by_direction.
vtkSmartPointer<vtkPolyData> single(const std::vector<VoxelFaceGroup>& groups) {
  return groups.front().mesh;
}

/// Clears the z layers of `mask` (block z index bz) whose cell centres lie outside the limits.
void clipLayers(BlockMask& mask, std::int32_t block_z, std::int32_t z_lo, std::int32_t z_hi) {
  for (int z = 0; z < kBlockEdge; ++z) {
    const std::int64_t kz = static_cast<std::int64_t>(block_z) * kBlockEdge + z;
    if (kz < z_lo || kz > z_hi)
      mask.words[z] = 0;
  }
}

/// Cell z index limits from the metric centre limits of `selection`.
void zLimits(const VoxelSelection& selection, double resolution, std::int32_t& lo,
             std::int32_t& hi) {
  lo = std::numeric_limits<std::int32_t>::min();
  hi = std::numeric_limits<std::int32_t>::max();
  // Centre (k + 0.5) h <= max_z  <=>  k <= max_z / h - 0.5.
  if (selection.max_z)
    hi = highestCellAtOrBelow(*selection.max_z, resolution);
  if (selection.min_z) {
    lo = static_cast<std::int32_t>(
        std::clamp(std::ceil(*selection.min_z / resolution - 0.5), -kMaxCellIndex, kMaxCellIndex));
  }
}

std::vector<VoxelFaceGroup> selectedFaces(const VoxelGrid& grid, const VoxelSelection& selection,
                                          bool by_direction, VoxelMeshStats* stats) {
  const ProbabilityRange& range = selection.range;
  if (!(range.min >= 0.0 && range.max <= 1.0 && range.min <= range.max)) {
    throw InvalidArgument("probability range must satisfy 0 <= min <= max <= 1");
  }
  const double tau = grid.options().tau;
  // The range in log-odds (p is strictly increasing in L); cells within a small margin of an end
  // are decided on p itself, so the selection is exactly range.contains(p).
  const auto logit = [tau](double p) {
    if (p <= 0.0)
      return -std::numeric_limits<double>::infinity();
    if (p >= 1.0)
      return std::numeric_limits<double>::infinity();
    return tau * std::log(p / (1.0 - p));
  };
  const double l_lo = logit(range.min);
  const double l_hi = logit(range.max);
  constexpr double kMargin = 1e-4;
  std::int32_t z_lo = 0;
  std::int32_t z_hi = 0;
  zLimits(selection, grid.resolution(), z_lo, z_hi);

  SelectedBlocks blocks;
  const std::vector<Block>& grid_blocks = grid.blocks();
  for (std::size_t g = 0; g < grid_blocks.size(); ++g) {
    const Block& block = grid_blocks[g];
    BlockMask mask;
    block.forEachObserved([&](int offset, float l) {
      bool in = l > l_lo + kMargin && l < l_hi - kMargin;
      if (!in && l >= l_lo - kMargin && l <= l_hi + kMargin)
        in = range.contains(probabilityOf(l, tau));
      if (in)
        mask.set(offset);
    });
    clipLayers(mask, block.key().z, z_lo, z_hi);
    if (!mask.none())
      blocks.add(block.key(), mask, static_cast<std::int64_t>(g));
  }
  const BlockValues values_of = [&](std::size_t b, float* values) {
    const Block& block = grid_blocks[static_cast<std::size_t>(blocks.source[b])];
    const BlockMask& mask = blocks.masks[b];
    block.forEachObserved([&](int offset, float l) {
      if (mask.test(offset))
        values[offset] = static_cast<float>(probabilityOf(l, tau));
    });
  };
  return buildFaces(blocks, grid.resolution(), selection, by_direction, values_of, stats);
}

std::vector<VoxelFaceGroup> unknownFaces(const VoxelGrid& grid, const VoxelSelection& selection,
                                         bool by_direction, VoxelMeshStats* stats,
                                         std::size_t max_cells) {
  const CellBox box = grid.bounds();
  SelectedBlocks blocks;
  if (!box.isEmpty()) {
    if (box.volumeCells() > static_cast<double>(max_cells)) {
      throw InvalidArgument("the unknown space of the grid's bounds has " +
                            std::to_string(static_cast<long long>(box.volumeCells())) +
                            " cells, more than the limit of " + std::to_string(max_cells));
    }
    std::int32_t z_lo = 0;
    std::int32_t z_hi = 0;
    zLimits(selection, grid.resolution(), z_lo, z_hi);
    const BlockKey lo = blockKeyOf(box.min);
    const BlockKey hi = blockKeyOf(box.max);
    for (std::int32_t bz = lo.z; bz <= hi.z; ++bz) {
      for (std::int32_t by = lo.y; by <= hi.y; ++by) {
        for (std::int32_t bx = lo.x; bx <= hi.x; ++bx) {
          const BlockKey key{bx, by, bz};
          BlockMask mask;
          const Block* block = grid.findBlock(key);
          for (int offset = 0; offset < kBlockCells; ++offset) {
            const VoxelKey c = cellKeyOf(key, offset);
            const bool inside = c.x >= box.min.x && c.x <= box.max.x && c.y >= box.min.y &&
                                c.y <= box.max.y && c.z >= std::max(box.min.z, z_lo) &&
                                c.z <= std::min(box.max.z, z_hi);
            if (inside && !(block && block->isObserved(offset)))
              mask.set(offset);
          }
          if (!mask.none())
            blocks.add(key, mask, -1);
        }
      }
    }
  }
  const BlockValues values_of = [](std::size_t, float* values) {
    std::fill(values, values + kBlockCells, 0.5f);
  };
  return buildFaces(blocks, grid.resolution(), selection, by_direction, values_of, stats);
}

}  // namespace

vtkSmartPointer<vtkPolyData> buildVoxelFaceMesh(const VoxelGrid& grid,
                                                const VoxelSelection& selection,
                                                VoxelMeshStats* stats) {
  return single(selectedFaces(grid, selection, false, stats));
}

VoxelFaceMeshes buildVoxelFaceMeshes(const VoxelGrid& grid, const VoxelSelection& selection,
                                     VoxelMeshStats* stats) {
  return selectedFaces(grid, selection, true, stats);
}

vtkSmartPointer<vtkPolyData> buildUnknownFaceMesh(const VoxelGrid& grid,
                                                  const VoxelSelection& selection,
                                                  VoxelMeshStats* stats, std::size_t max_cells) {
  return single(unknownFaces(grid, selection, false, stats, max_cells));
}

VoxelFaceMeshes buildUnknownFaceMeshes(const VoxelGrid& grid, const VoxelSelection& selection,
                                       VoxelMeshStats* stats, std::size_t max_cells) {
  return unknownFaces(grid, selection, true, stats, max_cells);
}

}  // namespace pvgrid
