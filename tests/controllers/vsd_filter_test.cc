// The virtual spring-damper: repulsion grows with depth, decays without it, and matches the
// closed-form response of a damped first-order system.
#include "glissade/controllers/vsd_filter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace glissade {
namespace {

LimitationSet floorAt(double distance, double activation) {
  LimitationSet set;
  Limitation l;
  l.normal = VectorT::Unit(3, 2);
  l.distance = distance;
  l.activation_distance = activation;
  set.add(l);
  return set;
}

TEST(VsdFilter, NoRepulsionOutsideTheActivationZone) {
  VsdFilter f(3, 0.002);
  const LimitationSet set = floorAt(0.2, 0.05);
  FilterOutput out;
  VectorT v(3);
  v << 0.1, 0.0, -0.1;
  f.update(FilterInput{v, &set}, &out);
  EXPECT_EQ(out.status, FilterStatus::kFree);
  EXPECT_EQ(out.v_filtered, v);
}

TEST(VsdFilter, RepulsionFollowsTheFirstOrderResponse) {
  // constant depth: m dv/dt = k depth - c v  =>  v(t) = (k depth / c)(1 - exp(-c t / m))
  VsdParameters p;
  p.mass = 2.0;
  p.stiffness = 400.0;
  p.damping = 40.0;
  const double dt = 1e-4;
  VsdFilter f(3, dt, p);
  const LimitationSet set = floorAt(0.01, 0.05);
  const double depth = 0.04;
  FilterOutput out;
  const VectorT zero = VectorT::Zero(3);
  const int steps = 5000;
  for (int i = 0; i < steps; ++i) f.update(FilterInput{zero, &set}, &out);
  const double t = steps * dt;
  const double expected = p.stiffness * depth / p.damping * (1 - std::exp(-p.damping * t / p.mass));
  EXPECT_NEAR(out.v_filtered[2], expected, 2e-3 * expected);
  EXPECT_NEAR(out.v_filtered[0], 0.0, 1e-15);
}

TEST(VsdFilter, RepulsionDecaysAfterLeavingAndResetClears) {
  VsdFilter f(3, 0.002);
  LimitationSet near = floorAt(0.0, 0.05), none;
  FilterOutput out;
  const VectorT zero = VectorT::Zero(3);
  for (int i = 0; i < 100; ++i) f.update(FilterInput{zero, &near}, &out);
  const double pushed = out.v_filtered[2];
  EXPECT_GT(pushed, 0.0);
  for (int i = 0; i < 100; ++i) f.update(FilterInput{zero, &none}, &out);
  EXPECT_LT(out.v_filtered[2], pushed * 0.5);
  f.reset();
  f.update(FilterInput{zero, &none}, &out);
  EXPECT_EQ(out.v_filtered.norm(), 0.0);
}

}  // namespace
}  // namespace glissade
