// Counts the heap allocations of a test program, for tests that a hot path allocates nothing.
// allocation_counter.cc, linked into every test executable, replaces the global operator new and
// delete and, with glibc and no sanitizer, malloc, calloc, realloc, aligned_alloc and memalign
// (passed on to glibc's own allocator, which free then takes back), so Eigen's, SQLite's and any
// C library's allocations are counted too. (A sanitizer replaces malloc itself; there only
// operator new is counted, and mallocs() stays 0.)
#pragma once

namespace glissade::testing {

// The operator new calls of the program so far (from every thread).
long allocations();

// The malloc, calloc, realloc, aligned_alloc and memalign calls so far, operator new's own
// included (0 where they are not counted: see countsMalloc).
long mallocs();

// Whether mallocs() counts: glibc without a sanitizer.
bool countsMalloc();

// A window in which heap allocations are counted: news() is the operator new calls and the
// mallocs (where counted) since the window opened, from every thread.
class AllocationWindow {
 public:
  AllocationWindow() : new_before_(allocations()), malloc_before_(mallocs()) {}
  long news() const { return allocations() - new_before_ + mallocs() - malloc_before_; }

 private:
  long new_before_;
  long malloc_before_;
};

}  // namespace glissade::testing
