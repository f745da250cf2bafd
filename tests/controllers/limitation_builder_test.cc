// Limitations at the end effector: eq. 1.8 / 3.11 for obstacles, joint limits, singularities,
// zones, and automatic activation, on the UR5 and the 3-DOF Jaco.
#include "glissade/controllers/limitation_builder.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <initializer_list>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "engine/test_robots.h"
#include "glissade/controllers/sliding_filter.h"
#include "glissade/sim/teleop_controller.h"

namespace glissade {
namespace {

using testing::loadAssetRobot;
using testing::ur5WithCoupledJoints;
using testing::randomConfiguration;

// Everything one tick needs, for tests that call the builder directly.
struct Tick {
  explicit Tick(const RobotModel& r, LimitationOptions options = {})
      : robot(r), data(r), builder(r, options), qd(VectorQ::Zero(r.dof())) {}

  void at(const VectorQ& q) {
    forwardKinematics(robot, q, &data);
    endEffectorJacobian(robot, data, &J);
    inverse.compute(J);
  }
  void build(const std::vector<GeometryDistance>& distances = {},
             const std::vector<ProtectionZone>& zones = {}) {
    builder.build(data, qd, J, inverse, distances, zones, &set);
  }

  const RobotModel& robot;
  KinematicsData data;
  MatrixTQ J;
  DampedInverse inverse;
  LimitationBuilder builder;
  VectorQ qd;  // the arm at rest unless a test sets it
  LimitationSet set;
};

VectorT randomCommand(int dim, std::mt19937* rng) {
  std::normal_distribution<double> g(0.0, 0.2);
  VectorT v(dim);
  for (int i = 0; i < dim; ++i) v[i] = g(*rng);
  return v;
}

TEST(LimitationBuilder, ObstacleNormalIsEq18WithTheExactInverse) {
  for (const char* name : {"ur5", "jaco3"}) {
    const RobotModel robot = loadAssetRobot(name);
    Tick t(robot);
    std::mt19937 rng(5);
    std::normal_distribution<double> g;
    int checked = 0;
    for (int k = 0; k < 300; ++k) {
      t.at(randomConfiguration(robot, &rng));
      if (t.inverse.lambda() > 0) continue;  // eq. 1.8 needs an invertible J
      // a point on a random link, near a made-up obstacle with normal n
      const int link = std::uniform_int_distribution<int>(1, robot.dof() - 1)(rng);
      GeometryDistance d;
      d.link = link;
      d.geometry = 0;
      d.obstacle = 0;
      d.distance = 0.01;
      d.p_W_arm = t.data.X_W_L[link] * Eigen::Vector3d(0.05, 0.02, 0.01);
      d.n_W = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      t.builder.setOptions(LimitationOptions{});
      t.build({d});
      ASSERT_GE(t.set.count, 1);
      // the thesis's formula with an independent full inverse: a = (J_p J^-1)^T n
      Matrix6Q J_p;
      pointJacobian(robot, t.data, link, d.p_W_arm, &J_p);
      const Eigen::MatrixXd Jinv = Eigen::MatrixXd(t.J).inverse();
      const Eigen::VectorXd a = (Eigen::MatrixXd(J_p.topRows<3>()) * Jinv).transpose() * d.n_W;
      const Limitation& l = t.set[0];
      EXPECT_EQ(l.source, LimitationSource::kObstacle);
      EXPECT_LT((Eigen::VectorXd(l.normal) - a.normalized()).norm(), 1e-9) << name;
      ++checked;
    }
    EXPECT_GT(checked, 200);
  }
}

// Counts random configurations near a joint limit where the filtered command still drives the
// joint into its limit.
int jointLimitViolations(JointLimitNormal normal, int samples) {
  const RobotModel robot = loadAssetRobot("ur5");
  LimitationOptions options;
  options.singularities = false;
  options.joint_limit_normal = normal;
  Tick t(robot, options);
  SlidingFilter filter(6, SlidingVariant::kTrTr);
  std::mt19937 rng(17);
  int violations = 0;
  for (int k = 0; k < samples; ++k) {
    VectorQ q = randomConfiguration(robot, &rng);
    const int joint = k % robot.dof();
    const bool upper = (k / robot.dof()) % 2 == 0;
    q[joint] = upper ? robot.joints[joint].q_max - 0.01 : robot.joints[joint].q_min + 0.01;
    t.at(q);
    if (t.inverse.lambda() > 0) continue;
    t.build();
    FilterOutput out;
    filter.update(FilterInput{randomCommand(6, &rng), &t.set}, &out);
    const VectorQ qd = t.inverse.inverse() * out.v_filtered;
    const double into = upper ? qd[joint] : -qd[joint];
    if (into > 1e-9) ++violations;
  }
  return violations;
}

TEST(LimitationBuilder, ExactJointLimitNormalNeverDrivesAJointIntoItsLimit) {
  EXPECT_EQ(jointLimitViolations(JointLimitNormal::kExact, 2000), 0);
}

TEST(LimitationBuilder, ThesisEq31NormalIsOnlyApproximate) {
  // eq. 3.1 (J qd_away normalised) is not orthogonal to the admissible set unless J is: some
  // filtered commands still move the joint into its limit. This is why kExact is the default.
  EXPECT_GT(jointLimitViolations(JointLimitNormal::kThesis, 2000), 0);
}

TEST(LimitationBuilder, JointLimitNormalIn3dIsTheCrossProductOfEq19) {
  // eq. 1.9: with a joint blocked, the forbidden direction is c_i x c_j of the other columns
  const RobotModel robot = loadAssetRobot("jaco3");
  Tick t(robot);
  VectorQ q(3);
  q << 0.4, robot.joints[1].q_max - 0.01, 2.5;
  t.at(q);
  t.build();
  ASSERT_EQ(t.set.count, 1);
  const Eigen::Vector3d c0 = t.J.col(0), c2 = t.J.col(2);
  const Eigen::Vector3d cross = c0.cross(c2).normalized();
  EXPECT_NEAR(std::abs(Eigen::Vector3d(t.set[0].normal).dot(cross)), 1.0, 1e-12);
}

// The smallest singular value of the end-effector Jacobian at q.
double sigmaMin(const RobotModel& robot, const VectorQ& q) {
  KinematicsData data(robot);
  return smallestSingularValue(robot, q, &data);
}

TEST(LimitationBuilder, Ur5SingularitiesOfTheFileAreSingular) {
  const RobotModel robot = loadAssetRobot("ur5");
  std::mt19937 rng(23);
  for (int k = 0; k < 50; ++k) {
    VectorQ q = randomConfiguration(robot, &rng);
    VectorQ wrist = q;
    wrist[4] = (k % 2) ? 0.0 : M_PI;
    EXPECT_LT(sigmaMin(robot, wrist), 1e-9);
    VectorQ elbow = q;
    elbow[2] = 0.0;
    EXPECT_LT(sigmaMin(robot, elbow), 1e-9);
    // shoulder: solve for theta2 that puts the wrist point in the plane of axes 1 and 2
    KinematicsData data(robot);
    auto offset = [&](double t2) {
      VectorQ x = q;
      x[1] = t2;
      forwardKinematics(robot, x, &data);
      const Eigen::Vector3d n = data.X_W_L[0].linear().col(2).cross(data.X_W_L[1].linear().col(2));
      return n.normalized().dot(data.X_W_L[5].translation() - data.X_W_L[0].translation());
    };
    double lo = -M_PI, hi = M_PI;
    // find a sign change on a grid, then bisect
    bool found = false;
    for (double a = -M_PI; a < M_PI && !found; a += 0.05) {
      if (offset(a) * offset(a + 0.05) <= 0) {
        lo = a;
        hi = a + 0.05;
        found = true;
      }
    }
    if (!found) continue;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (offset(lo) * offset(mid) <= 0 ? hi : lo) = mid;
    }
    VectorQ shoulder = q;
    shoulder[1] = 0.5 * (lo + hi);
    EXPECT_LT(sigmaMin(robot, shoulder), 1e-7);
  }
}

TEST(LimitationBuilder, JacoSingularitiesOfTheFileAreSingular) {
  const RobotModel robot = loadAssetRobot("jaco3");
  std::mt19937 rng(29);
  for (int k = 0; k < 50; ++k) {
    VectorQ q = randomConfiguration(robot, &rng);
    q[2] = M_PI;  // stretched
    EXPECT_LT(sigmaMin(robot, q), 1e-9);
  }
  // candle pose: wrist centre on the base axis (up to e2)
  VectorQ candle(3);
  candle << 0.0, M_PI, 2.0;
  KinematicsData data(robot);
  // choose q3 so the wrist centre is in the plane of axes 1 and 2
  auto offset = [&](double q2) {
    VectorQ x = candle;
    x[1] = q2;
    forwardKinematics(robot, x, &data);
    const Eigen::Vector3d n = data.X_W_L[0].linear().col(2).cross(data.X_W_L[1].linear().col(2));
    return n.normalized().dot(data.X_W_E.translation() - data.X_W_L[0].translation());
  };
  double lo = 2.0, hi = 4.5;
  ASSERT_LT(offset(lo) * offset(hi), 0);
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (offset(lo) * offset(mid) <= 0 ? hi : lo) = mid;
  }
  candle[1] = 0.5 * (lo + hi);
  EXPECT_LT(sigmaMin(robot, candle), 1e-7);
}

TEST(LimitationBuilder, WristSingularityBandIsNeverEntered) {
  // theta5 just outside the band: commands that turn joint 5 towards 0 are refused
  const RobotModel robot = loadAssetRobot("ur5");
  Tick t(robot);
  SlidingFilter filter(6, SlidingVariant::kTrTr);
  std::mt19937 rng(31);
  int with_limitation = 0;
  for (int k = 0; k < 500; ++k) {
    VectorQ q = randomConfiguration(robot, &rng, 0.2);
    q[4] = (k % 2 ? 1.0 : -1.0) * (robot.singularities[0].tolerance + 0.01);
    t.at(q);
    t.build();
    bool found = false;
    for (int i = 0; i < t.set.count; ++i) {
      found = found || (t.set[i].source == LimitationSource::kSingularity && t.set[i].index == 0);
    }
    ASSERT_TRUE(found);
    ++with_limitation;
    if (t.inverse.lambda() > 0) continue;
    FilterOutput out;
    filter.update(FilterInput{randomCommand(6, &rng), &t.set}, &out);
    const VectorQ qd = t.inverse.inverse() * out.v_filtered;
    EXPECT_GE(q[4] * qd[4], -1e-9);  // |theta5| does not decrease
  }
  EXPECT_EQ(with_limitation, 500);
}

TEST(LimitationBuilder, ShoulderSingularityRefusesMotionTowardTheBaseAxis) {
  const RobotModel robot = loadAssetRobot("ur5");
  Tick t(robot);
  SlidingFilter filter(6, SlidingVariant::kTrTr);
  // wrist point close to the plane of axes 1 and 2
  VectorQ q(6);
  q << 0.2, -1.2, 2.0, -0.8, 1.2, 0.0;
  KinematicsData data(robot);
  auto offset = [&](const VectorQ& x) {
    forwardKinematics(robot, x, &data);
    const Eigen::Vector3d n = data.X_W_L[0].linear().col(2).cross(data.X_W_L[1].linear().col(2));
    return n.normalized().dot(data.X_W_L[5].translation() - data.X_W_L[0].translation());
  };
  // move theta2 until the offset is 0.06 m (inside tolerance + activation)
  for (int it = 0; it < 200 && std::abs(offset(q)) > 0.06; ++it) q[1] += offset(q) > 0 ? 0.01 : -0.01;
  ASSERT_LT(std::abs(offset(q)), 0.1);
  t.at(q);
  t.build();
  int index = -1;
  for (int i = 0; i < t.set.count; ++i) {
    if (t.set[i].source == LimitationSource::kSingularity && t.set[i].index == 2) index = i;
  }
  ASSERT_GE(index, 0);
  std::mt19937 rng(37);
  const double s0 = offset(q);
  for (int k = 0; k < 200; ++k) {
    FilterOutput out;
    filter.update(FilterInput{randomCommand(6, &rng), &t.set}, &out);
    const VectorQ qd = t.inverse.inverse() * out.v_filtered;
    VectorQ q1 = q + 1e-6 * qd;
    EXPECT_GE(std::abs(offset(q1)) - std::abs(s0), -1e-12);  // first order: not closer
  }
}

TEST(LimitationBuilder, ZoneForbidsTheChosenComponentsInside) {
  const RobotModel robot = loadAssetRobot("ur5");
  Tick t(robot);
  VectorQ q(6);
  q << 0.2, -1.2, 1.6, -1.5, -1.57, 0.0;
  t.at(q);
  ProtectionZone upright;
  upright.name = "upright";
  upright.region = ZoneRegion::kSphere;
  upright.radius = 0.2;
  upright.X_W_Z.translation() = t.data.X_W_E.translation();
  for (int axis : {3, 4}) {
    Vector6d n = Vector6d::Zero();
    n[axis] = 1;
    upright.normals.push_back(n);
    upright.normals.push_back(-n);
  }
  t.build({}, {upright});
  SlidingFilter filter(6, SlidingVariant::kTrTr);
  FilterOutput out;
  VectorT v(6);
  v << 0.1, 0.0, 0.05, 0.3, -0.2, 0.4;
  filter.update(FilterInput{v, &t.set}, &out);
  EXPECT_NEAR(out.v_filtered[3], 0.0, 1e-12);
  EXPECT_NEAR(out.v_filtered[4], 0.0, 1e-12);
  EXPECT_NEAR(out.v_filtered[5], 0.4, 1e-12);
  // outside the zone nothing is forbidden
  upright.X_W_Z.translation() += Eigen::Vector3d(1, 0, 0);
  t.build({}, {upright});
  EXPECT_EQ(t.set.count, 0);
}

TEST(LimitationBuilder, AutomaticActivationCoversOnePeriodAtFullSpeed) {
  const RobotModel robot = loadAssetRobot("ur5");
  LimitationOptions options;
  options.activation = ActivationMode::kAutomatic;
  options.period = 0.002;
  LimitationBuilder slow(robot, options);
  options.period = 0.01;
  LimitationBuilder fast(robot, options);
  KinematicsData data(robot);
  std::mt19937 rng(41);
  for (int k = 0; k < 200; ++k) {
    const VectorQ q = randomConfiguration(robot, &rng);
    forwardKinematics(robot, q, &data);
    const int link = k % robot.dof();
    const Eigen::Vector3d p = data.X_W_L[link] * Eigen::Vector3d(0.03, 0.02, 0.01);
    Matrix6Q J;
    pointJacobian(robot, data, link, p, &J);
    // any joint velocity within the speed limits moves the point less than the distance
    VectorQ qd(6);
    for (int j = 0; j < 6; ++j) qd[j] = (rng() % 2 ? 1 : -1) * robot.joints[j].qd_max;
    const double travel = (J.topRows<3>() * qd).norm() * options.period;
    EXPECT_GT(fast.automaticDistance(J), travel);
    EXPECT_GT(fast.automaticDistance(J), slow.automaticDistance(J) - 1e-15);
    EXPECT_LE(fast.automaticDistance(J), fast.cullDistance());
  }
}

// The stopping time of a drive that ramps all joints together, computed again from its
// definition: the slowest joint's time to go from its velocity to the far end of its range.
double rampTime(const RobotModel& robot, const VectorQ& qd) {
  double time = 0.0;
  for (int j = 0; j < robot.dof(); ++j) {
    time = std::max(time, (std::abs(qd[j]) + robot.joints[j].qd_max) / robot.joints[j].qdd_max);
  }
  return time;
}

TEST(LimitationBuilder, AJointMovingTowardItsLimitIsLimitedEarlierByItsBrakingTravel) {
  const RobotModel robot = loadAssetRobot("ur5");  // 50 rad/s^2 on every joint
  ASSERT_TRUE(std::isfinite(robot.joints[3].qdd_max));
  LimitationOptions options;
  options.singularities = false;
  Tick t(robot, options);
  VectorQ q(6);
  q << 0.3, -1.2, 1.4, 0.0, -1.5, 0.2;
  q[3] = robot.joints[3].q_max - 0.08;  // outside the 0.05 rad band
  t.at(q);
  auto jointLimit = [&]() -> const Limitation* {
    for (int i = 0; i < t.set.count; ++i) {
      if (t.set[i].source == LimitationSource::kJointLimit && t.set[i].index == 3) return &t.set[i];
    }
    return nullptr;
  };
  t.build();  // at rest: outside the band, nothing
  EXPECT_EQ(jointLimit(), nullptr);
  t.qd.setZero();
  t.qd[3] = -1.0;  // moving away: nothing either
  t.build();
  EXPECT_EQ(jointLimit(), nullptr);
  t.qd[3] = 1.0;  // toward the limit at 1 rad/s: 0.05 + 1 x (1 + pi) / 50 = 0.133 rad > 0.08
  t.build();
  const Limitation* l = jointLimit();
  ASSERT_NE(l, nullptr);
  EXPECT_NEAR(l->activation_distance, 0.05 + 1.0 * rampTime(robot, t.qd), 1e-12);
  EXPECT_NEAR(l->activation_distance, 0.05 + (1.0 + M_PI) / 50.0, 1e-12);
  EXPECT_NEAR(l->distance, 0.08, 1e-12);
  // without acceleration limits the drive stops at once and the band is the plain 0.05 rad
  RobotModel instant = robot;
  for (JointModel& j : instant.joints) j.qdd_max = std::numeric_limits<double>::infinity();
  Tick u(instant, options);
  u.at(q);
  u.qd = t.qd;
  u.build();
  for (int i = 0; i < u.set.count; ++i) EXPECT_NE(u.set[i].source, LimitationSource::kJointLimit);
}

// On the UR5, and on the UR5 with its second and fourth joints made prismatic (a point then
// moves at the slide's rate, wherever it is): the widened activation distance from the point's
// approach rate by finite differences, and the cull covering it.
TEST(LimitationBuilder, AnApproachingObstacleIsLimitedEarlierByItsBrakingTravel) {
  RobotModel sliding = loadAssetRobot("ur5");
  for (const int i : {1, 3}) {
    sliding.joints[i].type = JointType::kPrismatic;
    sliding.joints[i].q_min = -0.3;
    sliding.joints[i].q_max = 0.3;
    sliding.joints[i].qd_max = 0.5;
  }
  for (const RobotModel& robot : {loadAssetRobot("ur5"), sliding}) {
    SCOPED_TRACE(robot.joints[1].type == JointType::kPrismatic ? "prismatic" : "revolute");
    LimitationOptions options;
    options.joint_limits = false;
    options.singularities = false;
    Tick t(robot, options);
    std::mt19937 rng(23);
    std::normal_distribution<double> g;
    int checked = 0;
    for (int k = 0; k < 100; ++k) {
      t.at(randomConfiguration(robot, &rng));
      const int link = 1 + k % (robot.dof() - 1);
      ASSERT_FALSE(robot.links[link].capsules.empty());
      // a point on the surface of the link's first capsule, somewhere along it
      const CapsuleModel& c = robot.links[link].capsules[0];
      const double along = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
      const Eigen::Vector3d out = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      GeometryDistance d;
      d.link = link;
      d.geometry = 0;  // the capsule's index among all the arm's capsules
      for (int i = 0; i < link; ++i) d.geometry += static_cast<int>(robot.links[i].capsules.size());
      d.obstacle = 0;
      d.p_W_arm = t.data.X_W_L[link] * (c.p_L_a + along * (c.p_L_b - c.p_L_a) + c.radius * out);
      d.n_W = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      for (int j = 0; j < 6; ++j) t.qd[j] = 0.5 * g(rng);
      // the approach rate by finite differences: how fast the point moves against the normal
      KinematicsData moved(robot);
      const double h = 1e-7;
      forwardKinematics(robot, t.data.q + h * t.qd, &moved);
      const Eigen::Vector3d p_L = t.data.X_W_L[link].inverse() * d.p_W_arm;
      const double rate = -d.n_W.dot(moved.X_W_L[link] * p_L - d.p_W_arm) / h;
      const double expected = 0.05 + std::max(0.0, rate) * rampTime(robot, t.qd);
      // just inside and just outside the widened activation distance
      d.distance = expected - 1e-4;
      t.build({d});
      ASSERT_EQ(t.set.count, 1) << k;
      EXPECT_NEAR(t.set[0].activation_distance, expected, 1e-6) << k;
      d.distance = expected + 1e-4;
      t.build({d});
      EXPECT_EQ(t.set.count, 0) << k;
      // the capsule's obstacles are queried out to the widened distance
      std::vector<double> cull(armCapsules(robot).size());
      t.builder.cullDistances(t.data, t.qd, ArmGeometry::kCapsules, &cull);
      EXPECT_GE(cull[d.geometry], expected) << k;
      EXPECT_GE(cull[d.geometry], t.builder.cullDistance()) << k;
      ++checked;
    }
    EXPECT_EQ(checked, 100);
  }
}

TEST(LimitationBuilder, ClearanceLargerThanTheActivationDistanceStillActs) {
  // an obstacle 0.12 m below the wrist with a 0.2 m clearance is already inside: it must be
  // culled in
  const RobotModel robot = loadAssetRobot("ur5");
  VectorQ q(6);
  q << 0.2, -0.3, 1.6, -1.5, -1.5, 0.0;  // upper arm level, forearm and wrist hanging down
  KinematicsData data(robot);
  forwardKinematics(robot, q, &data);
  ObstacleModel floor;
  floor.half_extents = Eigen::Vector3d(2, 2, 0.05);
  double lowest = 1e9;
  for (const ArmCapsule& c : armCapsules(robot)) {
    for (const Eigen::Vector3d& p : {c.capsule.p_L_a, c.capsule.p_L_b}) {
      lowest = std::min(lowest, (data.X_W_L[c.link] * p).z() - c.capsule.radius);
    }
  }
  floor.X_W_O.translation() = Eigen::Vector3d(0, 0, lowest - 0.12 - 0.05);
  CollisionWorld world(robot, {floor});
  TeleopConfig config;
  config.limitations.clearance = 0.2;
  config.limitations.activation_distance = 0.05;
  TeleopController controller(robot, &world, {}, config);
  controller.tick(q, VectorT::Zero(6));
  int inside = 0;
  for (int i = 0; i < controller.limitations().count; ++i) {
    const Limitation& l = controller.limitations()[i];
    if (l.source == LimitationSource::kObstacle && l.distance < 0.0) ++inside;  // in the clearance
  }
  EXPECT_GT(inside, 0);
}

// The gradient of a point-plane singularity's offset (the point's signed distance to the plane
// of the axes of joints a and a + 1) against central differences of singularityPlaneOffset: the
// UR5's shoulder, and on the UR5 with coupled joints the same and one whose plane a coupled
// joint turns (a = 1: the coupled elbow sits between joints 1 and 2) and one on a coupled
// joint's link.
TEST(LimitationBuilder, PointPlaneSingularityGradientMatchesCentralDifferences) {
  RobotModel coupled = ur5WithCoupledJoints();
  SingularityModel turned;
  turned.kind = SingularityModel::Kind::kPointPlane;
  turned.joint = 1;
  turned.link = 4;
  turned.p_L = Eigen::Vector3d(0.05, -0.02, 0.1);
  SingularityModel on_coupled = turned;
  on_coupled.joint = 0;
  on_coupled.link = 9;  // the coupled slide after the coupled elbow
  coupled.singularities.push_back(turned);
  coupled.singularities.push_back(on_coupled);
  const std::vector<std::pair<std::string, RobotModel>> robots = {{"ur5", loadAssetRobot("ur5")},
                                                                  {"ur5 with coupled joints", coupled}};
  for (const auto& [name, robot] : robots) {
    KinematicsData data(robot), probe(robot);
    std::mt19937 rng(41);
    int compared = 0;
    double largest = 0.0;
    for (int trial = 0; trial < 200; ++trial) {
      const VectorQ q = randomConfiguration(robot, &rng);
      forwardKinematics(robot, q, &data);
      for (const SingularityModel& s : robot.singularities) {
        if (s.kind != SingularityModel::Kind::kPointPlane) continue;
        double offset = 0.0;
        Eigen::Vector3d n_W;
        if (!singularityPlaneOffset(data, s, &offset, &n_W)) continue;
        const RowQ g = singularityPlaneGradient(robot, data, s, n_W, data.X_W_L[s.link] * s.p_L);
        for (int j = 0; j < robot.dof(); ++j) {
          const double h = 1e-6;
          double up = 0.0, down = 0.0;
          Eigen::Vector3d n;
          VectorQ qp = q, qm = q;
          qp[j] += h;
          qm[j] -= h;
          forwardKinematics(robot, qp, &probe);
          ASSERT_TRUE(singularityPlaneOffset(probe, s, &up, &n));
          forwardKinematics(robot, qm, &probe);
          ASSERT_TRUE(singularityPlaneOffset(probe, s, &down, &n));
          const double numeric = (up - down) / (2 * h);
          ASSERT_NEAR(g[j], numeric, 1e-7 * std::max(1.0, std::abs(numeric)))
              << name << " trial " << trial << " singularity on joint " << s.joint << " column " << j;
          largest = std::max(largest, std::abs(numeric));
          ++compared;
        }
      }
    }
    EXPECT_GT(compared, 1000) << name;
    EXPECT_GT(largest, 0.1) << name;
  }
}

// `robot` with the joints `slides` made prismatic (limits +-0.3 m, 0.5 m/s) and, with `tilt`,
// their frames turned by that angle [rad] about their x axis (a slide along the axis of the
// revolute joint it replaced often leaves the arm's conditioning unchanged: a tilted one does not).
RobotModel withSlides(RobotModel robot, std::initializer_list<int> slides, double tilt = 0.0) {
  for (const int i : slides) {
    robot.joints[i].X_parent_joint.rotate(Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()));
    robot.joints[i].type = JointType::kPrismatic;
    robot.joints[i].q_min = -0.3;
    robot.joints[i].q_max = 0.3;
    robot.joints[i].qd_max = 0.5;
  }
  return robot;
}

// The analytic gradient of the smallest singular value against central differences of it, on
// random configurations of the 6-joint UR5 and the 3-joint translation-only Jaco, and of both
// with slides, tilted: the UR5's second and fifth joints prismatic (slides between revolute
// joints), the Jaco's first and last (a lift under the arm, whose derivative is zero, and a
// slide at its end).
TEST(LimitationBuilder, SmallestSingularValueGradientMatchesCentralDifferences) {
  const std::vector<std::pair<std::string, RobotModel>> robots = {
      {"ur5", loadAssetRobot("ur5")},
      {"jaco3", loadAssetRobot("jaco3")},
      {"ur5 with slides", withSlides(loadAssetRobot("ur5"), {1, 4}, 0.5)},
      {"jaco3 with slides", withSlides(loadAssetRobot("jaco3"), {0, 2}, 0.5)},
      {"ur5 with coupled joints", ur5WithCoupledJoints()}};
  for (const auto& [name, robot] : robots) {
    std::mt19937 rng(31);
    KinematicsData data(robot);
    MatrixTQ J;
    DampedInverse inverse;
    int compared = 0;
    double largest_slide_derivative = 0.0;  // |d sigma / dq_j| over the prismatic joints j
    for (int trial = 0; trial < 300; ++trial) {
      const VectorQ q = randomConfiguration(robot, &rng);
      forwardKinematics(robot, q, &data);
      endEffectorJacobian(robot, data, &J);
      inverse.compute(J);
      // a repeated smallest singular value has no gradient; keep the simple ones
      const Eigen::JacobiSVD<MatrixTQ> svd(J);
      const auto& s = svd.singularValues();
      if (s.size() > 1 && s[s.size() - 2] - s[s.size() - 1] < 1e-3) continue;
      const RowQ g = smallestSingularValueGradient(robot, data, inverse);
      const double h = 1e-6;
      for (int j = 0; j < robot.dof(); ++j) {
        VectorQ up = q, down = q;
        up[j] += h;
        down[j] -= h;
        const double numeric = (sigmaMin(robot, up) - sigmaMin(robot, down)) / (2 * h);
        ASSERT_NEAR(g[j], numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << name << " trial " << trial << " joint " << j;
        if (robot.joints[j].type == JointType::kPrismatic) {
          largest_slide_derivative = std::max(largest_slide_derivative, std::abs(numeric));
        }
      }
      ++compared;
    }
    EXPECT_GT(compared, 200) << name;
    // the slides change the arm's conditioning: their terms are compared, not zeros
    if (name.find("slides") != std::string::npos) {
      EXPECT_GT(largest_slide_derivative, 0.05) << name;
    }
  }
}

TEST(LimitationBuilder, ConditioningLimitationRefusesLosingRank) {
  // the automatic singularity margin, with the file's bands off: near theta5 = 0 the
  // smallest singular value must not decrease to first order
  const RobotModel robot = loadAssetRobot("ur5");
  LimitationOptions options;
  options.singularities = false;
  options.joint_limits = false;
  options.conditioning_limitation = true;
  options.sigma_activation = 0.08;
  options.sigma_min = 0.01;
  Tick t(robot, options);
  SlidingFilter filter(6, SlidingVariant::kTrTr);
  VectorQ q(6);
  q << 0.3, -1.1, 1.5, -1.2, 0.12, 0.4;
  t.at(q);
  ASSERT_LT(t.inverse.sigmaMin(), options.sigma_activation);
  t.build();
  ASSERT_EQ(t.set.count, 1);
  std::mt19937 rng(43);
  const double s0 = sigmaMin(robot, q);
  for (int k = 0; k < 200; ++k) {
    FilterOutput out;
    filter.update(FilterInput{randomCommand(6, &rng), &t.set}, &out);
    const VectorQ qd = t.inverse.inverse() * out.v_filtered;
    EXPECT_GE(sigmaMin(robot, q + 1e-5 * qd) - s0, -1e-9);
  }
}

// The same with the tilted slides (the UR5's second and fifth joints, the Jaco's first and last
// prismatic), at random configurations with the activation set just above the arm's smallest
// singular value there, so that the conditioning limitation is the only one active: no filtered
// command lowers the smallest singular value to first order.
TEST(LimitationBuilder, ConditioningLimitationRefusesLosingRankWithSlides) {
  for (const RobotModel& robot : {withSlides(loadAssetRobot("ur5"), {1, 4}, 0.5),
                                  withSlides(loadAssetRobot("jaco3"), {0, 2}, 0.5)}) {
    std::mt19937 rng(47);
    int checked = 0;
    for (int trial = 0; trial < 40; ++trial) {
      const VectorQ q = randomConfiguration(robot, &rng, 0.05);
      const double s0 = sigmaMin(robot, q);
      LimitationOptions options;
      options.singularities = false;
      options.joint_limits = false;
      options.conditioning_limitation = true;
      options.sigma_activation = s0 + 0.02;
      options.sigma_min = 0.5 * s0;
      Tick t(robot, options);
      t.at(q);
      if (t.inverse.lambda() > 0) continue;  // damped: the inverse is not J's
      t.build();
      ASSERT_EQ(t.set.count, 1);
      SlidingFilter filter(robot.task_dim(), SlidingVariant::kTrTr);
      for (int k = 0; k < 20; ++k) {
        FilterOutput out;
        filter.update(FilterInput{randomCommand(robot.task_dim(), &rng), &t.set}, &out);
        const VectorQ qd = t.inverse.inverse() * out.v_filtered;
        // second order in the step: |qd| 1e-5 gives at most ~1e-10 of curvature
        EXPECT_GE(sigmaMin(robot, q + 1e-5 * qd) - s0, -1e-9) << robot.name << " trial " << trial;
      }
      ++checked;
    }
    EXPECT_GT(checked, 30) << robot.name;
  }
}

}  // namespace
}  // namespace glissade

namespace glissade {
namespace {

// UR5 with its third joint made continuous and its first a lift of 0.5 m: the continuous joint
// has no limit limitation anywhere; the lift's limits are in metres, activated in fixed mode at
// the obstacles' distance.
TEST(LimitationBuilder, ContinuousJointsHaveNoLimitsAndPrismaticOnesAreInMetres) {
  RobotModel robot = loadAssetRobot("ur5");
  robot.joints[2].continuous = true;
  robot.joints[0].type = JointType::kPrismatic;
  robot.joints[0].q_min = 0.0;
  robot.joints[0].q_max = 0.5;
  robot.joints[0].qd_max = 0.3;
  for (JointModel& j : robot.joints) j.qdd_max = std::numeric_limits<double>::infinity();
  LimitationOptions options;
  options.singularities = false;
  options.activation_distance = 0.02;  // m
  options.activation_angle = 0.2;      // rad: would reach 0.2 m if applied to the lift
  Tick t(robot, options);
  auto limitsOf = [&](int joint) {
    int count = 0;
    for (int i = 0; i < t.set.count; ++i) {
      count += t.set[i].source == LimitationSource::kJointLimit && t.set[i].index == joint;
    }
    return count;
  };
  VectorQ q(6);
  q << 0.45, -1.2, 1000.0, 0.0, -1.5, 0.2;  // the lift 5 cm below its top, far beyond 0.02 m
  t.at(q);
  t.build();
  EXPECT_EQ(limitsOf(2), 0);
  EXPECT_EQ(limitsOf(0), 0);
  q[0] = 0.49;  // 1 cm below: within 0.02 m
  t.at(q);
  t.build();
  EXPECT_EQ(limitsOf(0), 1);
  EXPECT_EQ(limitsOf(2), 0);
}

}  // namespace
}  // namespace glissade
