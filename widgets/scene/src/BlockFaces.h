#pragma once
/// \file BlockFaces.h
/// The exposed faces of the selected cells of one 8^3 block, as bit masks and as rectangles
/// (private to pvgrid_scene; VoxelMesh.cpp turns them into meshes).

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid {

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

/// The exposed-face masks of one block, faces[direction][z layer] (directions -x, +x, -y, +y,
/// -z, +z; bit x + 8 y of a layer). covered[direction][z layer] marks the face positions whose
/// cell in front (across the face) is selected: a face drawn there lies between two selected
/// cells, or on the front cell's exposed face looking into it, and an opaque view that culls
/// back faces never shows it.
struct FaceMasks {
  std::uint64_t faces[6][kBlockEdge];
  std::uint64_t covered[6][kBlockEdge];
  /// Exposed faces per direction.
  int count_of[6] = {};
  /// Exposed faces in all.
  int count() const {
    return count_of[0] + count_of[1] + count_of[2] + count_of[3] + count_of[4] + count_of[5];
  }
};

/// The face masks of selected block b (its neighbours looked up in `blocks`).
FaceMasks exposedFaces(const SelectedBlocks& blocks, std::size_t b);

/// FaceRect::opening of faces whose empty front cell is open on more than one side.
constexpr std::uint8_t kOpenWide = 6;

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

/// How blockRectangles cuts a block's faces into rectangles.
struct RectangleOptions {
  /// Greedy rectangles of equal value (widest run along a first); off: one per face.
  bool merge = false;
  /// With merge: rectangles may span covered positions (VoxelSelection::merge_through_solid).
  bool through_solid = false;
  /// Faces into pockets get FaceRect::opening and merge only with faces of the same opening
  /// (VoxelSelection::group_by_opening); off: every rectangle is kOpenWide.
  bool by_opening = false;
};

/// The faces of selected block b as rectangles, by direction, by slice along the normal, by
/// opening. `cell_values` holds the block's values by cell offset (x + 8 y + 64 z).
void blockRectangles(const SelectedBlocks& blocks, const FaceMasks& masks, std::size_t b,
                     const float* cell_values, const RectangleOptions& options,
                     const std::function<void(const FaceRect&)>& sink);

}  // namespace pvgrid
