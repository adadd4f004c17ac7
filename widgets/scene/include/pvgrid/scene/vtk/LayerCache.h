#pragma once
/// \file LayerCache.h
/// Built actors of recently drawn cloud and voxel layers, reused when a layer with the same data
/// (the same shared object) and the same options is drawn again: stepping back and forth through
/// a registration redraws without rebuilding meshes. One cache per renderer (VTK's graphics
/// resources belong to one OpenGL context). The cache holds the layers' data alive until an
/// entry is evicted (least recently used first).

#include <cstddef>
#include <memory>

#include "pvgrid/scene/SceneSpec.h"
#include "pvgrid/scene/vtk/CloudActor.h"
#include "pvgrid/scene/vtk/LayerProps.h"
#include "pvgrid/scene/vtk/VoxelMesh.h"

namespace pvgrid {

/// About how many bytes the built meshes of a voxel layer with these counts hold, VTK's copy for
/// OpenGL included: per point 12 (coordinates) + 3 (colour) + 16 (vertex buffer), per quad
/// 16 (connectivity) + 4 (offset) + 8 (p, direction, colour) + 24 (six triangle indices).
std::size_t voxelLayerBytes(const VoxelMeshStats& stats);

/// A least-recently-used cache of built layers.
class LayerCache {
 public:
  /// A cache of at most `capacity` cloud layers and as many voxel layers (at least one each),
  /// whose voxel layers together hold at most about `max_voxel_bytes` (voxelLayerBytes; the
  /// newest layer is kept whatever its size). The default 3 GiB holds 16 layers of up to about
  /// 1.1 M quads (the 5 cm sample room has 0.07 M), four of the 1 cm sample room (3.7 M quads,
  /// about 650 MB each).
  explicit LayerCache(std::size_t capacity = 16, std::size_t max_voxel_bytes = kDefaultVoxelBytes);
  static constexpr std::size_t kDefaultVoxelBytes = std::size_t(3) << 30;
  ~LayerCache();
  LayerCache(const LayerCache&) = delete;
  LayerCache& operator=(const LayerCache&) = delete;

  /// The actors of `layer` (buildVoxelActors), built now unless an equal layer is cached; its
  /// mesh statistics in `stats` when given.
  LayerProps voxels(const VoxelLayer& layer, VoxelMeshStats* stats = nullptr);
  /// The actor of `layer` (buildCloudActor), built now unless an equal layer is cached.
  CloudActor cloud(const CloudLayer& layer);
  /// Layers found in the cache so far.
  std::size_t hits() const { return hits_; }
  /// Layers built so far.
  std::size_t misses() const { return misses_; }
  /// Layers held now.
  std::size_t size() const;
  /// voxelLayerBytes of the voxel layers held now.
  std::size_t voxelBytes() const;
  /// Drops every entry.
  void clear();

 private:
  struct Entries;
  std::unique_ptr<Entries> entries_;
  std::size_t capacity_;
  std::size_t max_voxel_bytes_;
  std::size_t hits_ = 0;
  std::size_t misses_ = 0;
};

}  // namespace pvgrid
