// An allocator for large arrays that are filled once and then read many times (the kd-tree's
// build scratch, nodes and references, the ray caster's leaf records): blocks of 2 MiB or more
// start on a 2 MiB boundary and are marked for transparent huge pages (Linux: madvise
// MADV_HUGEPAGE, a hint the kernel may ignore), so that filling fresh memory costs one page
// fault per 2 MiB instead of one per 4 KiB. On the virtual machines this runs on a fault costs
// about 10 us: 2.7 ms per fresh MiB, which was a third of building a kd-tree over a million
// triangles. Smaller blocks come from operator new.
#pragma once

#include <cstddef>
#include <vector>

namespace cgw {

inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

void* allocate_huge_pages(std::size_t bytes);  // throws std::bad_alloc
void free_huge_pages(void* block, std::size_t bytes);

template <typename T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_huge_pages(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { free_huge_pages(p, n * sizeof(T)); }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

template <typename T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace cgw
