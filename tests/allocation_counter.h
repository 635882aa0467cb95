// Counts heap allocations, to check that a frame allocates nothing. It
// replaces the global operator new: include it in one source file of a test
// program. Not under AddressSanitizer, which brings its own allocator; tests
// that read the count are compiled out there as well.
#ifndef POLYBLEND_TESTS_ALLOCATION_COUNTER_H
#define POLYBLEND_TESTS_ALLOCATION_COUNTER_H

#if !defined(__SANITIZE_ADDRESS__)
#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> allocation_count{0};
}
void* operator new(std::size_t size) {
  ++allocation_count;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// Out of line, so that the compiler does not pair the inlined free() with new.
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

#endif
