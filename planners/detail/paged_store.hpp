// PagedStore: a sparse array over dense 32-bit ids, for per-search state.
//
// Why: many suspended searches live at once (one per leg), each touching a
// few hundred states of a world of millions. A flat array per search would
// cost W*H entries each; a node-per-key hash map is slow. Here ids are split
// into pages of 2^PageBits consecutive ids; a page is allocated (filled with
// `fill`) the first time one of its ids is touched, and an open-addressing
// table (linear probing, Fibonacci hashing, load <= 1/2) maps page numbers to
// pages. Memory grows with the pages touched, never with the id range.
//
// Speed comes from locality: environments number nearby states with nearby
// ids (the grid numbers cells in 16 x 16 tiles, one tile per page), and the
// last page looked up is cached, so most look-ups skip the table.
//
// Trap: T must be trivially copyable (pages are raw storage filled with
// `fill`); the store is move-only (it owns its pages).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

namespace courier::detail {

template <class T, unsigned PageBits = 8>
class PagedStore {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  static constexpr std::uint32_t kPageSize = std::uint32_t{1} << PageBits;

  explicit PagedStore(T fill) : fill_(fill), slots_(kInitialSlots, Slot{kNoPage, nullptr}) {}

  // The entry for `id`, allocating its page on first touch.
  T& operator[](std::uint32_t id) {
    const std::uint32_t page = id >> PageBits;
    if (page != cached_page_) {
      cached_page_ = page;
      cached_entries_ = entries_of(page);
    }
    return cached_entries_[id & (kPageSize - 1)];
  }

  // The entry for `id`, or nullptr when its page was never touched.
  const T* find(std::uint32_t id) const {
    const std::uint32_t page = id >> PageBits;
    for (std::size_t i = home(page);; i = (i + 1) & mask()) {
      if (slots_[i].page == page) return slots_[i].entries + (id & (kPageSize - 1));
      if (slots_[i].page == kNoPage) return nullptr;
    }
  }

  std::size_t page_count() const { return page_count_; }
  // Heap bytes held (capacity, not use: what a suspended search costs).
  std::size_t memory_bytes() const {
    return allocated_pages_ * kPageSize * sizeof(T) + slots_.capacity() * sizeof(Slot) +
           chunks_.capacity() * sizeof(chunks_[0]);
  }

 private:
  struct Slot {
    std::uint32_t page;  // page number, kNoPage when the slot is free
    T* entries;          // the page's kPageSize entries
  };
  static constexpr std::uint32_t kNoPage = 0xffffffffu;  // ids are 32-bit, so no page has it
  static constexpr std::size_t kInitialSlots = 16;
  // Pages are carved from chunks that never move (so no copying as the
  // search grows): 2, 4, ... pages, at most kMaxChunkPages.
  static constexpr std::size_t kMaxChunkPages = 64;

  std::size_t mask() const { return slots_.size() - 1; }
  std::size_t home(std::uint32_t page) const {
    // Fibonacci hashing: the top log2(slots) bits of page * 2^32 / phi.
    const std::uint32_t h = page * 0x9e3779b9u;
    return (std::size_t{h} << 32 >> shift_) & mask();
  }

  T* entries_of(std::uint32_t page) {
    std::size_t i = home(page);
    for (; slots_[i].page != kNoPage; i = (i + 1) & mask()) {
      if (slots_[i].page == page) return slots_[i].entries;
    }
    T* entries = new_page();
    slots_[i] = Slot{page, entries};
    if (2 * ++page_count_ > slots_.size()) grow();
    return entries;
  }

  T* new_page() {
    if (chunk_used_ == chunk_pages_) {
      chunk_pages_ = chunk_pages_ == 0 ? 2 : std::min(2 * chunk_pages_, kMaxChunkPages);
      chunks_.push_back(std::make_unique_for_overwrite<T[]>(chunk_pages_ * kPageSize));
      allocated_pages_ += chunk_pages_;
      chunk_used_ = 0;
    }
    T* entries = chunks_.back().get() + chunk_used_++ * kPageSize;
    std::uninitialized_fill_n(entries, kPageSize, fill_);
    return entries;
  }

  void grow() {
    std::vector<Slot> old(slots_.size() * 2, Slot{kNoPage, nullptr});
    old.swap(slots_);
    --shift_;
    for (const Slot& s : old) {
      if (s.page == kNoPage) continue;
      std::size_t i = home(s.page);
      while (slots_[i].page != kNoPage) i = (i + 1) & mask();
      slots_[i] = s;
    }
  }

  T fill_;
  std::vector<Slot> slots_;
  std::vector<std::unique_ptr<T[]>> chunks_;
  std::size_t chunk_pages_ = 0;  // pages in chunks_.back()
  std::size_t chunk_used_ = 0;   // of which handed out
  std::size_t allocated_pages_ = 0;
  // home() keeps the top log2(slots) bits of the 32-bit hash, read from a
  // 64-bit word: shift_ = 64 - log2(slots).
  unsigned shift_ = 64 - 4;
  std::size_t page_count_ = 0;
  std::uint32_t cached_page_ = kNoPage;
  T* cached_entries_ = nullptr;
};

}  // namespace courier::detail
