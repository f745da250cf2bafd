// Seeded draws that are the same on every standard library. The engines of <random> are fully
// specified by the standard (std::mt19937_64 and std::seed_seq give the same numbers
// everywhere), but its distributions and std::shuffle are not: libstdc++ and libc++ turn the
// same engine output into different doubles, integers and orders. Every draw of glissade that
// a seed must reproduce (the synthetic operator, the synthetic study, the Stroop words, the
// stress sweep) goes through the functions here instead, whose algorithms are the ones written
// in their comments, so that a seed gives the same run on any standard library. They assume
// what the rest of the simulation assumes: IEEE doubles, one C library's std::log (glibc's is
// the same whichever compiler calls it), and no multiply-add fused in one build and not in the
// other (neither compiler fuses on x86-64 without -march). tests/portable_seeds/
// compiles them with g++/libstdc++ and clang++/libc++ and compares the draws.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace glissade {

// The engine behind every seeded draw: the standard's 64-bit Mersenne Twister.
using RandomEngine = std::mt19937_64;

// A uniform integer in [0, bound) for bound >= 1, by rejection: engine outputs x below
// 2^64 mod bound are dropped, then the draw is x mod bound (one engine output, more only on a
// rejection, which has probability below bound / 2^64).
inline std::uint64_t uniformBelow(RandomEngine& engine, std::uint64_t bound) {
  const std::uint64_t threshold = (0 - bound) % bound;  // 2^64 mod bound
  std::uint64_t x = engine();
  while (x < threshold) x = engine();
  return x % bound;
}

// A uniform integer in [lo, hi] (lo <= hi): lo + uniformBelow(hi - lo + 1).
inline int uniformInt(RandomEngine& engine, int lo, int hi) {
  const auto span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
  return static_cast<int>(static_cast<std::int64_t>(lo) + static_cast<std::int64_t>(uniformBelow(engine, span)));
}

// A uniform double in [0, 1) on the grid of 2^-53: the top 53 bits of one engine output times
// 2^-53 (exact: every value is a double).
inline double uniform01(RandomEngine& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

// A uniform double in [lo, hi]: lo + (hi - lo) * uniform01 (rounding may give hi itself).
inline double uniformReal(RandomEngine& engine, double lo, double hi) {
  return lo + (hi - lo) * uniform01(engine);
}

// A standard normal double by Marsaglia's polar method: u = 2 uniform01 - 1 and
// v = 2 uniform01 - 1 are drawn until 0 < s = u^2 + v^2 < 1, and the draw is
// u * sqrt(-2 log(s) / s). The method makes two independent normals; the second
// (v * sqrt(...)) is dropped, so that a draw depends on the engine alone (no cached state).
inline double standardNormal(RandomEngine& engine) {
  double u, v, s;
  do {
    u = 2.0 * uniform01(engine) - 1.0;
    v = 2.0 * uniform01(engine) - 1.0;
    s = u * u + v * v;
  } while (!(s > 0.0 && s < 1.0));
  return u * std::sqrt(-2.0 * std::log(s) / s);
}

// Shuffles `items` into a uniformly random order by Fisher-Yates from the last position down:
// for i = size-1 down to 1, j = uniformBelow(i + 1) and items i and j are swapped.
template <class T>
void shuffleItems(RandomEngine& engine, std::vector<T>* items) {
  for (std::size_t i = items->size(); i-- > 1;) {
    const auto j = static_cast<std::size_t>(uniformBelow(engine, static_cast<std::uint64_t>(i) + 1));
    std::swap((*items)[i], (*items)[j]);
  }
}

}  // namespace glissade
