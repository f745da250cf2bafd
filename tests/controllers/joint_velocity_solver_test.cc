// Damped least squares, uniform speed scaling and the joint-limit safety net.
#include "glissade/controllers/joint_velocity_solver.h"

#include <gtest/gtest.h>

#include <random>

namespace glissade {
namespace {

JointLimits limits3(double qd_max) {
  JointLimits l{VectorQ(3), VectorQ(3), VectorQ(3)};
  l.q_min << -1, -1, -1;
  l.q_max << 1, 1, 1;
  l.qd_max << qd_max, qd_max, qd_max;
  return l;
}

TEST(JointVelocitySolver, ExactInverseAwayFromSingularities) {
  MatrixTQ J(3, 3);
  J << 1, 0.2, 0, 0, 1, 0.3, 0.1, 0, 1;
  DampedInverse inv;
  inv.compute(J);
  EXPECT_EQ(inv.lambda(), 0.0);
  JointVelocitySolver s(limits3(10.0), 0.002);
  VectorQ q = VectorQ::Zero(3), qd;
  VectorT v(3);
  v << 0.1, -0.2, 0.05;
  s.solve(J, inv, q, v, &qd);
  EXPECT_LT((J * qd - v).norm(), 1e-12);
}

TEST(JointVelocitySolver, SpeedLimitScalesUniformly) {
  MatrixTQ J = MatrixTQ::Identity(3, 3);
  DampedInverse inv;
  inv.compute(J);
  JointVelocitySolver s(limits3(0.5), 0.002);
  VectorQ q = VectorQ::Zero(3), qd;
  VectorT v(3);
  v << 1.0, 0.5, -0.25;
  const JointVelocityResult r = s.solve(J, inv, q, v, &qd);
  EXPECT_NEAR(r.speed_scale, 0.5, 1e-12);
  EXPECT_LT((qd - 0.5 * VectorQ(v)).norm(), 1e-12);  // same direction
}

TEST(JointVelocitySolver, NeverCrossesAPositionLimitAndNeverSpeedsUp) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  JointVelocitySolver s(limits3(2.0), 0.01);
  for (int k = 0; k < 5000; ++k) {
    MatrixTQ J(3, 3);
    for (int i = 0; i < 9; ++i) J(i / 3, i % 3) = g(rng);
    DampedInverse inv;
    inv.compute(J);
    VectorQ q(3), qd;
    for (int i = 0; i < 3; ++i) q[i] = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    VectorT v(3);
    for (int i = 0; i < 3; ++i) v[i] = 0.5 * g(rng);
    s.solve(J, inv, q, v, &qd);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(q[i] + 0.01 * qd[i], 1.0 + 1e-12);
      EXPECT_GE(q[i] + 0.01 * qd[i], -1.0 - 1e-12);
      EXPECT_LE(std::abs(qd[i]), 2.0 + 1e-12);
    }
    EXPECT_LE((J * qd).norm(), v.norm() * (1 + 1e-9));
  }
}

TEST(JointVelocitySolver, DampingNearSingularityKeepsSpeedBounded) {
  MatrixTQ J(3, 3);
  J << 1, 0, 0, 0, 1, 0, 0, 0, 1e-6;  // nearly singular
  DampedInverse inv;
  inv.compute(J);
  EXPECT_GT(inv.lambda(), 0.0);
  EXPECT_GT(inv.conditionNumber(), 1e5);
  JointVelocitySolver s(limits3(100.0), 0.002);
  VectorQ q = VectorQ::Zero(3), qd;
  VectorT v(3);
  v << 0.0, 0.0, 0.1;
  s.solve(J, inv, q, v, &qd);
  EXPECT_LT(qd.norm(), 100.0);
  EXPECT_LE((J * qd).norm(), v.norm());
}

}  // namespace
}  // namespace glissade
