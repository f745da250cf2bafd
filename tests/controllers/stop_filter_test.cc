// Stop-when-colliding: any component into an active limitation stops; moving away passes.
#include "glissade/controllers/stop_filter.h"

#include <gtest/gtest.h>

namespace glissade {
namespace {

TEST(StopFilter, StopsOnAnyComponentIntoALimitation) {
  LimitationSet set;
  Limitation l;
  l.normal = VectorT::Unit(3, 2);  // floor
  set.add(l);
  StopFilter f;
  FilterOutput out;
  VectorT v(3);
  v << 1.0, 0.0, -0.001;
  f.update(FilterInput{v, &set}, &out);
  EXPECT_EQ(out.status, FilterStatus::kBlocked);
  EXPECT_EQ(out.v_filtered.norm(), 0.0);
  EXPECT_EQ(out.active_count, 1);
}

TEST(StopFilter, MovingAwayOrAlongPasses) {
  LimitationSet set;
  Limitation l;
  l.normal = VectorT::Unit(3, 2);
  set.add(l);
  StopFilter f;
  FilterOutput out;
  VectorT v(3);
  v << 1.0, 0.5, 0.2;
  f.update(FilterInput{v, &set}, &out);
  EXPECT_EQ(out.status, FilterStatus::kFree);
  EXPECT_EQ(out.v_filtered, v);
  v << 1.0, 0.5, 0.0;
  f.update(FilterInput{v, &set}, &out);
  EXPECT_EQ(out.v_filtered, v);
}

}  // namespace
}  // namespace glissade
