#include "pvgrid/scene/vtk/LayerCache.h"

#include <algorithm>
#include <list>

#include "pvgrid/scene/vtk/MapActors.h"

namespace pvgrid {
namespace {

bool sameRgb(const Rgb& a, const Rgb& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}

/// True when both layers draw the same picture: the same grid object and every option equal.
bool sameLayer(const VoxelLayer& a, const VoxelLayer& b) {
  return a.grid == b.grid && a.range == b.range && a.color_map == b.color_map &&
         a.max_z == b.max_z && a.opacity == b.opacity && a.show_free == b.show_free &&
         a.show_unknown == b.show_unknown && a.context_opacity == b.context_opacity &&
         a.flat == b.flat && sameRgb(a.flat_color, b.flat_color) &&
         a.level_of_detail == b.level_of_detail && a.lod_min_quads == b.lod_min_quads;
}

bool sameLayer(const CloudLayer& a, const CloudLayer& b) {
  return a.cloud == b.cloud && a.color_by == b.color_by && a.color_map == b.color_map &&
         a.point_size == b.point_size && a.name == b.name && a.max_z == b.max_z &&
         a.color_range == b.color_range;
}

struct VoxelEntry {
  VoxelLayer layer;
  LayerProps props;
  VoxelMeshStats stats;
};

struct CloudEntry {
  CloudLayer layer;
  CloudActor actor;
};

}  // namespace

/// Most recently used first.
struct LayerCache::Entries {
  std::list<VoxelEntry> voxels;
  std::list<CloudEntry> clouds;
};

std::size_t voxelLayerBytes(const VoxelMeshStats& stats) {
  return stats.points * (12 + 3 + 16) + stats.quads * (16 + 4 + 8 + 24);
}

LayerCache::LayerCache(std::size_t capacity, std::size_t max_voxel_bytes)
    : entries_(std::make_unique<Entries>()),
      capacity_(capacity),
      max_voxel_bytes_(max_voxel_bytes) {}

std::size_t LayerCache::voxelBytes() const {
  std::size_t bytes = 0;
  for (const VoxelEntry& entry : entries_->voxels)
    bytes += voxelLayerBytes(entry.stats);
  return bytes;
}

LayerCache::~LayerCache() = default;

std::size_t LayerCache::size() const {
  return entries_->voxels.size() + entries_->clouds.size();
}

void LayerCache::clear() {
  entries_->voxels.clear();
  entries_->clouds.clear();
}

LayerProps LayerCache::voxels(const VoxelLayer& layer, VoxelMeshStats* stats) {
  auto& list = entries_->voxels;
  for (auto it = list.begin(); it != list.end(); ++it) {
    if (sameLayer(it->layer, layer)) {
      list.splice(list.begin(), list, it);
      ++hits_;
      if (stats)
        *stats = list.front().stats;
      return list.front().props;
    }
  }
  ++misses_;
  VoxelEntry entry{layer, {}, {}};
  entry.props = buildVoxelActors(layer, &entry.stats);
  if (stats)
    *stats = entry.stats;
  list.push_front(std::move(entry));
  const LayerProps built = list.front().props;
  while (list.size() > std::max<std::size_t>(1, capacity_))
    list.pop_back();
  while (list.size() > 1 && voxelBytes() > max_voxel_bytes_)
    list.pop_back();
  return built;
}

CloudActor LayerCache::cloud(const CloudLayer& layer) {
  auto& list = entries_->clouds;
  for (auto it = list.begin(); it != list.end(); ++it) {
    if (sameLayer(it->layer, layer)) {
      list.splice(list.begin(), list, it);
      ++hits_;
      return list.front().actor;
    }
  }
  ++misses_;
  list.push_front({layer, buildCloudActor(layer)});
  const CloudActor built = list.front().actor;
  while (list.size() > std::max<std::size_t>(1, capacity_))
    list.pop_back();
  return built;
}

}  // namespace pvgrid
