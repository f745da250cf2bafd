// The counts of an OFF file, checked before the file goes to assimp.
//
// assimp allocates what an OFF header declares before reading a face: a header declaring 5e54
// faces (tests/fuzz/regressions/mesh/off-with-a-huge-face-count) asks for tens of gigabytes.
// The release build then refuses the file through assimp's bad_alloc, but a sanitized build or a
// machine with overcommit aborts or swaps. So the counts are checked against the file first:
// each vertex needs 3 values and each face at least one.
#pragma once

#include <cstdint>
#include <string>

namespace glissade {

struct OffCounts {
  std::int64_t vertices = 0;
  std::int64_t faces = 0;
};

// Reads the vertex and face counts of the OFF file at `path` and checks that the file holds at
// least 3 values per vertex and one per face after them. Throws InputError naming the file, the
// counts and what the file holds. A file whose header this does not recognise (binary OFF, or no
// counts) is left to assimp to accept or refuse: zero counts are returned.
OffCounts checkOffFile(const std::string& path);

}  // namespace glissade
