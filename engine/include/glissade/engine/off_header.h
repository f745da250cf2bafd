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

// Reads the vertex and face counts of the OFF file at `path` as assimp 5.2 reads them (its
// prefixes, comments, line ends and 32-bit wrapping, a file without the OFF keyword; found by
// fuzz_mesh: a 24-digit first word after which assimp took a '\r' for a line's end, a 12 GB
// allocation: tests/fuzz/regressions/mesh/off-counts-after-a-comment-ended-by-cr), and checks
// that the file holds their values after them: each vertex's coordinates and one value per
// face. Throws InputError naming the file, the line, the counts and what the file holds; also
// for a header assimp would refuse (no counts, zero counts, binary OFF, UTF-16 text), so that
// the error names the line.
OffCounts checkOffFile(const std::string& path);

}  // namespace glissade
