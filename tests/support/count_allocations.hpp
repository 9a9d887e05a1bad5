// Replaces the global operator new/delete of the including test binary with versions that count
// every allocation, so a test can assert that a frame allocates nothing. Include it in exactly one
// source file of a test executable of its own (the replacement is program-wide).
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace sinew::test {
inline std::atomic<long> g_allocations{0};

inline void* counted_malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace sinew::test

// Scalar, array and nothrow forms, so that every pair goes through malloc/free (sanitizers check pairs).
// GCC 12 at -O1 and above inlines these into a test body and then warns that free() is called on
// what operator new returned (-Wmismatched-new-delete): a false positive for a replaced operator
// new that allocates with malloc, as these do.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) { return sinew::test::counted_malloc(size); }
void* operator new[](std::size_t size) { return sinew::test::counted_malloc(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  sinew::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
