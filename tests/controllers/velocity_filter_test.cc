// The mode switch and the edge check: NaN or out-of-range commands hold still and are counted.
#include "glissade/controllers/velocity_filter.h"

#include <gtest/gtest.h>

#include <limits>

namespace glissade {
namespace {

TEST(VelocityFilter, ModeNamesRoundTrip) {
  for (FilterMode m : {FilterMode::kOff, FilterMode::kStop, FilterMode::kVsd, FilterMode::kTrTr,
                       FilterMode::kTtRr, FilterMode::kQp}) {
    FilterMode parsed;
    ASSERT_TRUE(parseFilterMode(toString(m), &parsed));
    EXPECT_EQ(parsed, m);
  }
  FilterMode parsed;
  EXPECT_FALSE(parseFilterMode("sliding", &parsed));
}

TEST(VelocityFilter, InvalidCommandsHoldStill) {
  VelocityFilterConfig config;
  config.task_dim = 6;
  VelocityFilter f(config);
  LimitationSet set;
  FilterOutput out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  VectorT bad[4] = {VectorT::Zero(6), VectorT::Zero(6), VectorT::Zero(6), VectorT::Zero(3)};
  bad[0][1] = nan;
  bad[1][4] = inf;
  bad[2][0] = 10.0;  // 10 m/s: out of range
  for (FilterMode m : {FilterMode::kOff, FilterMode::kTrTr, FilterMode::kVsd}) {
    f.setMode(m);
    for (const VectorT& v : bad) {
      EXPECT_EQ(f.update(FilterInput{v, &set}, &out), FilterStatus::kInvalidCommand);
      EXPECT_EQ(out.v_filtered, VectorT::Zero(6));
    }
  }
  EXPECT_EQ(f.invalidCommands(), 12);
  VectorT good = VectorT::Zero(6);
  good[0] = 0.1;
  EXPECT_EQ(f.update(FilterInput{good, &set}, &out), FilterStatus::kFree);
  EXPECT_EQ(out.v_filtered, good);
}

}  // namespace
}  // namespace glissade
