#pragma once
/// \file BlockIndex.h
/// Open-addressing hash index from block keys to dense indices (linear probing, power-of-two
/// table, load <= 1/2). Private to the map code.

#include <cstdint>
#include <vector>

#include "pvgrid/map/VoxelKey.h"

namespace pvgrid::detail {

/// Maps BlockKey -> index into a caller-owned dense array.
class BlockIndex {
 public:
  /// Marks an empty slot.
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;

  /// Index of `key`, or kNone.
  std::uint32_t find(const BlockKey& key) const {
    if (slots_.empty())
      return kNone;
    for (std::size_t i = slotOf(key);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.index == kNone)
        return kNone;
      if (s.key == key)
        return s.index;
    }
  }
  /// Index of `key`; when absent, inserts it with `next_index` and sets `inserted`.
  std::uint32_t findOrInsert(const BlockKey& key, std::uint32_t next_index, bool& inserted) {
    if ((size_ + 1) * 2 > slots_.size())
      grow();
    for (std::size_t i = slotOf(key);; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.index == kNone) {
        s.key = key;
        s.index = next_index;
        ++size_;
        inserted = true;
        return next_index;
      }
      if (s.key == key) {
        inserted = false;
        return s.index;
      }
    }
  }
  /// Forgets all keys, keeping the table's capacity.
  void clear() {
    for (Slot& s : slots_)
      s.index = kNone;
    size_ = 0;
  }
  /// Number of keys.
  std::size_t size() const { return size_; }
  /// Bytes of the table.
  std::size_t memoryBytes() const { return slots_.capacity() * sizeof(Slot); }

 private:
  struct Slot {
    BlockKey key;
    std::uint32_t index = kNone;
  };
  std::size_t slotOf(const BlockKey& key) const { return VoxelKeyHash()(key) & mask_; }
  void grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(old.empty() ? 1024 : old.size() * 2, Slot{});
    mask_ = slots_.size() - 1;
    for (const Slot& s : old) {
      if (s.index == kNone)
        continue;
      std::size_t i = slotOf(s.key);
      while (slots_[i].index != kNone)
        i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

}  // namespace pvgrid::detail
