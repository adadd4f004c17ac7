#pragma once
/// \file CellArrayPool.h
/// Storage of the blocks' cell arrays: chunks of 16 to 512 floats (multiples of 64 bytes) cut
/// from slabs, recycled through one free list per size, so growing a block costs no malloc.
/// The grid keeps one pool per worker thread (a block is grown by one thread at a time); a chunk
/// may be returned to any pool, and all memory is released when the pools are. Private to the
/// map code.

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <vector>

#include "pvgrid/map/VoxelKey.h"

namespace pvgrid::detail {

/// One thread's pool of cell arrays.
class CellArrayPool {
 public:
  /// Floats per size step (64 bytes, one cache line).
  static constexpr int kGranule = 16;
  /// Number of sizes (16, 32, ... 512 floats).
  static constexpr int kSizes = kBlockCells / kGranule;

  /// A chunk of `granules` * kGranule floats (1 <= granules <= kSizes), 64-byte aligned.
  float* allocate(int granules) {
    float*& head = free_[granules - 1];
    if (head != nullptr) {
      float* chunk = head;
      std::memcpy(&head, chunk, sizeof(float*));
      return chunk;
    }
    const std::size_t floats = std::size_t(granules) * kGranule;
    if (left_ < floats)
      newSlab();
    float* chunk = next_;
    next_ += floats;
    left_ -= floats;
    return chunk;
  }
  /// Returns a chunk of `granules` granules from allocate (of any pool of the same grid).
  void release(float* chunk, int granules) {
    float*& head = free_[granules - 1];
    std::memcpy(chunk, &head, sizeof(float*));
    head = chunk;
  }
  /// Bytes of all slabs (chunks in use, chunks on the free lists, the unused slab tail).
  std::size_t memoryBytes() const { return bytes_; }

 private:
  struct FreeSlab {
    void operator()(float* p) const { std::free(p); }
  };
  void newSlab() {
    // The old slab's tail becomes free chunks; slabs grow from 4 KiB to 256 KiB so a small grid
    // stays small.
    while (left_ >= std::size_t(kGranule)) {
      const int granules = static_cast<int>(std::min<std::size_t>(left_ / kGranule, kSizes));
      release(next_, granules);
      next_ += std::size_t(granules) * kGranule;
      left_ -= std::size_t(granules) * kGranule;
    }
    const std::size_t bytes = slab_bytes_;
    float* slab = static_cast<float*>(std::aligned_alloc(64, bytes));
    if (slab == nullptr)
      throw std::bad_alloc();
    slabs_.emplace_back(slab);
    bytes_ += bytes;
    next_ = slab;
    left_ = bytes / sizeof(float);
    if (slab_bytes_ < kMaxSlabBytes)
      slab_bytes_ *= 2;
  }

  static constexpr std::size_t kMaxSlabBytes = 256 * 1024;
  float* free_[kSizes] = {};
  float* next_ = nullptr;
  std::size_t left_ = 0;
  std::size_t bytes_ = 0;
  std::size_t slab_bytes_ = 4096;
  std::vector<std::unique_ptr<float, FreeSlab>> slabs_;
};

/// The pools of one grid, one per worker thread.
struct CellArrayPools {
  /// Pool t serves worker thread t; grown (never shrunk) before a parallel phase.
  std::vector<std::unique_ptr<CellArrayPool>> pools;
  /// Pool t, created when missing (call before starting the threads).
  CellArrayPool& pool(std::size_t t) {
    while (pools.size() <= t)
      pools.push_back(std::make_unique<CellArrayPool>());
    return *pools[t];
  }
  /// Bytes of all pools.
  std::size_t memoryBytes() const {
    std::size_t bytes = 0;
    for (const auto& p : pools)
      bytes += p->memoryBytes();
    return bytes;
  }
};

}  // namespace pvgrid::detail
