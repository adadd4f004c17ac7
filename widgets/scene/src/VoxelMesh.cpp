#include "pvgrid/scene/vtk/VoxelMesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <limits>
#include <new>
#include <optional>
#include <type_traits>
#include <unordered_map>
#include <utility>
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

/// The exposed-face masks of one block: faces[direction][z layer]; covered[direction][z layer]
/// marks the face positions whose neighbour cell across the face (in front of it) is selected,
/// so that a face drawn there lies inside the selection's solid and is never seen.
struct FaceMasks {
  std::uint64_t faces[6][kBlockEdge];
  std::uint64_t covered[6][kBlockEdge];
  /// Exposed faces in all, and per direction.
  int count = 0;
  int count_of[6] = {};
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
    const std::uint64_t front[6] = {xm, xp, ym, yp, zm, zp};
    for (int d = 0; d < 6; ++d) {
      f.faces[d][z] = w & ~front[d];
      f.covered[d][z] = front[d];
      const int n = __builtin_popcountll(f.faces[d][z]);
      f.count_of[d] += n;
      f.count += n;
    }
  }
  return f;
}

/// Transposes an 8 x 8 bit matrix held as bit column + 8 row.
std::uint64_t transpose8x8(std::uint64_t m) {
  std::uint64_t t = (m ^ (m >> 7)) & 0x00AA00AA00AA00AAull;
  m ^= t ^ (t << 7);
  t = (m ^ (m >> 14)) & 0x0000CCCC0000CCCCull;
  m ^= t ^ (t << 14);
  t = (m ^ (m >> 28)) & 0x00000000F0F0F0F0ull;
  m ^= t ^ (t << 28);
  return m;
}

/// Re-indexes a block's z-layer words (bit x + 8 y) as one mask per slice along `normal`, with
/// bit a + 8 c, a and c the other two axes in x, y, z order.
void toSliceMasks(const std::uint64_t (&layers)[kBlockEdge], int normal,
                  std::uint64_t (&slices)[kBlockEdge]) {
  if (normal == 2) {
    std::copy(layers, layers + kBlockEdge, slices);
    return;
  }
  std::fill(slices, slices + kBlockEdge, std::uint64_t(0));
  for (int z = 0; z < kBlockEdge; ++z) {
    // Along y: slice y is byte y of layer z. Along x: slice x is byte x of the transposed layer.
    const std::uint64_t rows = normal == 1 ? layers[z] : transpose8x8(layers[z]);
    for (int s = 0; s < kBlockEdge; ++s)
      slices[s] |= ((rows >> (8 * s)) & 0xFFu) << (8 * z);
  }
}

/// Fills `values[offset]` with the colour scalar of every selected cell of selected block b.
using BlockValues = std::function<void(std::size_t b, float* values)>;

/// FaceRect::opening of faces whose empty front cell is open on more than one side.
constexpr std::uint8_t kOpenWide = 6;

/// The selected cells of a block and a 2-cell border from its 26 neighbours: bit x + 2 of
/// rows[z + 2][y + 2] for local x, y, z in [-2, 9].
struct PaddedCells {
  std::uint16_t rows[kBlockEdge + 4][kBlockEdge + 4] = {};

  PaddedCells(const SelectedBlocks& blocks, const BlockKey& key) {
    for (int bz = -1; bz <= 1; ++bz) {
      for (int by = -1; by <= 1; ++by) {
        for (int bx = -1; bx <= 1; ++bx) {
          const BlockMask& m = blocks.find({key.x + bx, key.y + by, key.z + bz});
          if (m.none())
            continue;
          for (int z = 0; z < kBlockEdge; ++z) {
            const int pz = bz * kBlockEdge + z + 2;
            if (pz < 0 || pz >= kBlockEdge + 4 || m.words[z] == 0)
              continue;
            for (int y = 0; y < kBlockEdge; ++y) {
              const int py = by * kBlockEdge + y + 2;
              if (py < 0 || py >= kBlockEdge + 4)
                continue;
              const auto row = static_cast<unsigned>((m.words[z] >> (8 * y)) & 0xFFu);
              const unsigned placed = bx < 0 ? row >> 6 : bx == 0 ? row << 2 : (row & 3u) << 10;
              rows[pz][py] = static_cast<std::uint16_t>(rows[pz][py] | placed);
            }
          }
        }
      }
    }
  }
  bool selected(int x, int y, int z) const { return (rows[z + 2][y + 2] >> (x + 2)) & 1u; }
};

/// Unit steps of the six directions -x, +x, -y, +y, -z, +z.
constexpr int kStep[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};

/// The opening of the face of local cell (x, y, z) in direction d: the only side of the empty
/// cell in front of it whose neighbour is not selected (a pocket, seen only through that side),
/// d itself for a closed cell, kOpenWide otherwise.
std::uint8_t openingOf(const PaddedCells& cells, int x, int y, int z, int d) {
  const int ax = x + kStep[d][0];
  const int ay = y + kStep[d][1];
  const int az = z + kStep[d][2];
  const int back = d ^ 1;  // the side towards the face's own cell
  int open = -1;
  for (int s = 0; s < 6; ++s) {
    if (s == back || cells.selected(ax + kStep[s][0], ay + kStep[s][1], az + kStep[s][2]))
      continue;
    if (open >= 0)
      return kOpenWide;
    open = s;
  }
  return static_cast<std::uint8_t>(open >= 0 ? open : d);
}

/// A rectangle of faces of one direction in global cell indices: `plane` along the normal (the
/// cell index whose face it is), [a, a + w) and [c, c + h) along the other two axes in x, y, z
/// order.
struct FaceRect {
  std::int32_t plane = 0;
  std::int32_t a = 0;
  std::int32_t c = 0;
  std::int32_t w = 1;
  std::int32_t h = 1;
  std::uint8_t d = 0;
  /// The only open side (0..5) of the empty cell in front of the faces, or kOpenWide.
  std::uint8_t opening = kOpenWide;
  float value = 0.0f;
};

/// The tangential axes of a face direction: a then c, in x, y, z order.
constexpr int axisA(int d) {
  return d / 2 == 0 ? 1 : 0;
}
constexpr int axisC(int d) {
  return d / 2 == 2 ? 1 : 2;
}

/// The faces of block b as rectangles, block by block, by direction, by slice: one per face, or
/// (with `merge`) greedy rectangles of equal value, widest run along a first, spanning covered
/// positions when `through_solid`. `cell_values` holds the block's values by cell offset.
template <class Sink>
void blockRectangles(const SelectedBlocks& blocks, const FaceMasks& masks, std::size_t b,
                     const float* cell_values, bool merge, bool through_solid, bool by_opening,
                     Sink&& sink) {
  const BlockKey& key = blocks.keys[b];
  const std::int32_t origin[3] = {key.x * kBlockEdge, key.y * kBlockEdge, key.z * kBlockEdge};
  std::optional<PaddedCells> padded;
  if (by_opening)
    padded.emplace(blocks, key);
  for (int d = 0; d < 6; ++d) {
    const int normal = d / 2;
    const int axis_a = axisA(d);
    const int axis_b = axisC(d);
    const auto offsetOf = [&](int slice, int a, int c) {
      int cell[3];
      cell[normal] = slice;
      cell[axis_a] = a;
      cell[axis_b] = c;
      return static_cast<std::size_t>(cell[0] + 8 * cell[1] + 64 * cell[2]);
    };
    // The faces of this direction as one 8 x 8 mask per slice along the normal, bit a + 8 c.
    std::uint64_t todo_of[kBlockEdge];
    std::uint64_t cover_of[kBlockEdge] = {};
    toSliceMasks(masks.faces[d], normal, todo_of);
    if (through_solid)
      toSliceMasks(masks.covered[d], normal, cover_of);
    for (int slice = 0; slice < kBlockEdge; ++slice) {
      // The faces of the slice by opening (all kOpenWide unless by_opening).
      std::uint64_t todo_by[kOpenWide + 1] = {};
      todo_by[kOpenWide] = todo_of[slice];
      if (padded) {
        todo_by[kOpenWide] = 0;
        for (std::uint64_t bits = todo_of[slice]; bits != 0; bits &= bits - 1) {
          const int bit = __builtin_ctzll(bits);
          int cell[3];
          cell[normal] = slice;
          cell[axis_a] = bit & 7;
          cell[axis_b] = bit >> 3;
          todo_by[openingOf(*padded, cell[0], cell[1], cell[2], d)] |= std::uint64_t(1) << bit;
        }
      }
      const std::uint64_t cover = cover_of[slice];
      for (int opening = 0; opening <= kOpenWide; ++opening) {
        std::uint64_t todo = todo_by[opening];
        while (todo != 0) {
          const int first = __builtin_ctzll(todo);
          const int a = first & 7;
          const int c = first >> 3;
          const float value = cell_values[offsetOf(slice, a, c)];
          int w = 1;
          int h = 1;
          if (!merge) {
            todo &= todo - 1;
          } else {
            // Covered positions (inside the solid) may be spanned, never end the rectangle.
            const auto usable = [&](int aa, int cc) {
              const int bit = aa + 8 * cc;
              return ((cover >> bit) & 1u) ||
                     (((todo >> bit) & 1u) && cell_values[offsetOf(slice, aa, cc)] == value);
            };
            while (a + w < kBlockEdge && usable(a + w, c))
              ++w;
            while (c + h < kBlockEdge) {
              bool row = true;
              for (int i = 0; i < w && row; ++i)
                row = usable(a + i, c + h);
              if (!row)
                break;
              ++h;
            }
            const auto rectangle = [](int a0, int width, int c0, int height) {
              const std::uint64_t run = ((std::uint64_t(1) << width) - 1) << a0;
              std::uint64_t bits = 0;
              for (int j = 0; j < height; ++j)
                bits |= run << (8 * (c0 + j));
              return bits;
            };
            while (w > 1 && (todo & rectangle(a + w - 1, 1, c, h)) == 0)
              --w;
            while (h > 1 && (todo & rectangle(a, w, c + h - 1, 1)) == 0)
              --h;
            todo &= ~rectangle(a, w, c, h);
          }
          FaceRect rect;
          rect.d = static_cast<std::uint8_t>(d);
          rect.plane = origin[normal] + slice;
          rect.a = origin[axis_a] + a;
          rect.c = origin[axis_b] + c;
          rect.w = w;
          rect.h = h;
          rect.value = value;
          rect.opening = static_cast<std::uint8_t>(opening);
          sink(rect);
        }
      }
    }
  }
}

/// A growing array in malloc'd memory that a VTK array can take over without a copy (realloc
/// grows large arrays in place, where std::vector would copy them).
template <class T>
class GrowingArray {
 public:
  GrowingArray() = default;
  GrowingArray(const GrowingArray&) = delete;
  GrowingArray& operator=(const GrowingArray&) = delete;
  GrowingArray(GrowingArray&& other) noexcept
      : data_(std::exchange(other.data_, nullptr)),
        size_(std::exchange(other.size_, 0)),
        capacity_(std::exchange(other.capacity_, 0)) {}
  ~GrowingArray() { std::free(data_); }

  void reserve(std::size_t n) {
    if (n <= capacity_)
      return;
    auto* grown = static_cast<T*>(std::realloc(data_, n * sizeof(T)));
    if (!grown)
      throw std::bad_alloc();
    data_ = grown;
    capacity_ = n;
  }
  void push_back(T value) {
    if (size_ == capacity_)
      reserve(std::max<std::size_t>(64, 2 * capacity_));
    data_[size_++] = value;
  }
  std::size_t size() const { return size_; }

  /// Hands the values to `array` (which frees them), leaving this empty.
  template <class Array>
  void moveInto(Array* array) {
    // Give back the unused reserve (shrinking realloc keeps the values); never a null pointer.
    if (auto* fitted =
            static_cast<T*>(std::realloc(data_, std::max<std::size_t>(size_, 1) * sizeof(T)))) {
      data_ = fitted;
      capacity_ = std::max<std::size_t>(size_, 1);
    }
    array->SetArray(data_, static_cast<vtkIdType>(size_), 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    data_ = nullptr;
    size_ = capacity_ = 0;
  }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

/// The quads of a face mesh under construction: points, cells and their "p" and "normal_axis".
template <class Index>
class QuadWriter {
 public:
  QuadWriter(std::size_t expected_quads, double resolution) : resolution_(resolution) {
    coords_.reserve(12 * expected_quads);
    connectivity_.reserve(4 * expected_quads);
    p_.reserve(expected_quads);
    axis_.reserve(expected_quads);
  }

  /// Corner k (0..3, counter-clockwise from outside) of `rect`, as global vertex indices.
  static std::array<std::int64_t, 3> corner(const FaceRect& rect, int k) {
    const int d = rect.d;
    const int normal = d / 2;
    std::array<std::int64_t, 3> v{};
    v[static_cast<std::size_t>(normal)] = std::int64_t(rect.plane) + kCorners[d][k][normal];
    v[static_cast<std::size_t>(axisA(d))] =
        std::int64_t(rect.a) + std::int64_t(kCorners[d][k][axisA(d)]) * rect.w;
    v[static_cast<std::size_t>(axisC(d))] =
        std::int64_t(rect.c) + std::int64_t(kCorners[d][k][axisC(d)]) * rect.h;
    return v;
  }

  /// Appends a point at `block_origin` + `local` vertex steps (metres); returns its id.
  Index addPoint(const double* block_origin, const std::array<std::int64_t, 3>& local) {
    for (std::size_t i = 0; i < 3; ++i) {
      coords_.push_back(
          static_cast<float>(block_origin[i] + static_cast<double>(local[i]) * resolution_));
    }
    return points_++;
  }

  /// Appends the quad of `rect` with the point ids of its four corners.
  void addQuad(const FaceRect& rect, const Index (&ids)[4]) {
    for (const Index id : ids)
      connectivity_.push_back(id);
    p_.push_back(rect.value);
    axis_.push_back(rect.d);
  }

  std::size_t quads() const { return p_.size(); }
  std::size_t points() const { return static_cast<std::size_t>(points_); }

  /// The mesh of the quads written (the writer is left empty).
  vtkSmartPointer<vtkPolyData> finish() {
    const auto n = static_cast<vtkIdType>(p_.size());
    vtkNew<vtkFloatArray> coords;
    coords->SetNumberOfComponents(3);
    coords_.moveInto(coords.GetPointer());
    vtkNew<IndexArray> offsets;
    offsets->SetNumberOfValues(n + 1);
    Index* offset = offsets->GetPointer(0);
    for (vtkIdType q = 0; q <= n; ++q)
      offset[q] = static_cast<Index>(4 * q);
    vtkNew<IndexArray> connectivity;
    connectivity_.moveInto(connectivity.GetPointer());
    vtkNew<vtkFloatArray> p;
    p->SetName("p");
    p_.moveInto(p.GetPointer());
    vtkNew<vtkUnsignedCharArray> axis;
    axis->SetName("normal_axis");
    axis_.moveInto(axis.GetPointer());
    points_ = 0;
    vtkNew<vtkPoints> points;
    points->SetData(coords);
    vtkNew<vtkCellArray> polys;
    polys->SetData(offsets, connectivity);
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(polys);
    poly->GetCellData()->AddArray(axis);
    poly->GetCellData()->SetScalars(p);
    return poly;
  }

 private:
  using IndexArray =
      std::conditional_t<std::is_same_v<Index, vtkTypeInt32>, vtkTypeInt32Array, vtkTypeInt64Array>;
  double resolution_;
  GrowingArray<float> coords_;
  GrowingArray<Index> connectivity_;
  GrowingArray<float> p_;
  GrowingArray<unsigned char> axis_;
  Index points_ = 0;
};

/// The face meshes of the selected blocks: one (vertices shared inside a block; direction -1) or,
/// with `by_direction`, the non-empty groups of each direction and opening (four vertices of its
/// own per quad).
template <class Index>
std::vector<VoxelFaceGroup> facesToPolyData(const SelectedBlocks& blocks, double resolution,
                                            const VoxelSelection& selection, bool by_direction,
                                            const BlockValues& values_of, VoxelMeshStats* stats) {
  const bool merge = selection.merge;
  const bool through_solid = merge && selection.merge_through_solid;
  const bool by_opening = by_direction && selection.group_by_opening;
  const std::size_t n_blocks = blocks.keys.size();
  std::vector<FaceMasks> masks(n_blocks);
  std::size_t faces = 0;
  std::size_t faces_of[6] = {};
  std::size_t cells = 0;
  for (std::size_t b = 0; b < n_blocks; ++b) {
    masks[b] = exposedFaces(blocks, b);
    for (int d = 0; d < 6; ++d)
      faces_of[d] += static_cast<std::size_t>(masks[b].count_of[d]);
    faces += static_cast<std::size_t>(masks[b].count);
    cells += static_cast<std::size_t>(blocks.masks[b].count());
  }

  // One writer, or one per direction and opening (index 7 d + opening).
  constexpr int kGroups = kOpenWide + 1;
  std::vector<QuadWriter<Index>> writers;
  for (int g = 0; g < (by_direction ? 6 * kGroups : 1); ++g) {
    const bool wide = g % kGroups == kOpenWide;
    writers.emplace_back(by_direction ? (wide ? faces_of[g / kGroups] : 0) : faces, resolution);
  }
  std::vector<float> cell_values(kBlockCells, 0.0f);
  if (!by_direction) {
    QuadWriter<Index>& writer = writers.front();
    // Vertex ids of the current block's 9^3 vertex lattice, valid where stamp == block + 1.
    std::vector<Index> vertex_id(kBlockVertices);
    std::vector<std::uint32_t> stamp(kBlockVertices, 0);
    for (std::size_t b = 0; b < n_blocks; ++b) {
      if (masks[b].count == 0)
        continue;
      values_of(b, cell_values.data());
      const auto mark = static_cast<std::uint32_t>(b) + 1;
      const BlockKey& key = blocks.keys[b];
      // World position of the block's lowest corner, in doubles (large indices stay exact).
      const std::int64_t lowest[3] = {std::int64_t(key.x) * kBlockEdge,
                                      std::int64_t(key.y) * kBlockEdge,
                                      std::int64_t(key.z) * kBlockEdge};
      const double origin[3] = {static_cast<double>(lowest[0]) * resolution,
                                static_cast<double>(lowest[1]) * resolution,
                                static_cast<double>(lowest[2]) * resolution};
      blockRectangles(blocks, masks[b], b, cell_values.data(), merge, through_solid, false,
                      [&](const FaceRect& rect) {
                        Index ids[4];
                        for (int k = 0; k < 4; ++k) {
                          std::array<std::int64_t, 3> v = QuadWriter<Index>::corner(rect, k);
                          for (std::size_t i = 0; i < 3; ++i)
                            v[i] -= lowest[i];
                          const auto at = static_cast<std::size_t>(
                              v[0] + kVertexEdge * (v[1] + kVertexEdge * v[2]));
                          if (stamp[at] != mark) {
                            stamp[at] = mark;
                            vertex_id[at] = writer.addPoint(origin, v);
                          }
                          ids[k] = vertex_id[at];
                        }
                        writer.addQuad(rect, ids);
                      });
    }
  } else {
    const double origin[3] = {0.0, 0.0, 0.0};
    for (std::size_t b = 0; b < n_blocks; ++b) {
      if (masks[b].count == 0)
        continue;
      values_of(b, cell_values.data());
      blockRectangles(blocks, masks[b], b, cell_values.data(), merge, through_solid, by_opening,
                      [&](const FaceRect& rect) {
                        QuadWriter<Index>& writer =
                            writers[static_cast<std::size_t>(kGroups * rect.d + rect.opening)];
                        Index ids[4];
                        for (int k = 0; k < 4; ++k)
                          ids[k] = writer.addPoint(origin, QuadWriter<Index>::corner(rect, k));
                        writer.addQuad(rect, ids);
                      });
    }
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
