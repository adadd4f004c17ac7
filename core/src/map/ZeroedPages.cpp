/// \file ZeroedPages.cpp
/// ZeroedPages: an anonymous mapping aligned to 2 MiB inside a slightly larger one on Linux,
/// calloc elsewhere.

#include "ZeroedPages.h"

#include <cstdlib>
#include <mutex>
#include <new>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace pvgrid::detail {
namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
/// Buffers kept by giveBack (one per worker thread of two grids integrating at once).
constexpr std::size_t kPooled = 8;

// Created on first use and never destroyed, so that a grid destroyed during static
// destruction (one held in a global) can still give its buffers back.
std::mutex& poolMutex() {
  static std::mutex* m = new std::mutex;
  return *m;
}

std::vector<ZeroedPages>& pool() {
  static std::vector<ZeroedPages>* p = new std::vector<ZeroedPages>;
  return *p;
}

}  // namespace

ZeroedPages ZeroedPages::take(std::size_t words) {
  {
    const std::lock_guard<std::mutex> lock(poolMutex());
    std::vector<ZeroedPages>& p = pool();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p[i].size() == words) {
        ZeroedPages pages = std::move(p[i]);
        p.erase(p.begin() + static_cast<std::ptrdiff_t>(i));
        return pages;
      }
    }
  }
  return ZeroedPages(words);
}

void ZeroedPages::giveBack(ZeroedPages&& pages) {
  if (pages.data() == nullptr)
    return;
  const std::lock_guard<std::mutex> lock(poolMutex());
  if (pool().size() < kPooled)
    pool().push_back(std::move(pages));
}

ZeroedPages::ZeroedPages(std::size_t words) : size_(words) {
  const std::size_t bytes = words * sizeof(std::uint64_t);
#if defined(__linux__)
  mapped_bytes_ = bytes + kHugePage;
  void* p =
      mmap(nullptr, mapped_bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p != MAP_FAILED) {
    mapping_ = p;
    const std::uintptr_t aligned =
        (reinterpret_cast<std::uintptr_t>(p) + kHugePage - 1) & ~(kHugePage - 1);
    words_ = reinterpret_cast<std::uint64_t*>(aligned);
    madvise(words_, bytes, MADV_HUGEPAGE);  // advice only: small pages work as well
    return;
  }
  mapped_bytes_ = 0;
#endif
  words_ = static_cast<std::uint64_t*>(std::calloc(words, sizeof(std::uint64_t)));
  if (words_ == nullptr)
    throw std::bad_alloc();
  mapping_ = words_;
}

ZeroedPages::~ZeroedPages() {
  release();
}

ZeroedPages::ZeroedPages(ZeroedPages&& other) noexcept
    : mapping_(std::exchange(other.mapping_, nullptr)),
      mapped_bytes_(std::exchange(other.mapped_bytes_, 0)),
      words_(std::exchange(other.words_, nullptr)),
      size_(std::exchange(other.size_, 0)) {}

ZeroedPages& ZeroedPages::operator=(ZeroedPages&& other) noexcept {
  if (this != &other) {
    release();
    mapping_ = std::exchange(other.mapping_, nullptr);
    mapped_bytes_ = std::exchange(other.mapped_bytes_, 0);
    words_ = std::exchange(other.words_, nullptr);
    size_ = std::exchange(other.size_, 0);
  }
  return *this;
}

void ZeroedPages::release() {
  if (mapping_ == nullptr)
    return;
#if defined(__linux__)
  if (mapped_bytes_ != 0) {
    munmap(mapping_, mapped_bytes_);
    mapping_ = nullptr;
    return;
  }
#endif
  std::free(mapping_);
  mapping_ = nullptr;
}

}  // namespace pvgrid::detail
