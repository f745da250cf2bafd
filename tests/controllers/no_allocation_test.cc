// The control tick of glissade::controllers never allocates: every filter mode (with static and
// moving limitations), the damped inverse, the limitation transfer, the joint velocity solver
// and the kinematics, as the installed library has them. Every operator new and every malloc
// (Eigen's own allocator among them) inside a window is counted (allocation_counter.h).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <new>
#include <random>

#include "glissade/controllers/joint_velocity_solver.h"
#include "glissade/controllers/nnls.h"
#include "glissade/controllers/qp_filter.h"
#include "glissade/controllers/velocity_filter.h"
#include "glissade/kinematics/kinematics.h"

#include "allocation_counter.h"
#include "controllers/qp_problems.h"

namespace glissade {
namespace {

// A window in which heap allocations are counted: operator new's and malloc's (news() is their
// sum; malloc is counted only where glibc's is not a sanitizer's).
class NoAllocation {
 public:
  NoAllocation() : new_before_(testing::allocations()), malloc_before_(testing::mallocs()) {}
  long news() const { return testing::allocations() - new_before_ + testing::mallocs() - malloc_before_; }

 private:
  long new_before_;
  long malloc_before_;
};

using testing::randomVector;

TEST(NoAllocation, TheCheckIsLive) {
  // a dynamic Eigen matrix (Eigen's allocator: malloc) inside the window is counted, and so is
  // a C library's malloc: the mechanism below is not a no-op
  if (testing::countsMalloc()) {
    long counted = 0;
    {
      NoAllocation window;
      Eigen::MatrixXd m(8, 8);
      m.setZero();
      counted = window.news();
      EXPECT_EQ(m.sum(), 0.0);
    }
    EXPECT_EQ(counted, 1);
    {
      NoAllocation window;
      void* p = std::malloc(24);
      p = std::realloc(p, 48);
      counted = window.news();
      std::free(p);
    }
    EXPECT_EQ(counted, 2);
  }
  // and operator new is counted (once as new, once as the malloc beneath it)
  long counted = 0;
  {
    NoAllocation window;
    auto p = std::make_unique<int>(3);
    counted = window.news();
    EXPECT_EQ(*p, 3);
  }
  EXPECT_EQ(counted, testing::countsMalloc() ? 2 : 1);
}

TEST(NoAllocation, QpFilterUpdateDoesNotAllocate) {
  std::mt19937 rng(42);
  auto set = std::make_unique<LimitationSet>();
  auto output = std::make_unique<FilterOutput>();
  int statuses[5] = {};
  for (int trial = 0; trial < 2000; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const QpFilter filter(dim);
    set->clear();
    // 1 to 20 random normals, sometimes a full set, with duplicates and opposite pairs mixed in
    const int count = trial % 50 == 0 ? kMaxLimitations : std::uniform_int_distribution<int>(1, 20)(rng);
    for (int i = 0; i < count; ++i) {
      Limitation l;
      const int what = std::uniform_int_distribution<int>(0, 5)(rng);
      if (i > 0 && what == 0) {
        l.normal = set->items[i - 1].normal;
      } else if (i > 0 && what == 1) {
        l.normal = -set->items[i - 1].normal;
      } else {
        l.normal = randomVector(rng, dim).normalized();
      }
      l.distance = 0.01 * i;
      set->add(l);
    }
    FilterInput input;
    input.v_user = randomVector(rng, dim);
    input.limitations = set.get();
    FilterStatus status;
    long news = 0;
    {
      NoAllocation window;
      status = filter.update(input, output.get());
      news = window.news();
    }
    ASSERT_EQ(news, 0) << "trial " << trial;
    ASSERT_EQ(output->v_filtered.size(), dim);
    ++statuses[static_cast<int>(status)];
  }
  // the window covered the solver paths, not only the unconstrained early return
  EXPECT_GT(statuses[static_cast<int>(FilterStatus::kFree)], 0);
  EXPECT_GT(statuses[static_cast<int>(FilterStatus::kSliding)], 0);
  EXPECT_GT(statuses[static_cast<int>(FilterStatus::kBlocked)], 0);
}

TEST(NoAllocation, SolveNnlsDoesNotAllocate) {
  std::mt19937 rng(43);
  std::normal_distribution<double> g;
  int with_leaving = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int m = trial % 2 ? 6 : 3;
    const int n = trial % 100 == 0 ? kMaxLimitations : std::uniform_int_distribution<int>(1, 20)(rng);
    NnlsMatrix A(m, n);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < m; ++i) A(i, j) = g(rng);
      if (j > 0 && trial % 3 == 0) A.col(j) = -A.col(j - 1);  // dependent columns
    }
    const VectorT b = randomVector(rng, m);
    NnlsVector x;
    int iterations = 0;
    long news = 0;
    {
      NoAllocation window;
      iterations = solveNnls(A, b, &x);
      news = window.news();
    }
    ASSERT_EQ(news, 0) << "trial " << trial;
    ASSERT_GE(iterations, 0) << "trial " << trial;
    ASSERT_GE(x.minCoeff(), 0.0);
    if (iterations > (x.array() > 0.0).count()) ++with_leaving;
  }
  EXPECT_GT(with_leaving, 0);  // the inner (leaving) loop ran inside the window too
}

// A 6-joint arm in code (UR5-like DH), so that this target needs no file reading.
RobotModel sixJointArm() {
  RobotModel robot;
  robot.task_space = TaskSpace::kTwist;
  const double d[6] = {0.089, 0, 0, 0.109, 0.095, 0.082};
  const double a[6] = {0, -0.425, -0.392, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  Eigen::Isometry3d next = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    JointModel j;
    j.X_parent_joint = next;
    j.q_min = -3;
    j.q_max = 3;
    j.qd_max = 3;
    robot.joints.push_back(j);
    robot.links.emplace_back();
    next = Eigen::Translation3d(0, 0, d[i]) * Eigen::Translation3d(a[i], 0, 0) *
           Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
  }
  robot.X_Ln_E = next;
  return robot;
}

TEST(NoAllocation, TheWholeControllerTickDoesNotAllocate) {
  const RobotModel robot = sixJointArm();
  KinematicsData data(robot);
  JointLimits limits{VectorQ(6), VectorQ(6), VectorQ(6)};
  limits.q_min.setConstant(-3);
  limits.q_max.setConstant(3);
  limits.qd_max.setConstant(3);
  JointVelocitySolver solver(limits, 0.002);
  VelocityFilterConfig config;
  config.task_dim = 6;
  auto filter = std::make_unique<VelocityFilter>(config);
  auto set = std::make_unique<LimitationSet>();
  auto out = std::make_unique<FilterOutput>();
  DampedInverse inverse;
  MatrixTQ J;
  Matrix6Q J_p;
  VectorQ qd(6);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-2.5, 2.5);
  const FilterMode modes[6] = {FilterMode::kOff, FilterMode::kStop, FilterMode::kVsd,
                               FilterMode::kTrTr, FilterMode::kTtRr, FilterMode::kQp};
  int shaped = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    VectorQ q(6);
    for (int i = 0; i < 6; ++i) q[i] = angle(rng);
    filter->setMode(modes[trial % 6]);
    const VectorT v = 0.1 * randomVector(rng, 6);
    long news = 0;
    {
      NoAllocation window;
      // the tick: kinematics, inverse, limitations, filter, joint velocities
      forwardKinematics(robot, q, &data);
      endEffectorJacobian(robot, data, &J);
      inverse.compute(J);
      set->clear();
      for (int k = 0; k < 8; ++k) {
        const int link = 1 + k % 5;
        pointJacobian(robot, data, link, data.X_W_L[link].translation(), &J_p);
        const Eigen::Vector3d n = Eigen::Vector3d(std::cos(k), std::sin(k), 0.3 * k - 1).normalized();
        const RowQ g = n.transpose() * J_p.topRows<3>();
        Limitation l;
        l.distance = 0.01 * k;
        l.activation_distance = 0.05;
        l.rate = (trial % 3 == 0 && k == 0) ? 0.02 : 0.0;  // a moving obstacle now and then
        double scale = 0;
        if (inverse.transfer(g, &l.normal, &scale)) set->add(l);
      }
      filter->update(FilterInput{v, set.get()}, out.get());
      solver.solve(J, inverse, q, out->v_filtered, &qd);
      news = window.news();
    }
    ASSERT_EQ(news, 0) << "trial " << trial;
    ASSERT_TRUE(qd.allFinite());
    if (out->status != FilterStatus::kFree) ++shaped;
  }
  EXPECT_GT(shaped, 1000);  // the limitations did shape the commands inside the window
}

}  // namespace
}  // namespace glissade
