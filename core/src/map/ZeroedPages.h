#pragma once
/// \file ZeroedPages.h
/// A large zero-filled scratch buffer whose pages the system maps only when first written, in
/// huge pages where it can (Linux: an anonymous mapping advised MADV_HUGEPAGE). A page fault
/// costs microseconds in a virtual machine, so an 8 MiB bitmap faulted page by page took tens of
/// milliseconds of the first sweep; in 2 MiB pages it takes four faults. Private to the map code.

#include <cstddef>
#include <cstdint>

namespace pvgrid::detail {

/// `words` zeroed 64-bit words; move-only.
class ZeroedPages {
 public:
  explicit ZeroedPages(std::size_t words);
  ~ZeroedPages();
  ZeroedPages(ZeroedPages&& other) noexcept;
  ZeroedPages& operator=(ZeroedPages&& other) noexcept;
  ZeroedPages(const ZeroedPages&) = delete;
  ZeroedPages& operator=(const ZeroedPages&) = delete;

  /// The words.
  std::uint64_t* data() const { return words_; }
  /// The number of words.
  std::size_t size() const { return size_; }

  /// A buffer of `words` zeroed words: one given back earlier when there is one (its pages are
  /// mapped already), else a new one.
  static ZeroedPages take(std::size_t words);
  /// Keeps `pages`, whose words must all be zero again, for a later take() (a few are kept;
  /// the others are released). Grids built one after another (a benchmark's runs, the
  /// workbench's rebuilds) thus fault their scratch pages in once.
  static void giveBack(ZeroedPages&& pages);

 private:
  void release();
  /// The mapping (or allocation) and its size in bytes; words_ lies inside it.
  void* mapping_ = nullptr;
  std::size_t mapped_bytes_ = 0;
  std::uint64_t* words_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace pvgrid::detail
