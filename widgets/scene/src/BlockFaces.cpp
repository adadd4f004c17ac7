#include "BlockFaces.h"

#include <algorithm>
#include <array>
#include <optional>
#include <tuple>
#include <utility>

namespace pvgrid {
namespace {

/// Bits of a layer word (64 cells, bit x + 8 y) with x == 0, and with x == 7.
constexpr std::uint64_t kColumnX0 = 0x0101010101010101ull;
constexpr std::uint64_t kColumnX7 = 0x8080808080808080ull;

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

/// The bits of the rectangle [a0, a0 + width) x [c0, c0 + height) of an 8 x 8 mask (bit a + 8 c).
std::uint64_t rectangleBits(int a0, int width, int c0, int height) {
  const std::uint64_t run = ((std::uint64_t(1) << width) - 1) << a0;
  std::uint64_t bits = 0;
  for (int j = 0; j < height; ++j)
    bits |= run << (8 * (c0 + j));
  return bits;
}

/// The greedy rectangle from the lowest face of `todo` (bit a + 8 c): the widest run along a of
/// positions that are faces of equal value (`same`) or covered, then as many rows as match,
/// trimmed to its last columns and rows that hold faces. Returns width and height.
template <class Same>
std::pair<int, int> greedyRectangle(std::uint64_t todo, std::uint64_t cover, int a, int c,
                                    const Same& same) {
  // Covered positions (inside the solid) may be spanned, never end the rectangle.
  const auto usable = [&](int aa, int cc) {
    const int bit = aa + 8 * cc;
    return ((cover >> bit) & 1u) || (((todo >> bit) & 1u) && same(aa, cc));
  };
  int w = 1;
  while (a + w < kBlockEdge && usable(a + w, c))
    ++w;
  int h = 1;
  while (c + h < kBlockEdge) {
    bool row = true;
    for (int i = 0; i < w && row; ++i)
      row = usable(a + i, c + h);
    if (!row)
      break;
    ++h;
  }
  while (w > 1 && (todo & rectangleBits(a + w - 1, 1, c, h)) == 0)
    --w;
  while (h > 1 && (todo & rectangleBits(a, w, c + h - 1, 1)) == 0)
    --h;
  return {w, h};
}

}  // namespace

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
      f.count_of[d] += __builtin_popcountll(f.faces[d][z]);
    }
  }
  return f;
}

void blockRectangles(const SelectedBlocks& blocks, const FaceMasks& masks, std::size_t b,
                     const float* cell_values, const RectangleOptions& options,
                     const std::function<void(const FaceRect&)>& sink) {
  const BlockKey& key = blocks.keys[b];
  const std::int32_t origin[3] = {key.x * kBlockEdge, key.y * kBlockEdge, key.z * kBlockEdge};
  std::optional<PaddedCells> padded;
  if (options.by_opening)
    padded.emplace(blocks, key);
  for (int d = 0; d < 6; ++d) {
    const int normal = d / 2;
    const int axis_a = axisA(d);
    const int axis_c = axisC(d);
    // Local cell coordinates of position (a, c) of a slice along the normal.
    const auto cellAt = [&](int slice, int a, int c) {
      std::array<int, 3> cell{};
      cell[static_cast<std::size_t>(normal)] = slice;
      cell[static_cast<std::size_t>(axis_a)] = a;
      cell[static_cast<std::size_t>(axis_c)] = c;
      return cell;
    };
    const auto valueAt = [&](int slice, int a, int c) {
      const std::array<int, 3> cell = cellAt(slice, a, c);
      return cell_values[static_cast<std::size_t>(cell[0] + 8 * cell[1] + 64 * cell[2])];
    };
    // The faces of this direction as one 8 x 8 mask per slice along the normal, bit a + 8 c.
    std::uint64_t todo_of[kBlockEdge];
    std::uint64_t cover_of[kBlockEdge] = {};
    toSliceMasks(masks.faces[d], normal, todo_of);
    if (options.merge && options.through_solid)
      toSliceMasks(masks.covered[d], normal, cover_of);
    for (int slice = 0; slice < kBlockEdge; ++slice) {
      // The faces of the slice by opening (all kOpenWide unless by_opening).
      std::uint64_t todo_by[kOpenWide + 1] = {};
      if (!padded) {
        todo_by[kOpenWide] = todo_of[slice];
      } else {
        for (std::uint64_t bits = todo_of[slice]; bits != 0; bits &= bits - 1) {
          const int bit = __builtin_ctzll(bits);
          const std::array<int, 3> cell = cellAt(slice, bit & 7, bit >> 3);
          todo_by[openingOf(*padded, cell[0], cell[1], cell[2], d)] |= std::uint64_t(1) << bit;
        }
      }
      for (int opening = 0; opening <= kOpenWide; ++opening) {
        for (std::uint64_t todo = todo_by[opening]; todo != 0;) {
          const int first = __builtin_ctzll(todo);
          const int a = first & 7;
          const int c = first >> 3;
          FaceRect rect;
          rect.value = valueAt(slice, a, c);
          if (options.merge) {
            std::tie(rect.w, rect.h) = greedyRectangle(
                todo, cover_of[slice], a, c,
                [&](int aa, int cc) { return valueAt(slice, aa, cc) == rect.value; });
          }
          todo &= ~rectangleBits(a, rect.w, c, rect.h);
          rect.d = static_cast<std::uint8_t>(d);
          rect.opening = static_cast<std::uint8_t>(opening);
          rect.plane = origin[normal] + slice;
          rect.a = origin[axis_a] + a;
          rect.c = origin[axis_c] + c;
          sink(rect);
        }
      }
    }
  }
}

}  // namespace pvgrid
