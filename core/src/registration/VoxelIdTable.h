#pragma once
// Private to core/src/registration: a hash table from voxel keys to dense ids (0, 1, 2, ... in
// insertion order) by open addressing with linear probing. Several times faster than
// std::unordered_map for the matcher's clouds (no node per entry, one probe sequence in two flat
// arrays). Keys are exact; the table doubles when half full.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "pvgrid/map/VoxelKey.h"

namespace pvgrid::detail {

/// The voxel of `p` among voxels of 1 / inv_leaf metres (floor of each coordinate / leaf).
inline VoxelKey leafVoxelOf(const Eigen::Vector3f& p, double inv_leaf) {
  return {static_cast<std::int32_t>(std::floor(p.x() * inv_leaf)),
          static_cast<std::int32_t>(std::floor(p.y() * inv_leaf)),
          static_cast<std::int32_t>(std::floor(p.z() * inv_leaf))};
}

class VoxelIdTable {
 public:
  /// Room for `n` keys without growing.
  void reserve(std::size_t n) {
    std::size_t capacity = 64;
    while (capacity < 2 * n)
      capacity *= 2;
    if (capacity > keys_.size())
      rehash(capacity);
  }
  /// The id of `key`; when absent, inserts it with id size() and returns {id, true}.
  std::pair<std::uint32_t, bool> findOrInsert(const VoxelKey& key) {
    if (2 * (size_ + 1) > keys_.size())
      rehash(keys_.empty() ? 64 : 2 * keys_.size());
    std::size_t h = slotOf(key);
    while (ids_[h] != kEmpty) {
      if (keys_[h] == key)
        return {ids_[h], false};
      h = (h + 1) & mask_;
    }
    keys_[h] = key;
    ids_[h] = static_cast<std::uint32_t>(size_);
    return {static_cast<std::uint32_t>(size_++), true};
  }
  /// Number of keys.
  std::size_t size() const { return size_; }
  /// Removes all keys (keeps the memory).
  void clear() {
    std::fill(ids_.begin(), ids_.end(), kEmpty);
    size_ = 0;
  }

 private:
  static constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max();
  std::size_t slotOf(const VoxelKey& key) const { return VoxelKeyHash()(key) & mask_; }
  void rehash(std::size_t capacity) {
    std::vector<VoxelKey> keys(capacity);
    std::vector<std::uint32_t> ids(capacity, kEmpty);
    mask_ = capacity - 1;
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      if (ids_[i] == kEmpty)
        continue;
      std::size_t h = slotOf(keys_[i]);
      while (ids[h] != kEmpty)
        h = (h + 1) & mask_;
      keys[h] = keys_[i];
      ids[h] = ids_[i];
    }
    keys_.swap(keys);
    ids_.swap(ids);
  }

  std::vector<VoxelKey> keys_;
  std::vector<std::uint32_t> ids_;
  std::size_t size_ = 0;
  std::size_t mask_ = 0;
};

}  // namespace pvgrid::detail
