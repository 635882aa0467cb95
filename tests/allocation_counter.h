// Counts heap allocations, to check that a frame allocates nothing. It
// replaces the global operator new: include it in one source file of a test
// program. Not under AddressSanitizer, which owns the allocator (GCC says so
// with __SANITIZE_ADDRESS__, clang with __has_feature); tests that read the
// count check POLYBLEND_TEST_COUNTS_ALLOCATIONS.
#ifndef POLYBLEND_TESTS_ALLOCATION_COUNTER_H
#define POLYBLEND_TESTS_ALLOCATION_COUNTER_H

#if defined(__SANITIZE_ADDRESS__)
#define POLYBLEND_TEST_COUNTS_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define POLYBLEND_TEST_COUNTS_ALLOCATIONS 0
#endif
#endif
#ifndef POLYBLEND_TEST_COUNTS_ALLOCATIONS
#define POLYBLEND_TEST_COUNTS_ALLOCATIONS 1
#endif

#if POLYBLEND_TEST_COUNTS_ALLOCATIONS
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
