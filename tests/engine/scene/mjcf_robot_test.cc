// MJCF arms (engine/scene/src/mjcf_robot.cc), written the way MuJoCo Menagerie writes them:
// default classes for visual and collision geoms (the visual ones large and ignored), bodies
// placed by pos and quat or euler, hinge axes in every direction, a joint with a reference
// angle, a body welded between two joints, an actuator's force range, a hand with two slide
// fingers (so several leaves), and a collision mesh as a binary STL in millimetres scaled on its
// <mesh>. Checked against MuJoCo itself: its own forward kinematics at random configurations
// (the tip's pose to 1e-9) and its own placement of every collision geom (every mesh vertex,
// every corner of a box, points on every capsule, sphere and cylinder inside glissade's
// capsules of the link that carries it).
#include "glissade/scene/mjcf_robot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "engine/test_robots.h"
#include "glissade/io/input_error.h"
#include "glissade/kinematics/kinematics.h"
#include "glissade/scene/robot_file.h"
#include "glissade/scene/scene.h"
#include "io/mesh_fixtures.h"
#include "test_directory.h"

namespace glissade {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

// A Panda-like arm: seven hinges (one with ref), a welded flange, a hand and two slide fingers.
// `angle` is the compiler's angle unit; the ranges are written in it.
std::string armMjcf(const std::string& angle) {
  const double u = angle == "degree" ? 180.0 / M_PI : 1.0;
  auto range = [u](double lo, double hi) {
    std::ostringstream text;
    text.precision(17);
    text << "range=\"" << lo * u << " " << hi * u << "\"";
    return text.str();
  };
  return R"(<mujoco model="mjcf_arm">
  <compiler angle=")" + angle + R"(" meshdir="meshes" autolimits="true"/>
  <default>
    <default class="arm">
      <joint damping="1" armature="0.1"/>
      <default class="visual"><geom type="mesh" contype="0" conaffinity="0" group="2"/></default>
      <default class="collision"><geom group="3" type="capsule"/></default>
    </default>
  </default>
  <asset>
    <mesh name="forearm_mm" file="forearm.stl" scale="0.001 0.001 0.001"/>
    <mesh name="shell" file="shell.stl"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1"/>
    <body name="link0" pos="0.1 -0.05 0.02" childclass="arm">
      <geom class="collision" type="cylinder" size="0.06 0.05"/>
      <body name="link1" pos="0 0 0.333">
        <joint name="joint1" axis="0 0 1" )" + range(-2.9, 2.9) + R"(/>
        <geom class="collision" size="0.06" fromto="0 0 -0.15 0 0 0"/>
        <geom class="visual" mesh="shell"/>
        <body name="link2" quat="0.7071068 -0.7071068 0 0">
          <joint name="joint2" axis="0 0 1" )" + range(-1.76, 1.76) + R"(/>
          <geom class="collision" type="box" size="0.05 0.04 0.07" pos="0 -0.05 0"/>
          <body name="link3" pos="0 -0.316 0" quat="0.7071068 0.7071068 0 0">
            <joint name="joint3" axis="0.3 0.2 1" ref="0.4" )" + range(-2.9, 2.9) + R"(/>
            <geom class="collision" type="sphere" size="0.06" pos="0.08 0 -0.03"/>
            <body name="link4" pos="0.0825 0 0" euler="1.5707963 0 0">
              <joint name="joint4" axis="0 0 1" pos="0.01 0.02 0" )" + range(-3.07, -0.07) + R"(/>
              <geom class="collision" type="mesh" mesh="forearm_mm"/>
              <body name="link5" pos="-0.0825 0.384 0" euler="-1.5707963 0 0">
                <joint name="joint5" axis="1 0 0"/>
                <geom class="collision" type="ellipsoid" size="0.05 0.04 0.12" pos="0 0 -0.1"/>
                <body name="link6" euler="1.5707963 0 0">
                  <joint name="joint6" axis="0 0 1" )" + range(-0.02, 3.75) + R"(/>
                  <geom class="collision" size="0.05 0.04" pos="0.04 0 0" euler="0 1.5707963 0"/>
                  <body name="link7" pos="0.088 0 0" euler="1.5707963 0 0">
                    <joint name="joint7" axis="0 1 0" )" + range(-2.9, 2.9) + R"(/>
                    <geom class="collision" size="0.04 0.02"/>
                    <body name="flange" pos="0 0 0.107">
                      <geom class="collision" type="box" size="0.03 0.03 0.01"/>
                      <body name="hand" quat="0.9238795 0 0 -0.3826834">
                        <geom class="collision" type="box" size="0.02 0.1 0.03" pos="0 0 0.03"/>
                        <body name="left_finger" pos="0 0 0.0584">
                          <joint name="finger_left" type="slide" axis="0 1 0" range="0 0.04"/>
                          <geom class="collision" type="box" size="0.01 0.01 0.025" pos="0 0.01 0.025"/>
                        </body>
                        <body name="right_finger" pos="0 0 0.0584">
                          <joint name="finger_right" type="slide" axis="0 -1 0" range="0 0.04"/>
                          <geom class="collision" type="box" size="0.01 0.01 0.025" pos="0 -0.01 0.025"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="actuator1" joint="joint1" gear="2" forcerange="-43.5 43.5"/>
    <motor name="actuator4" joint="joint4" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
)";
}

class MjcfRobotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::freshTestDirectory();
    std::filesystem::create_directories(dir_ + "/meshes");
    // a forearm shell as a triangle soup in millimetres, a visual shell (ignored) in metres
    std::ofstream(dir_ + "/meshes/forearm.stl", std::ios::binary)
        << testing::binaryStlBytes(testing::torusMesh(60, 25, 24, 10));
    std::ofstream(dir_ + "/meshes/shell.stl", std::ios::binary)
        << testing::binaryStlBytes(testing::torusMesh(0.5, 0.3, 12, 6));
  }

  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    return path;
  }

  // loadRobotFile's error for the file at `path` with tip body `tip`, or "loaded".
  static std::string errorOf(const std::string& path, const std::string& tip) {
    UrdfOptions options;
    options.tip_link = tip;
    try {
      loadRobotFile(path, options);
    } catch (const InputError& e) {
      return e.what();
    }
    return "loaded";
  }

  std::string dir_;
};

using MjModelPtr = std::unique_ptr<mjModel, void (*)(mjModel*)>;
using MjDataPtr = std::unique_ptr<mjData, void (*)(mjData*)>;

MjModelPtr compileWithMujoco(const std::string& path) {
  char error[1024] = "";
  MjModelPtr m(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)), mj_deleteModel);
  EXPECT_NE(m, nullptr) << error;
  return m;
}

Isometry3d mujocoBodyPose(const mjData& d, int b) {
  Isometry3d X = Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = d.xmat[9 * b + 3 * r + c];
    X.translation()[r] = d.xpos[3 * b + r];
  }
  return X;
}

Isometry3d mujocoGeomPose(const mjData& d, int g) {
  Isometry3d X = Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = d.geom_xmat[9 * g + 3 * r + c];
    X.translation()[r] = d.geom_xpos[3 * g + r];
  }
  return X;
}

// How far p lies outside the union of `link`'s capsules at its pose X_W_L (<= 0: inside).
double outsideLinkCapsules(const LinkModel& link, const Isometry3d& X_W_L, const Vector3d& p_W) {
  double best = INFINITY;
  for (const CapsuleModel& c : link.capsules) {
    const Vector3d a = X_W_L * c.p_L_a, b = X_W_L * c.p_L_b;
    const Vector3d ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p_W - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p_W - (a + t * ab)).norm() - c.radius);
  }
  return best;
}

// Points that a collision geom's surface passes through, in the geom's frame: its mesh's
// vertices, a box's corners, or points spread over a sphere, capsule, cylinder or ellipsoid.
std::vector<Vector3d> mujocoGeomSurface(const mjModel& m, int g, std::mt19937* rng) {
  const mjtNum* s = m.geom_size + 3 * g;
  std::vector<Vector3d> points;
  std::normal_distribution<double> normal;
  auto direction = [&] { return Vector3d(normal(*rng), normal(*rng), normal(*rng)).normalized(); };
  switch (m.geom_type[g]) {
    case mjGEOM_MESH: {
      const int mesh = m.geom_dataid[g];
      for (int v = 0; v < m.mesh_vertnum[mesh]; ++v) {
        const float* p = m.mesh_vert + 3 * (m.mesh_vertadr[mesh] + v);
        points.emplace_back(p[0], p[1], p[2]);
      }
      break;
    }
    case mjGEOM_BOX:
      for (int k = 0; k < 8; ++k) points.emplace_back(k & 1 ? s[0] : -s[0], k & 2 ? s[1] : -s[1], k & 4 ? s[2] : -s[2]);
      break;
    case mjGEOM_SPHERE:
      for (int k = 0; k < 200; ++k) points.push_back(s[0] * direction());
      break;
    case mjGEOM_ELLIPSOID:
      for (int k = 0; k < 200; ++k) points.push_back(direction().cwiseProduct(Vector3d(s[0], s[1], s[2])));
      break;
    case mjGEOM_CAPSULE:
      for (int k = 0; k < 200; ++k) points.push_back(Vector3d(0, 0, k % 2 ? s[1] : -s[1]) + s[0] * direction());
      break;
    case mjGEOM_CYLINDER:
      for (int k = 0; k < 200; ++k) {
        const double a = 2 * M_PI * k / 200;
        points.emplace_back(s[0] * std::cos(a), s[0] * std::sin(a), k % 2 ? s[1] : -s[1]);
      }
      break;
    default:
      ADD_FAILURE() << "geom type " << m.geom_type[g];
  }
  return points;
}

TEST_F(MjcfRobotTest, TheChainMatchesMujocosOwnKinematicsInRadiansAndDegrees) {
  for (const std::string angle : {"radian", "degree"}) {
    SCOPED_TRACE(angle);
    const std::string path = write("arm_" + angle + ".xml", armMjcf(angle));
    UrdfOptions options;
    options.tip_link = "hand";
    const RobotModel robot = loadRobotFile(path, options);
    ASSERT_EQ(robot.dof(), 7);
    EXPECT_EQ(robot.name, "mjcf_arm");
    EXPECT_EQ(robot.links[0].name, "link1");
    EXPECT_EQ(robot.joints[6].name, "joint7");
    // the ranges in radians whatever the file's unit; joint5 has none: continuous
    EXPECT_NEAR(robot.joints[1].q_max, 1.76, 1e-9);
    EXPECT_NEAR(robot.joints[3].q_min, -3.07, 1e-9);
    EXPECT_TRUE(robot.joints[4].continuous);
    // the actuator's force range times its gear; elsewhere the default
    EXPECT_DOUBLE_EQ(robot.joints[0].torque_max, 87.0);
    EXPECT_DOUBLE_EQ(robot.joints[3].torque_max, UrdfOptions{}.default_torque_limit);
    EXPECT_DOUBLE_EQ(robot.joints[0].qd_max, UrdfOptions{}.default_speed_limit);

    const MjModelPtr m = compileWithMujoco(path);
    ASSERT_NE(m, nullptr);
    MjDataPtr d(mj_makeData(m.get()), mj_deleteData);
    const int hand = mj_name2id(m.get(), mjOBJ_BODY, "hand");
    KinematicsData data(robot);
    std::mt19937 rng(7);
    for (int trial = 0; trial < 200; ++trial) {
      const VectorQ q = testing::randomConfiguration(robot, &rng);
      mju_copy(d->qpos, m->qpos0, m->nq);
      for (int i = 0; i < 7; ++i) {
        const int j = mj_name2id(m.get(), mjOBJ_JOINT, robot.joints[i].name.c_str());
        d->qpos[m->jnt_qposadr[j]] = q[i];
      }
      mj_kinematics(m.get(), d.get());
      forwardKinematics(robot, q, &data);
      const Isometry3d X_W_hand = mujocoBodyPose(*d, hand);
      ASSERT_LT((data.X_W_E.translation() - X_W_hand.translation()).norm(), 1e-9) << "trial " << trial;
      ASSERT_LT((data.X_W_E.linear() - X_W_hand.linear()).norm(), 1e-9) << "trial " << trial;
      // every link frame's origin lies on MuJoCo's joint axis through its anchor
      for (int i = 0; i < 7; ++i) {
        const int j = mj_name2id(m.get(), mjOBJ_JOINT, robot.joints[i].name.c_str());
        const Vector3d anchor(d->xanchor[3 * j], d->xanchor[3 * j + 1], d->xanchor[3 * j + 2]);
        const Vector3d axis(d->xaxis[3 * j], d->xaxis[3 * j + 1], d->xaxis[3 * j + 2]);
        EXPECT_LT((data.X_W_L[i].translation() - anchor).norm(), 1e-9) << robot.joints[i].name;
        EXPECT_LT((data.X_W_L[i].linear().col(2) - axis).norm(), 1e-9) << robot.joints[i].name;
      }
    }
  }
}

// The arm with `equality` (MJCF's <equality> elements) before its actuators.
std::string withEquality(const std::string& mjcf, const std::string& equality) {
  std::string text = mjcf;
  text.insert(text.find("  <actuator>"), "  <equality>\n    " + equality + "\n  </equality>\n");
  return text;
}

// A joint equality in the chain is a coupled joint: joint6 = 0.3 - 0.5 (joint3 - 0.4) (the
// leader's ref 0.4 its qpos0), and joint3 - 0.4 = 0.2 + 0.5 joint5 (the follower's ref, and a
// continuous leader that its follower's range limits). Checked against MuJoCo: at glissade's
// coupling MuJoCo's own equality residual is zero, and its kinematics there is glissade's.
TEST_F(MjcfRobotTest, AJointEqualityInTheChainIsACoupledJointAsMujocoDefinesIt) {
  struct Case {
    std::string equality, follower, leader;
    int leader_index;              // among the independent joints
    double leader_min, leader_max;  // its limits, the follower's folded in
  };
  const std::vector<Case> cases = {
      {R"(<joint joint1="joint6" joint2="joint3" polycoef="0.3 -0.5 0 0 0"/>)", "joint6", "joint3", 2, -2.9, 1.04},
      {R"(<joint joint1="joint3" joint2="joint5" polycoef="0.2 0.5 0 0 0"/>)", "joint3", "joint5", 3, -7.0, 4.6}};
  UrdfOptions options;
  options.tip_link = "hand";
  for (const Case& k : cases) {
    SCOPED_TRACE(k.follower);
    const std::string path = write("coupled_" + k.follower + ".xml", withEquality(armMjcf("radian"), k.equality));
    const RobotModel robot = loadRobotFile(path, options);
    ASSERT_EQ(robot.dof(), 6);
    ASSERT_EQ(robot.coupled.size(), 1u);
    const CoupledJointModel& c = robot.coupled[0];
    EXPECT_EQ(c.joint.name, k.follower);
    ASSERT_EQ(c.leader, k.leader_index);
    EXPECT_EQ(robot.joints[c.leader].name, k.leader);
    EXPECT_EQ(robot.links[6].name, "link" + k.follower.substr(5));
    EXPECT_FALSE(robot.joints[c.leader].continuous);
    EXPECT_NEAR(robot.joints[c.leader].q_min, k.leader_min, 1e-9);
    EXPECT_NEAR(robot.joints[c.leader].q_max, k.leader_max, 1e-9);

    const MjModelPtr m = compileWithMujoco(path);
    ASSERT_NE(m, nullptr);
    MjDataPtr d(mj_makeData(m.get()), mj_deleteData);
    const int hand = mj_name2id(m.get(), mjOBJ_BODY, "hand");
    const int follower = mj_name2id(m.get(), mjOBJ_JOINT, k.follower.c_str());
    KinematicsData data(robot);
    std::mt19937 rng(8);
    // MuJoCo's residual of the equality at glissade's coupling (the follower moved by `shift`)
    auto residual = [&](const VectorQ& q, double shift) {
      mju_copy(d->qpos, m->qpos0, m->nq);
      for (int i = 0; i < robot.dof(); ++i) {
        d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, robot.joints[i].name.c_str())]] = q[i];
      }
      d->qpos[m->jnt_qposadr[follower]] = m->qpos0[m->jnt_qposadr[follower]] + jointAngle(c.joint, q[c.leader]) + shift;
      mj_forward(m.get(), d.get());
      double worst = 0.0;
      int rows = 0;
      for (int r = 0; r < d->nefc; ++r) {
        if (d->efc_type[r] != mjCNSTR_EQUALITY) continue;
        worst = std::max(worst, std::abs(d->efc_pos[r]));
        ++rows;
      }
      EXPECT_EQ(rows, 1);
      return worst;
    };
    for (int trial = 0; trial < 200; ++trial) {
      const VectorQ q = testing::randomConfiguration(robot, &rng);
      ASSERT_LT(residual(q, 0.0), 1e-12) << "trial " << trial;
      forwardKinematics(robot, q, &data);
      const Isometry3d X_W_hand = mujocoBodyPose(*d, hand);
      ASSERT_LT((data.X_W_E.translation() - X_W_hand.translation()).norm(), 1e-9) << "trial " << trial;
      ASSERT_LT((data.X_W_E.linear() - X_W_hand.linear()).norm(), 1e-9) << "trial " << trial;
      const Vector3d anchor(d->xanchor[3 * follower], d->xanchor[3 * follower + 1], d->xanchor[3 * follower + 2]);
      const Vector3d axis(d->xaxis[3 * follower], d->xaxis[3 * follower + 1], d->xaxis[3 * follower + 2]);
      EXPECT_LT((data.X_W_L[6].translation() - anchor).norm(), 1e-9);
      EXPECT_LT((data.X_W_L[6].linear().col(2) - axis).norm(), 1e-9);
    }
    // and the residual does see a follower off its coupling
    EXPECT_GT(residual(testing::randomConfiguration(robot, &rng), 0.01), 0.009);
  }

  // what is refused: a coupling that is not linear, a chain joint following a finger
  const std::string quadratic =
      write("quadratic.xml", withEquality(armMjcf("radian"), R"(<joint joint1="joint6" joint2="joint3" polycoef="0 1 0.5 0 0"/>)"));
  const std::string nonlinear = errorOf(quadratic, "hand");
  EXPECT_NE(nonlinear.find(quadratic + ":"), std::string::npos) << nonlinear;
  EXPECT_NE(nonlinear.find("joint joint6: equality polycoef: 0 1 0.5 0 0: expected a linear coupling"),
            std::string::npos) << nonlinear;
  const std::string finger =
      write("finger.xml", withEquality(armMjcf("radian"), R"(<joint joint1="joint7" joint2="finger_left"/>)"));
  const std::string off_chain = errorOf(finger, "hand");
  EXPECT_NE(off_chain.find("joint joint7: equality: joint7 follows finger_left: expected a joint "
                           "equality between two joints of the chain"),
            std::string::npos) << off_chain;
}

TEST_F(MjcfRobotTest, EveryCollisionGeomIsInsideTheCapsulesOfTheLinkThatCarriesIt) {
  const std::string path = write("arm.xml", armMjcf("radian"));
  UrdfOptions options;
  options.tip_link = "hand";
  options.joint_positions = {{"finger_left", 0.03}};  // the right finger at 0
  const RobotModel robot = loadRobotFile(path, options);
  ASSERT_EQ(robot.dof(), 7);
  const MjModelPtr m = compileWithMujoco(path);
  ASSERT_NE(m, nullptr);
  MjDataPtr d(mj_makeData(m.get()), mj_deleteData);
  // the link of each body: its own if it is a joint's, else its parent's (the flange, the hand
  // and the fingers ride on link7)
  std::map<std::string, int> link_index;
  for (int i = 0; i < robot.dof(); ++i) link_index[robot.links[i].name] = i;
  auto linkOf = [&](int b) {
    for (; b > 0; b = m->body_parentid[b]) {
      const auto found = link_index.find(mj_id2name(m.get(), mjOBJ_BODY, b));
      if (found != link_index.end()) return found->second;
    }
    return -1;
  };
  KinematicsData data(robot);
  std::mt19937 rng(11);
  int checked = 0, meshes = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const VectorQ q = testing::randomConfiguration(robot, &rng);
    mju_copy(d->qpos, m->qpos0, m->nq);
    for (int i = 0; i < 7; ++i) {
      d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, robot.joints[i].name.c_str())]] = q[i];
    }
    d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "finger_left")]] = 0.03;
    d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "finger_right")]] = 0.0;
    mj_kinematics(m.get(), d.get());
    forwardKinematics(robot, q, &data);
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;  // visual
      const int link = linkOf(m->geom_bodyid[g]);
      if (link < 0) continue;  // the floor and link0 are the base's
      const Isometry3d X_W_G = mujocoGeomPose(*d, g);
      for (const Vector3d& p_G : mujocoGeomSurface(*m, g, &rng)) {
        ASSERT_LE(outsideLinkCapsules(robot.links[link], data.X_W_L[link], X_W_G * p_G), 1e-9)
            << "geom " << g << " of body " << mj_id2name(m.get(), mjOBJ_BODY, m->geom_bodyid[g]);
        ++checked;
      }
      meshes += m->geom_type[g] == mjGEOM_MESH;
    }
  }
  EXPECT_GT(checked, 10000);
  EXPECT_EQ(meshes, 20);
  // the forearm mesh, 60 mm + 25 mm about its centre, is a few capsules of centimetres
  ASSERT_FALSE(robot.links[3].capsules.empty());
  for (const CapsuleModel& c : robot.links[3].capsules) EXPECT_LT(c.radius, 0.1);
  // the carried fingers' mass is the hand's link's: link7's mass is the sum of its bodies
  double carried = 0;
  for (const char* b : {"link7", "flange", "hand", "left_finger", "right_finger"}) {
    carried += m->body_mass[mj_name2id(m.get(), mjOBJ_BODY, b)];
  }
  EXPECT_NEAR(robot.links[6].mass, carried, 1e-12);
}

TEST_F(MjcfRobotTest, AGripperArmNamesItsLeavesAndATipOnAFingerTakesItsSlide) {
  const std::string path = write("arm.xml", armMjcf("radian"));
  try {
    loadRobotFile(path, UrdfOptions{});
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": tip: (missing): expected a tip body (--tip BODY, or tip: in a scene's "
                                         "robot), since the tree below world has the leaves left_finger, right_finger"),
              std::string::npos) << e.what();
  }
  UrdfOptions finger;
  finger.tip_link = "left_finger";
  const RobotModel robot = loadRobotFile(path, finger);
  ASSERT_EQ(robot.dof(), 8);
  EXPECT_EQ(robot.joints[7].type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(robot.joints[7].q_max, 0.04);
  EXPECT_DOUBLE_EQ(robot.joints[7].qd_max, UrdfOptions{}.default_linear_speed_limit);
  // the slide's Jacobian column is its axis (the finger's y in the world)
  KinematicsData data(robot);
  VectorQ q = VectorQ::Zero(8);
  q[3] = -1.5;
  q[5] = 1.5;
  q[7] = 0.02;
  forwardKinematics(robot, q, &data);
  MatrixTQ J;
  endEffectorJacobian(robot, data, &J);
  EXPECT_LT((J.col(7).head<3>() - data.X_W_L[7].linear().col(2)).norm(), 1e-12);
  EXPECT_LT(J.col(7).tail<3>().norm(), 1e-12);
}

TEST_F(MjcfRobotTest, BadModelsAreClearErrorsNamingTheFile) {
  auto message = [&](const std::string& name, const std::string& text, const std::string& tip) {
    return errorOf(write(name, text), tip);
  };
  // not well-formed: MuJoCo's own reason, with the file
  const std::string broken = message("broken.xml", "<mujoco><worldbody><body name=\"a\"></worldbody></mujoco>", "a");
  EXPECT_NE(broken.find("broken.xml: file: "), std::string::npos) << broken;
  EXPECT_NE(broken.find("expected an MJCF model that MuJoCo"), std::string::npos) << broken;
  // a mesh file that is not one: MuJoCo's reason on one line, with the mesh's element
  std::ofstream(dir_ + "/meshes/garbage.stl", std::ios::binary) << "garbage";
  std::string garbage_model = armMjcf("radian");
  garbage_model.replace(garbage_model.find("forearm.stl"), 11, "garbage.stl");
  const std::string garbage = message("garbage.xml", garbage_model, "hand");
  EXPECT_NE(garbage.find("garbage.xml: file: "), std::string::npos) << garbage;
  EXPECT_NE(garbage.find("garbage.stl"), std::string::npos) << garbage;
  EXPECT_EQ(garbage.find('\n'), std::string::npos) << garbage;
  // a ball joint in the chain, with its line
  const std::string ball = message("ball.xml", R"(<mujoco>
  <worldbody>
    <body name="a">
      <joint name="shoulder" type="ball"/>
      <geom size="0.05"/>
    </body>
  </worldbody>
</mujoco>
)", "a");
  EXPECT_NE(ball.find("ball.xml:4: joint shoulder: type: ball: expected hinge or slide"), std::string::npos) << ball;
  // two joints in one body
  const std::string two = message("two.xml", R"(<mujoco>
  <worldbody>
    <body name="a">
      <joint name="j1" axis="0 0 1"/>
      <joint name="j2" axis="0 1 0"/>
      <geom size="0.05"/>
    </body>
  </worldbody>
</mujoco>
)", "a");
  EXPECT_NE(two.find("two.xml:3: body a: joints: 2: expected at most one joint per body"), std::string::npos) << two;
  // a slide without a range
  const std::string slide = message("slide.xml", R"(<mujoco>
  <worldbody>
    <body name="a">
      <joint name="lift" type="slide" axis="0 0 1"/>
      <geom size="0.05"/>
    </body>
  </worldbody>
</mujoco>
)", "a");
  EXPECT_NE(slide.find("slide.xml:4: joint lift: range: (missing): expected limits for a slide joint"), std::string::npos) << slide;
  // an unknown tip lists the bodies
  const std::string unknown = message("unknown.xml", armMjcf("radian"), "gripper");
  EXPECT_NE(unknown.find("tip: gripper: expected a body of the model (world, link0, link1"), std::string::npos) << unknown;
  // a mesh in millimetres without its scale: the radius, and the advice
  std::string unscaled = armMjcf("radian");
  unscaled.replace(unscaled.find(" scale=\"0.001 0.001 0.001\""), 26, "");
  const std::string mm = message("unscaled.xml", unscaled, "hand");
  EXPECT_NE(mm.find("body link4: geom "), std::string::npos) << mm;
  EXPECT_NE(mm.find("a mesh in millimetres needs scale=\"0.001 0.001 0.001\" on its <mesh>"), std::string::npos) << mm;
}

TEST_F(MjcfRobotTest, ASceneTakesAnMjcfRobotWithItsTipAndFingerPositions) {
  write("arm.xml", armMjcf("radian"));
  const std::string scene = write("arm.yaml", R"(name: mjcf arm
robot: {file: arm.xml, tip: hand, joints: {finger_left: 0.04}}
start: [0, 0.3, 0, -1.5, 0, 1.8, 0]
)");
  const Scene s = loadScene(scene);
  EXPECT_EQ(s.robot.dof(), 7);
  EXPECT_EQ(s.robot.name, "mjcf_arm");
  // a point between the open left finger's pads (0.055 m along the hand's y, 0.083 m out) is in
  // link7's capsules with the finger open, and outside them with it closed
  UrdfOptions closed;
  closed.tip_link = "hand";
  const RobotModel shut = loadRobotFile(dir_ + "/arm.xml", closed);
  KinematicsData data(s.robot);
  forwardKinematics(s.robot, s.q_start, &data);
  const Vector3d p_W = data.X_W_E * Vector3d(0, 0.055, 0.0834);
  EXPECT_LT(outsideLinkCapsules(s.robot.links[6], data.X_W_L[6], p_W), 0.0);
  EXPECT_GT(outsideLinkCapsules(shut.links[6], data.X_W_L[6], p_W), 0.0);
  // a finger position outside its range names the joint and the range
  const std::string wide = write("wide.yaml", R"(name: mjcf arm
robot: {file: arm.xml, tip: hand, joints: {finger_left: 0.1}}
start: [0, 0.3, 0, -1.5, 0, 1.8, 0]
)");
  try {
    loadScene(wide);
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("joint finger_left: position: 0.1: expected a position within its range [0, 0.04]"),
              std::string::npos) << e.what();
  }
}

TEST_F(MjcfRobotTest, AUrdfInAnXmlFileIsStillAUrdf) {
  EXPECT_FALSE(isMjcfFile(std::string(GLISSADE_TEST_ASSET_DIR) + "/robots/ur5.urdf"));
  EXPECT_FALSE(isMjcfFile(dir_ + "/missing.xml"));
  EXPECT_TRUE(isMjcfFile(write("commented.xml", "<?xml version=\"1.0\"?>\n<!-- an arm -->\n<mujoco model=\"m\">\n</mujoco>\n")));
  std::ifstream in(std::string(GLISSADE_TEST_ASSET_DIR) + "/robots/ur5.urdf");
  std::stringstream urdf;
  urdf << in.rdbuf();
  const std::string path = write("ur5.xml", urdf.str());
  EXPECT_EQ(loadRobotFile(path).dof(), 6);
}

}  // namespace
}  // namespace glissade
