#include "common/huge_pages.h"

#include <cstdlib>
#include <new>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace cgw {

void* allocate_huge_pages(std::size_t bytes) {
  if (bytes < kHugePageBytes) return ::operator new(bytes);
  const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
  void* block = std::aligned_alloc(kHugePageBytes, rounded);
  if (block == nullptr) throw std::bad_alloc();
#ifdef __linux__
  madvise(block, rounded, MADV_HUGEPAGE);  // a hint: without transparent huge pages, no effect
#endif
  return block;
}

void free_huge_pages(void* block, std::size_t bytes) {
  if (bytes < kHugePageBytes) {
    ::operator delete(block);
  } else {
    std::free(block);
  }
}

}  // namespace cgw
