// Column<T>: the array type of the per-particle, per-bond and per-contact fields that the
// step's loops stream together (structure of arrays).
//
// Why not a plain std::vector: large allocations come from mmap, page-aligned plus the same
// 16-byte header, so every field of a large model starts at the same offset within a 4 KiB
// page. A loop that streams a dozen such fields side by side then maps element k of each to
// the same level-1 cache set, and they evict one another: at 10^6 disks the bond loop ran
// about 20 % slower and a 16-stream copy loop 2x slower than with the fields staggered.
// StaggeredAllocator gives each large allocation its own cache-line offset within the page
// (and 64-byte alignment). Only where data lies in memory changes, never a value.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstring>
#include <limits>
#include <new>
#include <vector>

namespace demdfn {

namespace detail {

inline constexpr std::size_t kCacheLine = 64;
inline constexpr std::size_t kPage = 4096;
// Below this size an allocation is not staggered (it is not streamed for long).
inline constexpr std::size_t kStaggerFrom = 64 * 1024;

// The offset of the next large allocation from its aligned block: whole cache lines, from 1
// to 63, in a sequence that visits every one before repeating (23 is coprime to 63).
inline std::size_t next_stagger() {
  static std::atomic<std::size_t> count{0};
  const std::size_t k = count.fetch_add(1, std::memory_order_relaxed);
  return kCacheLine * (1 + (k * 23) % (kPage / kCacheLine - 1));
}

}  // namespace detail

template <class T>
struct StaggeredAllocator {
  using value_type = T;
  using is_always_equal = std::true_type;

  StaggeredAllocator() = default;
  template <class U>
  StaggeredAllocator(const StaggeredAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > (std::numeric_limits<std::size_t>::max() - detail::kPage) / sizeof(T))
      throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    // The block's own address is kept in the cache line before the data.
    const std::size_t offset =
        bytes >= detail::kStaggerFrom ? detail::next_stagger() : detail::kCacheLine;
    void* block = ::operator new (bytes + offset, std::align_val_t{detail::kCacheLine});
    char* data = static_cast<char*>(block) + offset;
    std::memcpy(data - sizeof(void*), &block, sizeof(void*));
    return reinterpret_cast<T*>(data);
  }

  void deallocate(T* p, std::size_t) noexcept {
    void* block = nullptr;
    std::memcpy(&block, reinterpret_cast<char*>(p) - sizeof(void*), sizeof(void*));
    ::operator delete (block, std::align_val_t{detail::kCacheLine});
  }

  template <class U>
  bool operator==(const StaggeredAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using Column = std::vector<T, StaggeredAllocator<T>>;

}  // namespace demdfn
