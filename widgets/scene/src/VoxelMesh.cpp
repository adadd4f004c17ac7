#include "pvgrid/scene/vtk/VoxelMesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include "pvgrid/Error.h"
#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid {
namespace {

/// Bits of a layer word (64 cells, bit x + 8 y) with x == 0, and with x == 7.
constexpr std::uint64_t kColumnX0 = 0x0101010101010101ull;
constexpr std::uint64_t kColumnX7 = 0x8080808080808080ull;
/// Vertices of a block's vertex lattice (9 per axis).
constexpr int kVertexEdge = kBlockEdge + 1;
constexpr int kBlockVertices = kVertexEdge * kVertexEdge * kVertexEdge;

/// The four corners of each face direction (-x, +x, -y, +y, -z, +z) as offsets from the cell's
/// lowest corner, counter-clockwise seen from outside.
constexpr int kCorners[6][4][3] = {
    {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}},  // -x
    {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}},  // +x
    {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},  // -y
    {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},  // +y
    {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}},  // -z
    {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},  // +z
};

/// The blocks of a selection: keys, masks, and a hash index for the neighbour lookups.
struct SelectedBlocks {
  std::vector<BlockKey> keys;
  std::vector<BlockMask> masks;
  /// Per selected block: index of the grid block it came from (or -1).
  std::vector<std::int64_t> source;
  std::unordered_map<BlockKey, std::uint32_t, VoxelKeyHash> index;

  void add(const BlockKey& key, const BlockMask& mask, std::int64_t from) {
    index.emplace(key, static_cast<std::uint32_t>(keys.size()));
    keys.push_back(key);
    masks.push_back(mask);
    source.push_back(from);
  }
  const BlockMask& find(const BlockKey& key) const {
    static const BlockMask kEmpty;
    const auto it = index.find(key);
    return it == index.end() ? kEmpty : masks[it->second];
  }
};

/// The exposed-face masks of one block: faces[direction][z layer].
struct FaceMasks {
  std::uint64_t faces[6][kBlockEdge];
  int count = 0;
};

FaceMasks exposedFaces(const SelectedBlocks& blocks, std::size_t b) {
  const BlockMask& m = blocks.masks[b];
  const BlockKey& k = blocks.keys[b];
  const BlockMask& nxm = blocks.find({k.x - 1, k.y, k.z});
  const BlockMask& nxp = blocks.find({k.x + 1, k.y, k.z});
  const BlockMask& nym = blocks.find({k.x, k.y - 1, k.z});
  const BlockMask& nyp = blocks.find({k.x, k.y + 1, k.z});
  const BlockMask& nzm = blocks.find({k.x, k.y, k.z - 1});
  const BlockMask& nzp = blocks.find({k.x, k.y, k.z + 1});
  FaceMasks f;
  for (int z = 0; z < kBlockEdge; ++z) {
    const std::uint64_t w = m.words[z];
    // Each shifted word holds, at a cell's bit, whether the neighbour cell is selected.
    const std::uint64_t xm = ((w << 1) & ~kColumnX0) | ((nxm.words[z] >> 7) & kColumnX0);
    const std::uint64_t xp = ((w >> 1) & ~kColumnX7) | ((nxp.words[z] << 7) & kColumnX7);
    const std::uint64_t ym = (w << 8) | (nym.words[z] >> 56);
    const std::uint64_t yp = (w >> 8) | (nyp.words[z] << 56);
    const std::uint64_t zm = z > 0 ? m.words[z - 1] : nzm.words[kBlockEdge - 1];
    const std::uint64_t zp = z + 1 < kBlockEdge ? m.words[z + 1] : nzp.words[0];
    f.faces[0][z] = w & ~xm;
    f.faces[1][z] = w & ~xp;
    f.faces[2][z] = w & ~ym;
    f.faces[3][z] = w & ~yp;
    f.faces[4][z] = w & ~zm;
    f.faces[5][z] = w & ~zp;
    for (int d = 0; d < 6; ++d)
      f.count += __builtin_popcountll(f.faces[d][z]);
  }
  return f;
}

/// Fills `values[offset]` with the colour scalar of every selected cell of selected block b.
using BlockValues = std::function<void(std::size_t b, float* values)>;

template <class Index>
vtkSmartPointer<vtkPolyData> facesToPolyData(const SelectedBlocks& blocks, double resolution,
                                             bool merge, const BlockValues& values_of,
                                             VoxelMeshStats* stats) {
  const std::size_t n_blocks = blocks.keys.size();
  std::vector<FaceMasks> masks(n_blocks);
  std::size_t faces = 0;
  std::size_t cells = 0;
  for (std::size_t b = 0; b < n_blocks; ++b) {
    masks[b] = exposedFaces(blocks, b);
    faces += static_cast<std::size_t>(masks[b].count);
    cells += static_cast<std::size_t>(blocks.masks[b].count());
  }

  vtkNew<vtkFloatArray> coords;
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(static_cast<vtkIdType>(4 * faces));  // upper bound, shrunk below
  float* xyz = coords->GetPointer(0);
  using IndexArray =
      std::conditional_t<std::is_same_v<Index, vtkTypeInt32>, vtkTypeInt32Array, vtkTypeInt64Array>;
  vtkNew<IndexArray> offsets;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(faces + 1));
  vtkNew<IndexArray> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(4 * faces));
  Index* off = offsets->GetPointer(0);
  Index* conn = connectivity->GetPointer(0);
  vtkNew<vtkFloatArray> p;
  p->SetName("p");
  p->SetNumberOfValues(static_cast<vtkIdType>(faces));
  float* pv = p->GetPointer(0);
  vtkNew<vtkUnsignedCharArray> axis;
  axis->SetName("normal_axis");
  axis->SetNumberOfValues(static_cast<vtkIdType>(faces));
  unsigned char* av = axis->GetPointer(0);

  // Vertex ids of the current block's 9^3 vertex lattice, valid where stamp == block + 1.
  std::vector<Index> vertex_id(kBlockVertices);
  std::vector<std::uint32_t> stamp(kBlockVertices, 0);
  std::vector<float> cell_values(kBlockCells, 0.0f);
  std::size_t quad = 0;
  Index next_point = 0;
  double block_origin[3] = {0.0, 0.0, 0.0};
  std::uint32_t mark = 0;
  // Emits the rectangle of direction d covering, in block-local cell coordinates, `slice` along
  // the normal axis, [a, a + w) along the first other axis and [c, c + h) along the second.
  const auto emit = [&](int d, int slice, int a, int w, int c, int h, float value) {
    const int normal = d / 2;
    const int axis_a = normal == 0 ? 1 : 0;
    const int axis_b = normal == 2 ? 1 : 2;
    off[quad] = static_cast<Index>(4 * quad);
    for (int k = 0; k < 4; ++k) {
      int vertex[3];
      vertex[normal] = slice + kCorners[d][k][normal];
      vertex[axis_a] = a + kCorners[d][k][axis_a] * w;
      vertex[axis_b] = c + kCorners[d][k][axis_b] * h;
      const auto v =
          static_cast<std::size_t>(vertex[0] + kVertexEdge * (vertex[1] + kVertexEdge * vertex[2]));
      if (stamp[v] != mark) {
        stamp[v] = mark;
        vertex_id[v] = next_point;
        float* out = xyz + 3 * static_cast<std::size_t>(next_point);
        for (int i = 0; i < 3; ++i)
          out[i] = static_cast<float>(block_origin[i] + vertex[i] * resolution);
        ++next_point;
      }
      conn[4 * quad + static_cast<std::size_t>(k)] = vertex_id[v];
    }
    pv[quad] = value;
    av[quad] = static_cast<unsigned char>(d);
    ++quad;
  };
  for (std::size_t b = 0; b < n_blocks; ++b) {
    if (masks[b].count == 0)
      continue;
    values_of(b, cell_values.data());
    mark = static_cast<std::uint32_t>(b) + 1;
    const BlockKey& key = blocks.keys[b];
    // World position of the block's lowest corner, in doubles (large indices stay exact).
    block_origin[0] = static_cast<double>(key.x) * kBlockEdge * resolution;
    block_origin[1] = static_cast<double>(key.y) * kBlockEdge * resolution;
    block_origin[2] = static_cast<double>(key.z) * kBlockEdge * resolution;
    for (int d = 0; d < 6; ++d) {
      const int normal = d / 2;
      const int axis_a = normal == 0 ? 1 : 0;
      const int axis_b = normal == 2 ? 1 : 2;
      const auto offsetOf = [&](int slice, int a, int c) {
        int cell[3];
        cell[normal] = slice;
        cell[axis_a] = a;
        cell[axis_b] = c;
        return cell[0] + 8 * cell[1] + 64 * cell[2];
      };
      // The faces of this direction as one 8 x 8 mask per slice along the normal, bit a + 8 c.
      std::uint64_t todo_of[kBlockEdge] = {};
      for (int z = 0; z < kBlockEdge; ++z) {
        for (std::uint64_t bits = masks[b].faces[d][z]; bits != 0; bits &= bits - 1) {
          const int bit = __builtin_ctzll(bits);
          const int cell[3] = {bit & 7, bit >> 3, z};
          todo_of[cell[normal]] |= std::uint64_t(1) << (cell[axis_a] + 8 * cell[axis_b]);
        }
      }
      for (int slice = 0; slice < kBlockEdge; ++slice) {
        std::uint64_t todo = todo_of[slice];
        while (todo != 0) {
          const int first = __builtin_ctzll(todo);
          const int a = first & 7;
          const int c = first >> 3;
          const float value = cell_values[static_cast<std::size_t>(offsetOf(slice, a, c))];
          if (!merge) {
            todo &= todo - 1;
            emit(d, slice, a, 1, c, 1, value);
            continue;
          }
          // Greedy rectangle of equal value: widest run along a, then as many rows as match.
          const auto same = [&](int aa, int cc) {
            return ((todo >> (aa + 8 * cc)) & 1u) &&
                   cell_values[static_cast<std::size_t>(offsetOf(slice, aa, cc))] == value;
          };
          int w = 1;
          while (a + w < kBlockEdge && same(a + w, c))
            ++w;
          int h = 1;
          while (c + h < kBlockEdge) {
            bool row = true;
            for (int i = 0; i < w && row; ++i)
              row = same(a + i, c + h);
            if (!row)
              break;
            ++h;
          }
          const std::uint64_t run = ((std::uint64_t(1) << w) - 1) << a;
          for (int j = 0; j < h; ++j)
            todo &= ~(run << (8 * (c + j)));
          emit(d, slice, a, w, c, h, value);
        }
      }
    }
  }
  off[quad] = static_cast<Index>(4 * quad);
  coords->SetNumberOfTuples(static_cast<vtkIdType>(next_point));
  coords->Squeeze();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(quad + 1));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(4 * quad));
  p->SetNumberOfValues(static_cast<vtkIdType>(quad));
  axis->SetNumberOfValues(static_cast<vtkIdType>(quad));

  vtkNew<vtkPoints> points;
  points->SetData(coords);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  poly->GetCellData()->AddArray(axis);
  poly->GetCellData()->SetScalars(p);
  if (stats) {
    stats->cells = cells;
    stats->faces = faces;
    stats->quads = quad;
    stats->points = static_cast<std::size_t>(next_point);
    stats->blocks = n_blocks;
  }
  return poly;
}

vtkSmartPointer<vtkPolyData> buildFaces(const SelectedBlocks& blocks, double resolution, bool merge,
                                        const BlockValues& values_of, VoxelMeshStats* stats) {
  std::size_t faces_bound = 0;
  for (const BlockMask& m : blocks.masks)
    faces_bound += 6 * static_cast<std::size_t>(m.count());
  if (4 * faces_bound < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    return facesToPolyData<vtkTypeInt32>(blocks, resolution, merge, values_of, stats);
  return facesToPolyData<vtkTypeInt64>(blocks, resolution, merge, values_of, stats);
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

}  // namespace

vtkSmartPointer<vtkPolyData> buildVoxelFaceMesh(const VoxelGrid& grid,
                                                const VoxelSelection& selection,
                                                VoxelMeshStats* stats) {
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
  return buildFaces(blocks, grid.resolution(), selection.merge, values_of, stats);
}

vtkSmartPointer<vtkPolyData> buildUnknownFaceMesh(const VoxelGrid& grid,
                                                  const VoxelSelection& selection,
                                                  VoxelMeshStats* stats, std::size_t max_cells) {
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
  return buildFaces(blocks, grid.resolution(), selection.merge, values_of, stats);
}

}  // namespace pvgrid
