// Counts the C++ heap allocations of a test program, for tests that a hot path allocates
// nothing: it replaces the global operator new and delete, so include it in exactly one source
// file of a test executable. (malloc itself, as SQLite and Eigen's own allocator call it, is
// not counted.)
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

// GCC flags new/delete pairs that it sees inlined down to malloc/free; they do match here.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace glissade::testing {

inline std::atomic<long> allocation_count{0};

// The operator new calls of the program so far (from every thread).
inline long allocations() { return allocation_count.load(std::memory_order_relaxed); }

}  // namespace glissade::testing

void* operator new(std::size_t size) {
  glissade::testing::allocation_count.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
