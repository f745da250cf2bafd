// The order in which a participant meets the conditions of a study part: a seeded shuffle, or a
// row of the balanced Latin square of Williams (1949). An order is a list of condition indices
// (into StudyPart::conditions), first condition first.
#pragma once

#include <cstdint>
#include <vector>

#include "study/protocol.h"

namespace glissade::study {

// The balanced Latin square of Williams for n >= 1 conditions, one order per row. For even n
// it has n rows: row 0 is 0, 1, n-1, 2, n-2, 3, ... and row r adds r (mod n) to each entry.
// For odd n no n-row square is balanced, so the n rows are followed by the same rows reversed
// (2n rows). Over all its rows each condition appears equally often at each position, and each
// ordered pair of neighbours (a right after b) equally often: once for even n, twice for odd n.
std::vector<std::vector<int>> williamsSquare(int n);

// A uniformly random permutation of 0..n-1, reproducible from (seed, participant) on any
// platform: a std::mt19937_64 (fully specified by the standard, unlike the distributions and
// std::shuffle) is seeded with std::seed_seq{low 32 bits of seed, high 32 bits of seed,
// participant}; then the identity is shuffled by shuffleItems (glissade/sim/portable_random.h):
// for i = n-1 down to 1, j is drawn uniformly in [0, i] (an engine output x is rejected while
// x < 2^64 mod (i+1), then j = x mod (i+1)) and entries i and j are swapped.
std::vector<int> seededShuffle(int n, std::uint64_t seed, int participant);

// The order for participant number `participant` (0-based) among n conditions under `rule`:
// seededShuffle(n, rule.seed, participant), or row (participant mod rows) of williamsSquare(n).
// Throws std::invalid_argument for n < 1 or participant < 0.
std::vector<int> conditionOrder(const OrderRule& rule, int n, int participant);

// The order of the conditions of `part` for participant number `participant` (0-based).
std::vector<int> conditionOrder(const StudyPart& part, int participant);

// True if every order is a permutation of 0..n-1 and each condition appears equally often at
// each position across `orders` (true for no orders).
bool positionsBalanced(const std::vector<std::vector<int>>& orders, int n);

// True if the orders of participants 0..participant_count-1 in `part` are position-balanced:
// a latin_square part is for a multiple of its square's rows; a random part seldom is.
bool firstParticipantsBalanced(const StudyPart& part, int participant_count);

}  // namespace glissade::study
