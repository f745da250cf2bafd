// The portable draws: the engine is the standard's, each draw is the algorithm its comment
// states (checked against the engine's raw outputs), and the draws have their distributions
// (counts and moments over many seeded draws). tests/portable_seeds/ checks that g++/libstdc++
// and clang++/libc++ give the same draws.
#include "glissade/sim/portable_random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

namespace glissade {
namespace {

TEST(PortableRandom, TheEngineIsTheStandardsMersenneTwister) {
  // [rand.predef]: the 10000th output of a default-constructed std::mt19937_64
  RandomEngine engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ull);
}

TEST(PortableRandom, EachDrawIsItsStatedAlgorithmOverTheEnginesOutputs) {
  RandomEngine engine(11), raw(11);
  for (int k = 0; k < 1000; ++k) {
    // uniform01: the top 53 bits times 2^-53
    const double u = uniform01(engine);
    EXPECT_EQ(u, std::ldexp(static_cast<double>(raw() >> 11), -53));
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    // uniformBelow: outputs below 2^64 mod bound rejected, then the remainder
    for (const std::uint64_t bound : {1ull, 3ull, 1000ull, (1ull << 63) + 1, ~0ull}) {
      const std::uint64_t threshold = (0 - bound) % bound;
      std::uint64_t x = raw();
      while (x < threshold) x = raw();
      EXPECT_EQ(uniformBelow(engine, bound), x % bound) << bound;
    }
    // uniformInt: lo plus a draw below the span
    EXPECT_EQ(uniformInt(engine, -3, 4), -3 + static_cast<int>(raw() % 8));
    // standardNormal: Marsaglia's polar method, the first of the pair
    double a, b, s;
    do {
      a = 2.0 * std::ldexp(static_cast<double>(raw() >> 11), -53) - 1.0;
      b = 2.0 * std::ldexp(static_cast<double>(raw() >> 11), -53) - 1.0;
      s = a * a + b * b;
    } while (!(s > 0.0 && s < 1.0));
    EXPECT_EQ(standardNormal(engine), a * std::sqrt(-2.0 * std::log(s) / s));
  }
}

TEST(PortableRandom, IntegersAreUniformOverTheirWholeRange) {
  RandomEngine engine(3);
  std::map<int, int> counts;
  const int n = 70000;
  for (int k = 0; k < n; ++k) ++counts[uniformInt(engine, -3, 3)];
  ASSERT_EQ(counts.size(), 7u);
  EXPECT_EQ(counts.begin()->first, -3);
  EXPECT_EQ(counts.rbegin()->first, 3);
  for (const auto& [value, count] : counts) EXPECT_NEAR(count, n / 7, 400) << value;  // 4.6 SD
  // the widest range, and a single value
  int negative = 0;
  for (int k = 0; k < 1000; ++k) {
    negative += uniformInt(engine, INT_MIN, INT_MAX) < 0 ? 1 : 0;
    EXPECT_EQ(uniformInt(engine, 5, 5), 5);
  }
  EXPECT_NEAR(negative, 500, 80);
}

TEST(PortableRandom, RealsAreUniformAndNormalsStandard) {
  RandomEngine engine(5);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  int beyond = 0, in_lower_half = 0;
  for (int k = 0; k < n; ++k) {
    const double x = standardNormal(engine);
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    beyond += std::abs(x) > 1.959964 ? 1 : 0;
    const double r = uniformReal(engine, -2.0, 6.0);
    EXPECT_GE(r, -2.0);
    EXPECT_LE(r, 6.0);
    in_lower_half += r < 2.0 ? 1 : 0;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);        // SD of the mean 0.0022
  EXPECT_NEAR(sum2 / n, 1.0, 0.015);      // SD 0.0032
  EXPECT_NEAR(sum4 / n, 3.0, 0.1);        // the fourth moment; SD 0.022
  EXPECT_NEAR(beyond / double(n), 0.05, 0.003);  // two-sided 5 %; SD 0.0005
  EXPECT_NEAR(in_lower_half / double(n), 0.5, 0.006);
}

TEST(PortableRandom, ShufflesGiveEveryOrderEquallyOften) {
  RandomEngine engine(9);
  std::map<std::vector<int>, int> counts;
  const int n = 60000;
  for (int k = 0; k < n; ++k) {
    std::vector<int> items = {0, 1, 2};
    shuffleItems(engine, &items);
    ++counts[items];
  }
  ASSERT_EQ(counts.size(), 6u);
  for (const auto& [order, count] : counts) EXPECT_NEAR(count, n / 6, 450);  // 4.9 SD
  // nothing to shuffle
  std::vector<int> none, one = {4};
  shuffleItems(engine, &none);
  shuffleItems(engine, &one);
  EXPECT_EQ(one, std::vector<int>{4});
}

}  // namespace
}  // namespace glissade
