// Condition orders: the Williams square is balanced by counting (positions and neighbours),
// independently of its construction; seeded shuffles are reproducible permutations.
#include "study/condition_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace glissade::study {
namespace {

// True if `order` holds each of 0..n-1 once.
bool isPermutation(const std::vector<int>& order, int n) {
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> identity(n);
  for (int i = 0; i < n; ++i) identity[i] = i;
  return sorted == identity;
}

TEST(WilliamsSquare, HasNRowsForEvenAndTwoNForOddCounts) {
  for (int n = 1; n <= 7; ++n) {
    const auto square = williamsSquare(n);
    EXPECT_EQ(square.size(), static_cast<std::size_t>(n % 2 == 0 ? n : 2 * n)) << "n = " << n;
    for (const auto& row : square) EXPECT_TRUE(isPermutation(row, n)) << "n = " << n;
  }
}

TEST(WilliamsSquare, EachConditionOncePerPositionInEachBlockOfNRows) {
  for (int n = 2; n <= 6; ++n) {
    const auto square = williamsSquare(n);
    // a block is n consecutive rows: the whole square for even n, each half for odd n
    for (std::size_t block = 0; block < square.size(); block += n) {
      for (int position = 0; position < n; ++position) {
        std::vector<int> seen(n, 0);
        for (int r = 0; r < n; ++r) ++seen[square[block + r][position]];
        for (int c = 0; c < n; ++c) {
          EXPECT_EQ(seen[c], 1) << "n = " << n << ", block at row " << block << ", position "
                                << position << ", condition " << c;
        }
      }
    }
  }
}

TEST(WilliamsSquare, EachOrderedPairOfNeighboursEquallyOften) {
  for (int n = 2; n <= 6; ++n) {
    const auto square = williamsSquare(n);
    // count (first, second) for every pair of adjacent positions in every row
    std::map<std::pair<int, int>, int> pairs;
    for (const auto& row : square) {
      for (int p = 0; p + 1 < n; ++p) ++pairs[{row[p], row[p + 1]}];
    }
    // n (n - 1) ordered pairs share rows (n - 1) neighbourings: once each (even), twice (odd)
    const int expected = n % 2 == 0 ? 1 : 2;
    EXPECT_EQ(pairs.size(), static_cast<std::size_t>(n * (n - 1))) << "n = " << n;
    for (const auto& [pair, count] : pairs) {
      EXPECT_NE(pair.first, pair.second);
      EXPECT_EQ(count, expected) << "n = " << n << ": " << pair.second << " after "
                                 << pair.first;
    }
  }
}

TEST(WilliamsSquare, RejectsNoConditions) {
  EXPECT_THROW(williamsSquare(0), std::invalid_argument);
}

TEST(LatinSquareOrder, ParticipantGetsRowIModRows) {
  const OrderRule rule{OrderKind::kLatinSquare, 0};
  for (int n = 2; n <= 6; ++n) {
    const auto square = williamsSquare(n);
    const int rows = static_cast<int>(square.size());
    for (int i = 0; i < 3 * rows; ++i) {
      EXPECT_EQ(conditionOrder(rule, n, i), square[i % rows]) << "n = " << n << ", i = " << i;
    }
  }
}

TEST(LatinSquareOrder, BalancedExactlyForWholeBlocksOfRows) {
  for (int n = 2; n <= 6; ++n) {
    StudyPart part;
    part.conditions.resize(n);
    part.order = {OrderKind::kLatinSquare, 0};
    const int rows = n % 2 == 0 ? n : 2 * n;
    for (int k = 1; k <= 3 * rows; ++k) {
      // by counting: every (position, condition) cell the same
      std::map<std::pair<int, int>, int> cells;
      for (int i = 0; i < k; ++i) {
        const auto order = conditionOrder(part, i);
        for (int p = 0; p < n; ++p) ++cells[{p, order[p]}];
      }
      bool counted_balanced = cells.size() == static_cast<std::size_t>(n * n);
      for (const auto& [cell, count] : cells) {
        counted_balanced = counted_balanced && count == cells.begin()->second;
      }
      EXPECT_EQ(firstParticipantsBalanced(part, k), counted_balanced) << "n = " << n << ", k = " << k;
      // whole blocks of n rows are Latin squares, so multiples of n are balanced
      EXPECT_EQ(counted_balanced, k % n == 0) << "n = " << n << ", k = " << k;
    }
  }
}

TEST(PositionsBalanced, RejectsWhatIsNotABalancedSetOfPermutations) {
  EXPECT_TRUE(positionsBalanced({}, 3));
  EXPECT_TRUE(positionsBalanced({{0, 1}, {1, 0}}, 2));
  EXPECT_FALSE(positionsBalanced({{0, 1}, {1, 0}, {0, 1}}, 2));  // 13 of ch1 is the same story
  EXPECT_FALSE(positionsBalanced({{0, 0}, {1, 1}}, 2));           // not permutations
  EXPECT_FALSE(positionsBalanced({{0, 1, 2}}, 2));                // wrong length
  EXPECT_FALSE(positionsBalanced({{0, 2}, {2, 0}}, 2));           // out of range
  EXPECT_FALSE(positionsBalanced({{0, 1}}, 0));
}

TEST(SeededShuffle, GivesPermutationsReproducibleFromTheSeed) {
  for (int n = 1; n <= 8; ++n) {
    for (int i = 0; i < 50; ++i) {
      const auto order = seededShuffle(n, 42, i);
      EXPECT_TRUE(isPermutation(order, n)) << "n = " << n << ", i = " << i;
      EXPECT_EQ(seededShuffle(n, 42, i), order) << "n = " << n << ", i = " << i;
    }
  }
}

TEST(SeededShuffle, PinnedOrdersStayTheSame) {
  // a change here changes the orders of every past random study: the shuffle is documented
  // (condition_order.h) so that it can be rebuilt elsewhere; do not change it
  EXPECT_EQ(seededShuffle(3, 20180925, 0), (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(seededShuffle(5, 1, 12), (std::vector<int>{2, 3, 0, 1, 4}));
}

TEST(SeededShuffle, DiffersAcrossParticipantsAndSeeds) {
  const int n = 4;
  std::set<std::vector<int>> by_participant;
  for (int i = 0; i < 24; ++i) by_participant.insert(seededShuffle(n, 7, i));
  // 24 draws among 24 permutations: far more than a handful of distinct ones
  EXPECT_GE(by_participant.size(), 10u);
  int same_across_seeds = 0;
  for (int i = 0; i < 24; ++i) same_across_seeds += seededShuffle(n, 7, i) == seededShuffle(n, 8, i);
  EXPECT_LT(same_across_seeds, 8);
  // the seed's high half counts too
  int same_high = 0;
  for (int i = 0; i < 24; ++i) {
    same_high += seededShuffle(n, 7, i) == seededShuffle(n, 7 + (std::uint64_t{1} << 32), i);
  }
  EXPECT_LT(same_high, 8);
}

TEST(SeededShuffle, IsCloseToUniformOverManyParticipants) {
  // 6 permutations of 3, 6000 participants: about 1000 each (sd about 29)
  std::map<std::vector<int>, int> counts;
  for (int i = 0; i < 6000; ++i) ++counts[seededShuffle(3, 99, i)];
  EXPECT_EQ(counts.size(), 6u);
  for (const auto& [order, count] : counts) {
    EXPECT_GT(count, 850);
    EXPECT_LT(count, 1150);
  }
}

TEST(RandomOrder, IsTheSeededShuffleOfTheRule) {
  const OrderRule rule{OrderKind::kRandom, 123};
  for (int i = 0; i < 20; ++i) EXPECT_EQ(conditionOrder(rule, 5, i), seededShuffle(5, 123, i));
  EXPECT_THROW(conditionOrder(rule, 5, -1), std::invalid_argument);
  EXPECT_THROW(conditionOrder(rule, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace glissade::study
