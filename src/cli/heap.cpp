#include "heap.h"

#include <cstddef>  // and with it, on glibc, __GLIBC__

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#endif

namespace polyblend::cli {

#if defined(__linux__) && defined(__GLIBC__)

// The heap grows by the reservation at its first growth and never gives
// memory back, and blocks up to the largest threshold that glibc allows come
// from it rather than from mappings of their own, so that one madvise
// covers them. The reservation is address space: its pages are touched, and
// count, only when used.
void reserve_heap() {
  constexpr std::size_t reservation = std::size_t(1) << 29, huge_page = std::size_t(1) << 21;
  constexpr int largest_mmap_threshold = 32 << 20;
  if (!mallopt(M_MMAP_THRESHOLD, largest_mmap_threshold) || !mallopt(M_TRIM_THRESHOLD, 1 << 30) ||
      !mallopt(M_TOP_PAD, static_cast<int>(reservation)))
    return;
  const auto low = reinterpret_cast<std::uintptr_t>(sbrk(0));
  // Volatile: a compiler may drop a malloc whose block is only freed.
  void* volatile block = std::malloc(std::size_t(1) << 20);
  std::free(block);
  const auto high = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::uintptr_t start = (low + huge_page - 1) & ~(huge_page - 1), end = high & ~(huge_page - 1);
  if (end > start) madvise(reinterpret_cast<void*>(start), end - start, MADV_HUGEPAGE);
}

#else

void reserve_heap() {}

#endif

}  // namespace polyblend::cli
