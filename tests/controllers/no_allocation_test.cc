// The control tick of glissade::controllers never allocates: every filter mode (with static and
// moving limitations), the damped inverse, the limitation transfer, the joint velocity solver,
// the kinematics, the limitation builder and the whole tick (ControlTick), as the installed
// library has them. (The tick with glissade's Bullet world over a recorded trial:
// tests/engine/sim/teleop_controller_test.cc.) Every operator new and every malloc
// (Eigen's own allocator among them) inside a window is counted (allocation_counter.h).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <new>
#include <random>

#include "glissade/controllers/control_tick.h"
#include "glissade/controllers/joint_velocity_solver.h"
#include "glissade/controllers/nnls.h"
#include "glissade/controllers/qp_filter.h"
#include "glissade/controllers/velocity_filter.h"
#include "glissade/kinematics/kinematics.h"

#include "allocation_counter.h"
#include "controllers/qp_problems.h"

namespace glissade {
namespace {

using NoAllocation = testing::AllocationWindow;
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

// The whole algorithm of a tick, LimitationBuilder included: obstacle distances (static and
// moving), joint limits, both kinds of singularity, the conditioning margin, zones, braking,
// in every mode, fixed and automatic activation.
TEST(NoAllocation, ControlTickDoesNotAllocate) {
  RobotModel robot = sixJointArm();
  for (int i = 0; i < 6; ++i) {
    robot.joints[i].q_min = -1.5;
    robot.joints[i].q_max = 1.5;
    robot.joints[i].qdd_max = 20.0;  // braking on
    robot.links[i].capsules.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d(0.05, 0, 0.1), 0.04});
  }
  SingularityModel wrist;
  wrist.kind = SingularityModel::Kind::kJointValue;
  wrist.joint = 4;
  wrist.values = {0.0};
  wrist.tolerance = 0.05;
  SingularityModel shoulder;
  shoulder.kind = SingularityModel::Kind::kPointPlane;
  shoulder.joint = 0;
  shoulder.link = 4;
  shoulder.tolerance = 0.03;
  robot.singularities = {wrist, shoulder};
  // and a coupled joint (a mimic) between joints 2 and 3 that follows joint 4, with a capsule
  CoupledJointModel coupled;
  coupled.joint.name = "coupled";
  coupled.joint.X_parent_joint.translation() = Eigen::Vector3d(0.0, 0.02, 0.05);
  coupled.joint.sign = -0.5;
  coupled.joint.continuous = true;
  coupled.leader = 4;
  coupled.after = 2;
  robot.coupled.push_back(coupled);
  robot.links.emplace_back();
  robot.links.back().capsules.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, 0.05), 0.04});
  ProtectionZone zone;
  zone.half_extents = Eigen::Vector3d::Constant(2.0);
  Vector6d n = Vector6d::Zero();
  n[3] = 1.0;
  zone.normals = {n, -n};
  const std::vector<ArmCapsule> capsules = armCapsules(robot);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-1.6, 1.6);
  int shaped = 0, sources[4] = {};
  for (const ActivationMode activation : {ActivationMode::kFixed, ActivationMode::kAutomatic}) {
    TeleopConfig config;
    config.limitations.activation = activation;
    config.limitations.activation_angle = 0.3;
    config.limitations.conditioning_limitation = true;
    config.limitations.sigma_activation = 0.2;
    auto tick = std::make_unique<ControlTick>(robot, std::vector<ProtectionZone>{zone}, config);
    std::vector<GeometryDistance> distances;
    distances.reserve(capsules.size() * 4);
    const FilterMode modes[6] = {FilterMode::kOff, FilterMode::kStop, FilterMode::kVsd,
                                 FilterMode::kTrTr, FilterMode::kTtRr, FilterMode::kQp};
    for (int trial = 0; trial < 1500; ++trial) {
      VectorQ q(6), qd(6);
      for (int i = 0; i < 6; ++i) q[i] = angle(rng), qd[i] = 0.3 * angle(rng);
      // distances as a perception pipeline gives them: a few near each capsule
      distances.clear();
      for (std::size_t c = 0; c < capsules.size(); ++c) {
        GeometryDistance d;
        d.link = capsules[c].link;
        d.geometry = static_cast<int>(c);
        d.obstacle = static_cast<int>(c % 3);
        d.distance = 0.02 * angle(rng);
        d.n_W = randomVector(rng, 3).normalized();
        d.p_W_arm = randomVector(rng, 3);
        d.p_W_obstacle = d.p_W_arm - d.distance * d.n_W;
        if (trial % 4 == 0) d.v_W_obstacle = 0.05 * randomVector(rng, 3);
        distances.push_back(d);
      }
      tick->setMode(modes[trial % 6]);
      const VectorT v = 0.1 * randomVector(rng, 6);
      long news = 0;
      {
        NoAllocation window;
        tick->cullDistances(q, qd);
        tick->tick(q, qd, v, distances);
        news = window.news();
      }
      ASSERT_EQ(news, 0) << "trial " << trial;
      ASSERT_TRUE(tick->result().qd.allFinite());
      if (tick->result().filter.status != FilterStatus::kFree) ++shaped;
      for (int k = 0; k < tick->limitations().count; ++k) ++sources[static_cast<int>(tick->limitations()[k].source)];
    }
  }
  EXPECT_GT(shaped, 1000);
  for (int s = 0; s < 4; ++s) EXPECT_GT(sources[s], 0) << toString(static_cast<LimitationSource>(s));
}

}  // namespace
}  // namespace glissade
