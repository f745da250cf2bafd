// URDF robots: the UR5 URDF is ur5.yaml; any axis, fixed joint and rpy origin converts exactly;
// collision capsules contain their primitives; every mistake names the file and the element.
#include "glissade/scene/urdf_robot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

#include "engine/test_robots.h"
#include "glissade/io/input_error.h"
#include "glissade/io/mesh_file.h"
#include "glissade/scene/robot_file.h"

namespace glissade {
namespace {

// A directory of its own for every test (ctest runs tests in parallel), removed afterwards.
class UrdfRobotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("glissade_urdf_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Writes `text` to NAME in the test's directory and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  // The message of the InputError that loading `path` raises (empty if it loads).
  static std::string errorOf(const std::string& path, const UrdfOptions& options = {}) {
    try {
      loadUrdfRobot(path, options);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  std::filesystem::path dir_;
};

// (appended: GCC 12 warns falsely, -Warray-bounds, about the inlined copy of `string + literal`)
std::string assetPath(const std::string& file) {
  std::string path = GLISSADE_TEST_ASSET_DIR;
  path.append("/robots/").append(file);
  return path;
}

// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpyMatrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d pose(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rpyMatrix(rpy);
  X.translation() = xyz;
  return X;
}

std::string triple(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(17);
  s << v.x() << " " << v.y() << " " << v.z();
  return s.str();
}

double maxDifference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

// Distance from p to the segment [a, b].
double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// One joint of a test chain and the link it carries, written out as URDF by chainUrdf.
struct TestJoint {
  std::string type;          // revolute, continuous or fixed
  Eigen::Vector3d xyz, rpy;  // origin in the parent link [m, rad]
  Eigen::Vector3d axis;      // in the joint frame (any length)
  double mass;               // child link [kg]
  Eigen::Vector3d com_xyz, com_rpy;  // inertial origin [m, rad]
  double ixx, iyy, izz, ixy, ixz, iyz;  // about the CoM, inertial axes [kg m^2]
};

// Links l0 (the root) .. lN; joint i connects l(i) to l(i+1).
std::string chainUrdf(const std::vector<TestJoint>& joints) {
  std::ostringstream s;
  s.precision(17);
  s << "<robot name=\"chain\">\n  <link name=\"l0\"/>\n";
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const TestJoint& j = joints[i];
    s << "  <joint name=\"j" << i << "\" type=\"" << j.type << "\">\n"
      << "    <parent link=\"l" << i << "\"/><child link=\"l" << i + 1 << "\"/>\n"
      << "    <origin xyz=\"" << triple(j.xyz) << "\" rpy=\"" << triple(j.rpy) << "\"/>\n";
    if (j.type != "fixed") s << "    <axis xyz=\"" << triple(j.axis) << "\"/>\n";
    if (j.type == "revolute") s << "    <limit lower=\"-2\" upper=\"2.5\" velocity=\"1.5\" effort=\"20\"/>\n";
    s << "  </joint>\n  <link name=\"l" << i + 1 << "\">\n"
      << "    <inertial><origin xyz=\"" << triple(j.com_xyz) << "\" rpy=\"" << triple(j.com_rpy)
      << "\"/><mass value=\"" << j.mass << "\"/>\n"
      << "      <inertia ixx=\"" << j.ixx << "\" iyy=\"" << j.iyy << "\" izz=\"" << j.izz
      << "\" ixy=\"" << j.ixy << "\" ixz=\"" << j.ixz << "\" iyz=\"" << j.iyz << "\"/>\n"
      << "    </inertial>\n  </link>\n";
  }
  s << "</robot>\n";
  return s.str();
}

// Axes x, y, -z, a skewed one; fixed joints between them and at the end; rpy everywhere.
std::vector<TestJoint> skewedChain() {
  using V = Eigen::Vector3d;
  return {
      {"revolute", V(0.1, 0.2, 0.3), V(0.1, 0.2, 0.3), V(1, 0, 0), 2.0, V(0.01, 0.02, 0.1),
       V(0.3, -0.1, 0.7), 0.02, 0.03, 0.04, 0.001, -0.002, 0.003},
      {"fixed", V(0.05, 0, 0.02), V(0.3, -0.2, 0.5), V(0, 0, 0), 0.5, V(0.0, 0.05, 0.0),
       V(-0.4, 0.2, 0.1), 0.004, 0.005, 0.006, 0.0, 0.0005, 0.0},
      {"revolute", V(0, 0.3, 0), V(-0.5, 0.4, 1.2), V(0, 1, 0), 1.5, V(0.1, 0, 0),
       V(0, 0, 0), 0.01, 0.02, 0.025, 0, 0, 0},
      {"continuous", V(0.25, -0.05, 0.1), V(1.0, 0.0, -0.3), V(0, 0, -1), 1.2, V(0, 0.03, 0.08),
       V(0.2, 0.2, 0.2), 0.015, 0.012, 0.01, 0.001, 0.001, -0.001},
      {"revolute", V(0, 0, 0.2), V(0.2, 0.3, -0.4), V(0.3, -0.5, 0.8), 1.0, V(0.02, -0.01, 0.05),
       V(1.2, -0.7, 0.4), 0.006, 0.008, 0.009, 0.0004, 0.0, 0.0002},
      {"fixed", V(0.01, 0.02, 0.03), V(0.0, 0.5, 0.0), V(0, 0, 0), 0.0, V(0, 0, 0), V(0, 0, 0),
       0, 0, 0, 0, 0, 0},
      {"revolute", V(0.1, 0, 0), V(0, -1.5707963267948966, 0), V(0, 0, 1), 0.8, V(0, 0, 0.04),
       V(0, 0, 0), 0.003, 0.003, 0.002, 0, 0, 0},
      {"revolute", V(0, 0.08, 0.02), V(0.7, 0.1, 0), V(-1, 0, 0), 0.4, V(0.01, 0, 0.02),
       V(0.5, 0.5, 0.5), 0.001, 0.002, 0.0015, 0, 0, 0},
      {"fixed", V(0, 0, 0.05), V(0.1, -0.2, 0.3), V(0, 0, 0), 0.0, V(0, 0, 0), V(0, 0, 0),
       0, 0, 0, 0, 0, 0},
  };
}

// The world poses of the URDF frames l1..lN at q, composed directly from the chain.
std::vector<Eigen::Isometry3d> urdfFrames(const std::vector<TestJoint>& chain, const VectorQ& q) {
  std::vector<Eigen::Isometry3d> X_W_l;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  int k = 0;
  for (const TestJoint& j : chain) {
    X = X * pose(j.xyz, j.rpy);
    if (j.type != "fixed") X = X * Eigen::AngleAxisd(q[k++], j.axis.normalized());
    X_W_l.push_back(X);
  }
  return X_W_l;
}

// A link's mass part in the world: mass, CoM and inertia about it, world axes.
struct WorldInertia {
  double mass = 0;
  Eigen::Vector3d p_W_com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_W = Eigen::Matrix3d::Zero();
};

WorldInertia urdfWorldInertia(const TestJoint& j, const Eigen::Isometry3d& X_W_l) {
  Eigen::Matrix3d I;
  I << j.ixx, j.ixy, j.ixz, j.ixy, j.iyy, j.iyz, j.ixz, j.iyz, j.izz;
  const Eigen::Isometry3d X_W_I = X_W_l * pose(j.com_xyz, j.com_rpy);
  return {j.mass, X_W_I.translation(), X_W_I.linear() * I * X_W_I.linear().transpose()};
}

// Two parts of one rigid body combined (parallel axes).
WorldInertia combined(const WorldInertia& a, const WorldInertia& b) {
  WorldInertia c;
  c.mass = a.mass + b.mass;
  c.p_W_com = (a.mass * a.p_W_com + b.mass * b.p_W_com) / c.mass;
  for (const WorldInertia* p : {&a, &b}) {
    const Eigen::Vector3d d = p->p_W_com - c.p_W_com;
    c.I_W += p->I_W + p->mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return c;
}

TEST_F(UrdfRobotTest, Ur5UrdfIsUr5Yaml) {
  const RobotModel yaml = testing::loadAssetRobot("ur5");
  const RobotModel urdf = loadUrdfRobot(assetPath("ur5.urdf"));
  ASSERT_EQ(urdf.dof(), yaml.dof());
  EXPECT_EQ(urdf.name, "ur5");
  EXPECT_EQ(urdf.task_space, TaskSpace::kTwist);
  EXPECT_TRUE(urdf.singularities.empty());
  for (int i = 0; i < yaml.dof(); ++i) {
    const JointModel& a = yaml.joints[i];
    const JointModel& b = urdf.joints[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.continuous, b.continuous);
    EXPECT_DOUBLE_EQ(a.q_min, b.q_min);
    EXPECT_DOUBLE_EQ(a.q_max, b.q_max);
    EXPECT_DOUBLE_EQ(a.qd_max, b.qd_max);
    EXPECT_DOUBLE_EQ(a.torque_max, b.torque_max);
    const LinkModel& la = yaml.links[i];
    const LinkModel& lb = urdf.links[i];
    EXPECT_EQ(la.name, lb.name);
    EXPECT_DOUBLE_EQ(la.mass, lb.mass);
    EXPECT_LE((la.p_L_com - lb.p_L_com).norm(), 1e-12) << la.name;
    EXPECT_LE((la.I_com - lb.I_com).cwiseAbs().maxCoeff(), 1e-12) << la.name;
    // the cylinders turn back into the yaml's capsules
    ASSERT_EQ(la.capsules.size(), lb.capsules.size()) << la.name;
    for (std::size_t k = 0; k < la.capsules.size(); ++k) {
      EXPECT_LE((la.capsules[k].p_L_a - lb.capsules[k].p_L_a).norm(), 1e-12) << la.name << k;
      EXPECT_LE((la.capsules[k].p_L_b - lb.capsules[k].p_L_b).norm(), 1e-12) << la.name << k;
      EXPECT_DOUBLE_EQ(la.capsules[k].radius, lb.capsules[k].radius);
    }
  }

  // forward kinematics and Jacobian at random configurations
  std::mt19937 rng(42);
  KinematicsData da(yaml), db(urdf);
  MatrixTQ Ja, Jb;
  for (int trial = 0; trial < 1000; ++trial) {
    const VectorQ q = testing::randomConfiguration(yaml, &rng);
    forwardKinematics(yaml, q, &da);
    forwardKinematics(urdf, q, &db);
    for (int i = 0; i < yaml.dof(); ++i) {
      ASSERT_LE(maxDifference(da.X_W_L[i], db.X_W_L[i]), 1e-9) << "link " << i << " trial " << trial;
    }
    ASSERT_LE(maxDifference(da.X_W_E, db.X_W_E), 1e-9) << trial;
    endEffectorJacobian(yaml, da, &Ja);
    endEffectorJacobian(urdf, db, &Jb);
    ASSERT_LE((Ja - Jb).cwiseAbs().maxCoeff(), 1e-9) << trial;
  }
}

TEST_F(UrdfRobotTest, AnyAxisFixedJointsAndRpyConvertExactly) {
  const std::vector<TestJoint> chain = skewedChain();
  const RobotModel robot = loadUrdfRobot(write("chain.urdf", chainUrdf(chain)));
  ASSERT_EQ(robot.dof(), 6);
  EXPECT_TRUE(robot.joints[2].continuous);
  EXPECT_DOUBLE_EQ(robot.joints[0].q_min, -2.0);
  EXPECT_DOUBLE_EQ(robot.joints[0].q_max, 2.5);
  EXPECT_DOUBLE_EQ(robot.joints[0].qd_max, 1.5);
  EXPECT_DOUBLE_EQ(robot.joints[0].torque_max, 20.0);
  // a continuous joint without <limit> gets the defaults
  EXPECT_DOUBLE_EQ(robot.joints[2].qd_max, UrdfOptions{}.default_speed_limit);
  EXPECT_DOUBLE_EQ(robot.joints[2].torque_max, UrdfOptions{}.default_torque_limit);

  // chain index of the URDF joint behind every glissade joint
  std::vector<int> moving;
  for (int c = 0; c < static_cast<int>(chain.size()); ++c) {
    if (chain[c].type != "fixed") moving.push_back(c);
  }
  std::mt19937 rng(42);
  KinematicsData data(robot);
  for (int trial = 0; trial < 200; ++trial) {
    const VectorQ q = testing::randomConfiguration(robot, &rng);
    forwardKinematics(robot, q, &data);
    const std::vector<Eigen::Isometry3d> X_W_l = urdfFrames(chain, q);
    ASSERT_LE(maxDifference(data.X_W_E, X_W_l.back()), 1e-12) << trial;
    for (int i = 0; i < robot.dof(); ++i) {
      // glissade's link frame: the URDF child frame's origin, z along the URDF axis
      const Eigen::Isometry3d& X_W_u = X_W_l[moving[i]];
      const Eigen::Vector3d axis_W = X_W_u.linear() * chain[moving[i]].axis.normalized();
      ASSERT_LE((data.X_W_L[i].translation() - X_W_u.translation()).norm(), 1e-12) << i;
      ASSERT_LE((data.X_W_L[i].linear().col(2) - axis_W).norm(), 1e-12) << i;
    }
    // world inertia and CoM of every link; the first carries its fixed child l2 as well
    for (int i = 0; i < robot.dof(); ++i) {
      WorldInertia expected = urdfWorldInertia(chain[moving[i]], X_W_l[moving[i]]);
      if (i == 0) expected = combined(expected, urdfWorldInertia(chain[1], X_W_l[1]));
      const LinkModel& link = robot.links[i];
      const Eigen::Matrix3d& R = data.X_W_L[i].linear();
      ASSERT_NEAR(link.mass, expected.mass, 1e-12) << i;
      ASSERT_LE((data.X_W_L[i] * link.p_L_com - expected.p_W_com).norm(), 1e-12) << i;
      ASSERT_LE((R * link.I_com * R.transpose() - expected.I_W).cwiseAbs().maxCoeff(), 1e-12) << i;
    }
  }
}

// Three joints about x, y, z (task: translation), with one collision primitive each on l1..l3.
std::string primitivesUrdf(const std::string& cylinder, const std::string& sphere,
                           const std::string& box) {
  return R"(<robot name="prims">
  <link name="base"/>
  <joint name="a" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0.2 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="10"/></joint>
  <link name="l1"><collision><origin xyz="0.1 0.02 -0.03" rpy="0.4 -0.3 0.9"/>
    <geometry>)" + cylinder + R"(</geometry></collision></link>
  <joint name="b" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.3 0 0" rpy="0 0.5 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="10"/></joint>
  <link name="l2"><collision><origin xyz="0.05 -0.04 0.2" rpy="0 0 0"/>
    <geometry>)" + sphere + R"(</geometry></collision></link>
  <joint name="c" type="revolute"><parent link="l2"/><child link="l3"/>
    <origin xyz="0 0.2 0" rpy="0 0 -0.7"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="10"/></joint>
  <link name="l3"><collision><origin xyz="0.1 0.1 0" rpy="-0.6 0.8 0.3"/>
    <geometry>)" + box + R"(</geometry></collision></link>
</robot>
)";
}

TEST_F(UrdfRobotTest, CapsulesContainTheirPrimitives) {
  const double length = 0.3, cyl_r = 0.04, sph_r = 0.05;
  const Eigen::Vector3d box(0.08, 0.25, 0.05);
  const std::string path = write(
      "prims.urdf",
      primitivesUrdf("<cylinder length=\"0.3\" radius=\"0.04\"/>", "<sphere radius=\"0.05\"/>",
                     "<box size=\"" + triple(box) + "\"/>"));
  UrdfOptions options;
  options.task_space = TaskSpace::kTranslation;
  options.point_spacing = 0.02;
  const RobotModel robot = loadUrdfRobot(path, options);
  ASSERT_EQ(robot.dof(), 3);
  for (const LinkModel& link : robot.links) ASSERT_EQ(link.capsules.size(), 1u) << link.name;

  // the URDF link frames and collision origins at q = 0, composed directly
  const Eigen::Isometry3d X_W_l1 = pose({0, 0, 0.1}, {0.2, 0, 0});
  const Eigen::Isometry3d X_W_l2 = X_W_l1 * pose({0.3, 0, 0}, {0, 0.5, 0});
  const Eigen::Isometry3d X_W_l3 = X_W_l2 * pose({0, 0.2, 0}, {0, 0, -0.7});
  const Eigen::Isometry3d X_W_C[3] = {X_W_l1 * pose({0.1, 0.02, -0.03}, {0.4, -0.3, 0.9}),
                                      X_W_l2 * pose({0.05, -0.04, 0.2}, {0, 0, 0}),
                                      X_W_l3 * pose({0.1, 0.1, 0}, {-0.6, 0.8, 0.3})};
  KinematicsData data(robot);
  forwardKinematics(robot, VectorQ::Zero(3), &data);

  // points on each primitive's surface, in its own frame
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> surface[3];
  for (int k = 0; k < 2000; ++k) {
    const double phi = M_PI * u(rng), z = 0.5 * length * u(rng), rho = cyl_r * std::abs(u(rng));
    surface[0].push_back({cyl_r * std::cos(phi), cyl_r * std::sin(phi), z});         // side
    surface[0].push_back({rho * std::cos(phi), rho * std::sin(phi), 0.5 * length});  // caps
    surface[0].push_back({cyl_r * std::cos(phi), cyl_r * std::sin(phi), -0.5 * length});
    surface[1].push_back(sph_r * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized());
    Eigen::Vector3d p(u(rng), u(rng), u(rng));
    p[k % 3] = k % 2 == 0 ? 1.0 : -1.0;  // on a face
    surface[2].push_back(0.5 * p.cwiseProduct(box));
  }
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d s((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
    surface[2].push_back(0.5 * s.cwiseProduct(box));
  }
  for (int i = 0; i < 3; ++i) {
    const CapsuleModel& cap = robot.links[i].capsules[0];
    const Eigen::Vector3d a_W = data.X_W_L[i] * cap.p_L_a, b_W = data.X_W_L[i] * cap.p_L_b;
    for (const Eigen::Vector3d& p_C : surface[i]) {
      ASSERT_LE(segmentDistance(X_W_C[i] * p_C, a_W, b_W), cap.radius + 1e-12) << "link " << i;
    }
  }
  // the conversions themselves
  EXPECT_DOUBLE_EQ(robot.links[0].capsules[0].radius, cyl_r);
  EXPECT_NEAR((robot.links[0].capsules[0].p_L_b - robot.links[0].capsules[0].p_L_a).norm(), length, 1e-12);
  EXPECT_DOUBLE_EQ(robot.links[1].capsules[0].radius, sph_r);
  EXPECT_EQ(robot.links[1].capsules[0].p_L_a, robot.links[1].capsules[0].p_L_b);
  EXPECT_NEAR(robot.links[2].capsules[0].radius, 0.5 * std::hypot(box.x(), box.z()), 1e-15);
  EXPECT_NEAR((robot.links[2].capsules[0].p_L_b - robot.links[2].capsules[0].p_L_a).norm(), box.y(), 1e-12);

  // collision points: on the capsule axes, with its radius, ends included, spacing kept
  for (int i = 0; i < 3; ++i) {
    const CapsuleModel& cap = robot.links[i].capsules[0];
    const Eigen::Vector3d axis = cap.p_L_b - cap.p_L_a;
    std::vector<double> t;
    for (const CollisionPointModel& s : robot.points) {
      if (s.link != i) continue;
      ASSERT_LE(segmentDistance(s.p_L, cap.p_L_a, cap.p_L_b), 1e-12);
      ASSERT_DOUBLE_EQ(s.radius, cap.radius);
      t.push_back(axis.squaredNorm() > 0 ? (s.p_L - cap.p_L_a).dot(axis) / axis.squaredNorm() : 0);
    }
    std::sort(t.begin(), t.end());
    ASSERT_FALSE(t.empty());
    if (axis.norm() == 0) {
      EXPECT_EQ(t.size(), 1u);  // a sphere: its centre
      continue;
    }
    EXPECT_NEAR(t.front(), 0.0, 1e-12);
    EXPECT_NEAR(t.back(), 1.0, 1e-12);
    for (std::size_t k = 1; k < t.size(); ++k) {
      EXPECT_LE((t[k] - t[k - 1]) * axis.norm(), options.point_spacing + 1e-12) << i;
    }
  }
}

TEST_F(UrdfRobotTest, CollisionPointsCoverCapsulesWhateverTheSpacing) {
  // a spacing above the radius is narrowed to it, as YAML robots require
  const RobotModel robot = loadUrdfRobot(assetPath("ur5.urdf"));
  for (int i = 0; i < robot.dof(); ++i) {
    for (const CapsuleModel& cap : robot.links[i].capsules) {
      for (double t = 0; t <= 1.0; t += 0.01) {
        const Eigen::Vector3d p = cap.p_L_a + t * (cap.p_L_b - cap.p_L_a);
        double nearest = 1e9;
        for (const CollisionPointModel& s : robot.points) {
          if (s.link == i) nearest = std::min(nearest, (s.p_L - p).norm());
        }
        EXPECT_LE(nearest, 0.5 * cap.radius + 1e-12) << robot.links[i].name;
      }
    }
  }
}

// A two-link arm with the given joint type and collision geometry on the second link.
std::string twoJointUrdf(const std::string& second_type, const std::string& geometry) {
  return R"(<robot name="two">
  <link name="base"/>
  <joint name="first" type="revolute"><parent link="base"/><child link="upper"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="10"/></joint>
  <link name="upper"/>
  <joint name="slider" type=")" + second_type + R"("><parent link="upper"/><child link="handle"/>
    <origin xyz="0.2 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="10"/></joint>
  <link name="handle"><collision><geometry>)" + geometry + R"(</geometry></collision></link>
</robot>
)";
}

TEST_F(UrdfRobotTest, MistakesNameTheFileAndTheElement) {
  UrdfOptions translation;
  translation.task_space = TaskSpace::kTranslation;

  // a floating joint in the chain, with the line of its element
  const std::string floating = write("floating.urdf", twoJointUrdf("floating", "<sphere radius=\"0.05\"/>"));
  EXPECT_EQ(errorOf(floating, translation),
            floating + ":6: joint slider: type: floating: expected revolute, continuous, prismatic or "
                       "fixed in the chain from base (--base and --tip choose the chain)");

  // a mesh file that is not there, and one that is not a mesh
  const std::string mesh = write("mesh.urdf", twoJointUrdf("revolute", "<mesh filename=\"handle.stl\"/>"));
  const std::string mesh_error = errorOf(mesh, translation);
  EXPECT_NE(mesh_error.find(mesh + ":9: link handle: collision 0 mesh: handle.stl: expected a mesh file"),
            std::string::npos) << mesh_error;
  write("handle.stl", "solid nothing\nthis is not STL\n");
  const std::string bad_mesh_error = errorOf(mesh, translation);
  EXPECT_NE(bad_mesh_error.find(mesh + ":9: link handle: collision 0 mesh: handle.stl: expected a mesh glissade can read"),
            std::string::npos) << bad_mesh_error;
  const std::string scaled = write("scaled.urdf", twoJointUrdf("revolute", "<mesh filename=\"handle.stl\" scale=\"1 0 1\"/>"));
  EXPECT_NE(errorOf(scaled, translation).find("collision 0 mesh scale: 1 0 1: expected three positive factors"),
            std::string::npos) << errorOf(scaled, translation);

  // a missing file
  const std::string missing = (dir_ / "missing.urdf").string();
  EXPECT_EQ(errorOf(missing), missing + ": file: " + missing + ": expected a readable URDF robot description");

  // malformed XML
  const std::string malformed = write("malformed.urdf", "<robot name=\"x\"><link name=\"a\">\n");
  const std::string malformed_error = errorOf(malformed);
  EXPECT_EQ(malformed_error.rfind(malformed + ": file: " + malformed + ": expected a URDF robot description", 0), 0u)
      << malformed_error;

  // a tree that branches, without a tip
  const std::string branching = write("branching.urdf", R"(<robot name="fork">
  <link name="base"/><link name="left"/><link name="right"/>
  <joint name="l" type="continuous"><parent link="base"/><child link="left"/></joint>
  <joint name="r" type="continuous"><parent link="base"/><child link="right"/></joint>
</robot>
)");
  EXPECT_EQ(errorOf(branching, translation),
            branching + ": tip: (missing): expected a tip link (--tip LINK, or tip: in a scene's robot), "
                        "since the tree below base has the leaves left, right");

  // an unknown tip, then one in the tree
  UrdfOptions unknown = translation;
  unknown.tip_link = "nowhere";
  EXPECT_EQ(errorOf(branching, unknown),
            branching + ": tip: nowhere: expected a link of the URDF (base, left, right)");
  UrdfOptions left = translation;
  left.tip_link = "left";
  EXPECT_EQ(errorOf(branching, left),
            branching + ": chain: base to left: expected at least 3 joints for a translation task");
  // too few joints for a twist task
  left.task_space = TaskSpace::kTwist;
  EXPECT_NE(errorOf(branching, left).find("task_space: twist: expected translation"), std::string::npos);
}

TEST_F(UrdfRobotTest, ACapsuleTooLongForItsSpheresIsRefused) {
  // found by fuzz_urdf: a cylinder 1e98 m long would need more spheres than an int counts
  std::ifstream in(assetPath("ur5.urdf"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto at = text.find("length=\"0.425\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "length=\"1e98\"");
  const std::string path = write("long.urdf", text);
  const std::string error = errorOf(path);
  EXPECT_NE(error.find(": collision length: 1e+98: expected a capsule that at most 10,000 spheres"),
            std::string::npos) << error;
  EXPECT_EQ(error.rfind(path + ":", 0), 0u) << error;
}

// Mesh collision elements become the capsules around their triangles: every vertex of the real
// mesh (CGAL's cactus, scaled to 12 cm, placed by the collision origin) ends up inside one of
// the link's capsules, found by package://, file:// or a relative path.
TEST_F(UrdfRobotTest, MeshCollisionsBecomeEnclosingCapsules) {
  const std::string archive = "tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C '" + dir_.string() +
                              "' data/meshes/cactus.off";
  ASSERT_EQ(std::system(archive.c_str()), 0) << "libcgal-demo's data.tar.gz is missing";
  std::filesystem::create_directories(dir_ / "arm_description" / "urdf");
  std::filesystem::create_directories(dir_ / "arm_description" / "meshes");
  std::filesystem::copy_file(dir_ / "data/meshes/cactus.off", dir_ / "arm_description/meshes/cactus.off");
  const TriangleSoup cactus = readMeshFile((dir_ / "data/meshes/cactus.off").string());
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : cactus.vertices) box.extend(v);
  // a scale written exactly as the test uses it
  const double s = std::stod(std::to_string(0.12 / box.diagonal().norm()));
  const std::string scale = std::to_string(0.12 / box.diagonal().norm());
  const std::string scales = scale + " " + scale + " " + scale;
  // the third link's collision frame at q = 0, composed directly (as in CapsulesContainTheirPrimitives)
  const Eigen::Isometry3d X_W_l3 = pose({0, 0, 0.1}, {0.2, 0, 0}) * pose({0.3, 0, 0}, {0, 0.5, 0}) *
                                   pose({0, 0.2, 0}, {0, 0, -0.7});
  const Eigen::Isometry3d X_W_C = X_W_l3 * pose({0.1, 0.1, 0}, {-0.6, 0.8, 0.3});
  for (const std::string& name : {std::string("package://arm_description/meshes/cactus.off"),
                                  "file://" + (dir_ / "arm_description/meshes/cactus.off").string(),
                                  std::string("../meshes/cactus.off")}) {
    const std::string urdf = write("arm_description/urdf/arm.urdf",
                                   primitivesUrdf("<sphere radius=\"0.05\"/>", "<sphere radius=\"0.05\"/>",
                                                  "<mesh filename=\"" + name + "\" scale=\"" + scales + "\"/>"));
    UrdfOptions options;
    options.task_space = TaskSpace::kTranslation;
    options.mesh_parts = 3;
    options.cache_directory = (dir_ / "cache").string();
    const RobotModel robot = [&] {
      try {
        return loadUrdfRobot(urdf, options);
      } catch (const InputError& e) {
        ADD_FAILURE() << name << ": " << e.what();
        return RobotModel{};
      }
    }();
    if (robot.dof() != 3) continue;
    const LinkModel& handle = robot.links[2];
    ASSERT_GE(handle.capsules.size(), 1u) << name;
    EXPECT_LE(handle.capsules.size(), 3u) << name;
    KinematicsData data(robot);
    forwardKinematics(robot, VectorQ::Zero(3), &data);
    int outside = 0;
    double largest_radius = 0.0;
    for (const Eigen::Vector3d& v : cactus.vertices) {
      const Eigen::Vector3d p_W = X_W_C * (s * v);
      double best = 1e9;
      for (const CapsuleModel& cap : handle.capsules) {
        best = std::min(best, segmentDistance(p_W, data.X_W_L[2] * cap.p_L_a, data.X_W_L[2] * cap.p_L_b) - cap.radius);
      }
      outside += best > 1e-9 ? 1 : 0;
    }
    for (const CapsuleModel& cap : handle.capsules) largest_radius = std::max(largest_radius, cap.radius);
    EXPECT_EQ(outside, 0) << name;
    EXPECT_LT(largest_radius, 0.12) << name;  // capsules about the mesh, not around the world
    // and the check can fail: the vertices moved by the mesh's size are outside
    int moved_outside = 0;
    for (const Eigen::Vector3d& v : cactus.vertices) {
      const Eigen::Vector3d p_W = X_W_C * (s * v) + Eigen::Vector3d(0.3, 0, 0);
      double best = 1e9;
      for (const CapsuleModel& cap : handle.capsules) {
        best = std::min(best, segmentDistance(p_W, data.X_W_L[2] * cap.p_L_a, data.X_W_L[2] * cap.p_L_b) - cap.radius);
      }
      moved_outside += best > 1e-9 ? 1 : 0;
    }
    EXPECT_GT(moved_outside, static_cast<int>(cactus.vertices.size()) / 2) << name;
  }
}

TEST_F(UrdfRobotTest, RobotFilesDispatchOnTheExtension) {
  const RobotModel by_name = loadRobotFile(resolveRobotPath("ur5.urdf"));
  EXPECT_EQ(by_name.dof(), 6);
  EXPECT_EQ(std::filesystem::path(by_name.source).filename(), "ur5.urdf");
  const RobotModel by_path = loadRobotFile(assetPath("ur5.urdf"));
  EXPECT_EQ(by_path.name, "ur5");
  EXPECT_FALSE(by_path.points.empty());
  // a plain name still finds the YAML first
  EXPECT_EQ(std::filesystem::path(resolveRobotPath("ur5")).filename(), "ur5.yaml");
}

}  // namespace
}  // namespace glissade
