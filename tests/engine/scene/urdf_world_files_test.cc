// URDF files as description packages ship them, generated here: a 7-joint arm with a two-finger
// prismatic gripper and a mimic joint, a chain with a prismatic lift, binary STL meshes in
// millimetres with scale="0.001 0.001 0.001", ~2,000-triangle meshes on every link; package://
// through ROS_PACKAGE_PATH and AMENT_PREFIX_PATH; and the bad input (xacro, a missing package,
// a reference that loops, a floating joint in the chain). The forward kinematics is checked
// against a reference that composes the file's own origins and axes; the capsules against every
// mesh vertex.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "glissade/io/input_error.h"
#include "glissade/io/triangle_soup.h"
#include "io/mesh_fixtures.h"
#include "glissade/kinematics/kinematics.h"
#include "glissade/scene/mesh_capsules_cache.h"
#include "glissade/scene/robot_file.h"
#include "glissade/scene/scene.h"
#include "glissade/scene/urdf_robot.h"

namespace glissade {
namespace urdf_world_test {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using Triangle = std::array<Vector3d, 3>;

// A joint of a generated URDF, and the reference kinematics composes exactly these numbers.
struct FileJoint {
  FileJoint(std::string name_, std::string type_, std::string parent_, std::string child_,
            Vector3d xyz_ = Vector3d::Zero(), Vector3d rpy_ = Vector3d::Zero(),
            Vector3d axis_ = Vector3d::UnitZ())
      : name(std::move(name_)), type(std::move(type_)), parent(std::move(parent_)),
        child(std::move(child_)), xyz(xyz_), rpy(rpy_), axis(axis_) {}

  std::string name, type, parent, child;
  Vector3d xyz, rpy;
  Vector3d axis;
  double lower = -2.5, upper = 2.5;
  std::string mimic;  // the leader's name, or empty
  double multiplier = 1.0, offset = 0.0;
};

// A collision element of a generated URDF link: a box, or a mesh file.
struct FileCollision {
  FileCollision(std::string link_, Vector3d xyz_, Vector3d rpy_, Vector3d box_,
                std::string mesh_ = "", std::string scale_ = "")
      : link(std::move(link_)), xyz(xyz_), rpy(rpy_), box(box_), mesh(std::move(mesh_)),
        scale(std::move(scale_)) {}

  std::string link;
  Vector3d xyz = Vector3d::Zero(), rpy = Vector3d::Zero();
  Vector3d box = Vector3d::Zero();  // size, when not a mesh
  std::string mesh;                 // filename attribute, when a mesh
  std::string scale;                // scale attribute ("" for none)
};

std::string text3(const Vector3d& v) {
  std::ostringstream s;
  s.precision(17);
  s << v.x() << " " << v.y() << " " << v.z();
  return s.str();
}

// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
Isometry3d originPose(const Vector3d& xyz, const Vector3d& rpy) {
  Isometry3d X = Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = xyz;
  return X;
}

// The URDF text: links (with an inertial, a visual whose material is defined nowhere, as
// exporters write them, and the collisions), then joints.
std::string urdfText(const std::string& name, const std::vector<std::string>& links,
                     const std::vector<FileJoint>& joints,
                     const std::vector<FileCollision>& collisions) {
  std::ostringstream s;
  s.precision(17);
  s << "<?xml version=\"1.0\"?>\n<robot name=\"" << name << "\">\n";
  for (const std::string& link : links) {
    s << "  <link name=\"" << link << "\">\n"
      << "    <inertial><mass value=\"0.5\"/><inertia ixx=\"0.001\" iyy=\"0.001\" izz=\"0.001\" "
         "ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n"
      << "    <visual><geometry><sphere radius=\"0.01\"/></geometry>"
         "<material name=\"" << link << "_paint\"/></visual>\n";
    for (const FileCollision& c : collisions) {
      if (c.link != link) continue;
      s << "    <collision><origin xyz=\"" << text3(c.xyz) << "\" rpy=\"" << text3(c.rpy)
        << "\"/><geometry>";
      if (c.mesh.empty()) {
        s << "<box size=\"" << text3(c.box) << "\"/>";
      } else {
        s << "<mesh filename=\"" << c.mesh << "\"" << (c.scale.empty() ? "" : " scale=\"" + c.scale + "\"")
          << "/>";
      }
      s << "</geometry></collision>\n";
    }
    s << "  </link>\n";
  }
  for (const FileJoint& j : joints) {
    s << "  <joint name=\"" << j.name << "\" type=\"" << j.type << "\">\n"
      << "    <parent link=\"" << j.parent << "\"/><child link=\"" << j.child << "\"/>\n"
      << "    <origin xyz=\"" << text3(j.xyz) << "\" rpy=\"" << text3(j.rpy) << "\"/>\n";
    if (j.type != "fixed") s << "    <axis xyz=\"" << text3(j.axis) << "\"/>\n";
    if (j.type == "revolute" || j.type == "prismatic") {
      s << "    <limit lower=\"" << j.lower << "\" upper=\"" << j.upper
        << "\" velocity=\"" << (j.type == "prismatic" ? 0.2 : 2.0) << "\" effort=\"50\"/>\n";
    }
    if (!j.mimic.empty()) {
      s << "    <mimic joint=\"" << j.mimic << "\" multiplier=\"" << j.multiplier << "\" offset=\""
        << j.offset << "\"/>\n";
    }
    s << "  </joint>\n";
  }
  s << "</robot>\n";
  return s.str();
}

// The reference: the world pose of every link at the given joint positions, composed from the
// file's origins and axes (revolute and continuous: a rotation about the axis; prismatic: a
// translation along it; a mimic joint: multiplier * leader + offset).
std::map<std::string, Isometry3d> referencePoses(const std::string& root,
                                                 const std::vector<FileJoint>& joints,
                                                 std::map<std::string, double> position) {
  for (const FileJoint& j : joints) {
    if (!j.mimic.empty()) position[j.name] = j.multiplier * position[j.mimic] + j.offset;
  }
  std::map<std::string, Isometry3d> X_W;
  X_W[root] = Isometry3d::Identity();
  // joints are listed parents first
  for (const FileJoint& j : joints) {
    Isometry3d X = X_W.at(j.parent) * originPose(j.xyz, j.rpy);
    const double q = position.count(j.name) ? position[j.name] : 0.0;
    if (j.type == "revolute" || j.type == "continuous") X.rotate(Eigen::AngleAxisd(q, j.axis.normalized()));
    if (j.type == "prismatic") X.translate(q * j.axis.normalized());
    X_W[j.child] = X;
  }
  return X_W;
}

// Panda's chain (Franka's published origins), its hand and two fingers on prismatic joints,
// the second a mimic of the first: two leaves below the hand.
std::vector<FileJoint> gripperArmJoints() {
  const double h = M_PI / 2;
  std::vector<FileJoint> j = {
      {"j1", "revolute", "link0", "link1", {0, 0, 0.333}, {0, 0, 0}},
      {"j2", "revolute", "link1", "link2", {0, 0, 0}, {-h, 0, 0}},
      {"j3", "revolute", "link2", "link3", {0, -0.316, 0}, {h, 0, 0}},
      {"j4", "revolute", "link3", "link4", {0.0825, 0, 0}, {h, 0, 0}},
      {"j5", "revolute", "link4", "link5", {-0.0825, 0.384, 0}, {-h, 0, 0}},
      {"j6", "revolute", "link5", "link6", {0, 0, 0}, {h, 0, 0}},
      {"j7", "revolute", "link6", "link7", {0.088, 0, 0}, {h, 0, 0}},
      {"j8", "fixed", "link7", "link8", {0, 0, 0.107}, {0, 0, 0}},
      {"hand_joint", "fixed", "link8", "hand", {0, 0, 0}, {0, 0, -M_PI / 4}},
      {"finger_joint1", "prismatic", "hand", "leftfinger", {0, 0, 0.0584}, {0, 0, 0}, {0, 1, 0}},
      {"finger_joint2", "prismatic", "hand", "rightfinger", {0, 0, 0.0584}, {0, 0, 0}, {0, -1, 0}},
  };
  j[3].lower = -3.0;
  j[3].upper = -0.07;
  for (int k : {9, 10}) {
    j[k].lower = 0.0;
    j[k].upper = 0.04;
  }
  j[10].mimic = "finger_joint1";
  return j;
}

std::vector<std::string> gripperArmLinks() {
  return {"link0", "link1", "link2", "link3", "link4", "link5", "link6", "link7", "link8",
          "hand", "leftfinger", "rightfinger"};
}

std::vector<FileCollision> gripperArmCollisions() {
  std::vector<FileCollision> c;
  for (int i = 1; i <= 7; ++i) c.push_back({"link" + std::to_string(i), {0, 0, -0.03}, {0, 0, 0}, {0.06, 0.06, 0.12}});
  c.push_back({"hand", {0, 0, 0.03}, {0, 0, 0}, {0.04, 0.2, 0.05}});
  c.push_back({"leftfinger", {0, 0.01, 0.025}, {0, 0, 0}, {0.02, 0.015, 0.05}});
  c.push_back({"rightfinger", {0, -0.01, 0.025}, {0, 0, 0}, {0.02, 0.015, 0.05}});
  return c;
}

// Distance from p to the segment [a, b].
double segmentGap(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// How far p_W lies outside the union of link i's capsules (negative: inside) [m].
double outsideLinkCapsules(const RobotModel& robot, const KinematicsData& data, int i,
                           const Vector3d& p_W) {
  double best = 1e9;
  for (const CapsuleModel& c : robot.links[i].capsules) {
    best = std::min(best, segmentGap(p_W, data.X_W_L[i] * c.p_L_a, data.X_W_L[i] * c.p_L_b) - c.radius);
  }
  return best;
}

// The 8 corners of a box collision in the world.
std::vector<Vector3d> boxCorners(const Isometry3d& X_W_C, const Vector3d& size) {
  std::vector<Vector3d> corners;
  for (int k = 0; k < 8; ++k) {
    corners.push_back(X_W_C * Vector3d((k & 1 ? 0.5 : -0.5) * size.x(), (k & 2 ? 0.5 : -0.5) * size.y(),
                                       (k & 4 ? 0.5 : -0.5) * size.z()));
  }
  return corners;
}

// A closed tube around a bent axis (rings of `around` vertices at `along` stations, fan caps),
// every triangle with its own three vertices as binary STL has them; `size` its length [any unit].
std::vector<Triangle> bentTube(double size, int around, int along, double bend) {
  std::vector<std::vector<Vector3d>> rings;
  for (int k = 0; k < along; ++k) {
    const double s = static_cast<double>(k) / (along - 1);
    const Vector3d centre(bend * size * std::sin(M_PI * s), 0.0, size * s);
    const double r = 0.12 * size * (1.0 + 0.3 * std::sin(3 * M_PI * s));
    std::vector<Vector3d> ring;
    for (int a = 0; a < around; ++a) {
      const double phi = 2 * M_PI * a / around;
      ring.push_back(centre + r * Vector3d(std::cos(phi), std::sin(phi), 0.0));
    }
    rings.push_back(ring);
  }
  std::vector<Triangle> triangles;
  for (int k = 0; k + 1 < along; ++k) {
    for (int a = 0; a < around; ++a) {
      const int b = (a + 1) % around;
      triangles.push_back({rings[k][a], rings[k][b], rings[k + 1][b]});
      triangles.push_back({rings[k][a], rings[k + 1][b], rings[k + 1][a]});
    }
  }
  const Vector3d bottom(0, 0, 0), top(0, 0, size);
  for (int a = 0; a < around; ++a) {
    const int b = (a + 1) % around;
    triangles.push_back({bottom, rings[0][b], rings[0][a]});
    triangles.push_back({top, rings[along - 1][a], rings[along - 1][b]});
  }
  return triangles;
}

// A binary STL file of the triangles, each with its own three corners (a triangle soup, as CAD
// exporters write it: io/mesh_fixtures.h).
void writeBinaryStl(const std::string& path, const std::vector<Triangle>& triangles) {
  TriangleSoup soup;
  for (const Triangle& t : triangles) {
    const int first = static_cast<int>(soup.vertices.size());
    soup.vertices.insert(soup.vertices.end(), t.begin(), t.end());
    soup.triangles.push_back({first, first + 1, first + 2});
  }
  std::ofstream(path, std::ios::binary)
      << testing::binaryStlBytes(soup, "generated by urdf_world_files_test, as CAD exporters write it");
}

// The vertices as the file stores them (float32), as the reader sees them.
std::vector<Vector3d> storedVertices(const std::vector<Triangle>& triangles) {
  std::vector<Vector3d> out;
  for (const Triangle& t : triangles) {
    for (const Vector3d& v : t) out.push_back(v.cast<float>().cast<double>());
  }
  return out;
}

// A directory of its own per test, the environment restored afterwards.
class UrdfWorldFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("glissade_urdf_world_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    for (const char* name : {"ROS_PACKAGE_PATH", "AMENT_PREFIX_PATH"}) {
      const char* value = std::getenv(name);
      saved_[name] = value ? std::optional<std::string>(value) : std::nullopt;
      ::unsetenv(name);
    }
  }
  void TearDown() override {
    for (const auto& [name, value] : saved_) {
      if (value) {
        ::setenv(name.c_str(), value->c_str(), 1);
      } else {
        ::unsetenv(name.c_str());
      }
    }
    std::filesystem::remove_all(dir_);
  }

  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = dir_ / name;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path.string();
  }

  UrdfOptions options() const {
    UrdfOptions o;
    o.cache_directory = (dir_ / "cache").string();
    return o;
  }

  std::string errorOf(const std::string& path, const UrdfOptions& o) const {
    try {
      loadUrdfRobot(path, o);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  std::filesystem::path dir_;
  std::map<std::string, std::optional<std::string>> saved_;
};

TEST_F(UrdfWorldFilesTest, SeveralLeavesWithoutATipNameTheLeavesAndTheOption) {
  const std::string path = write("panda.urdf", urdfText("panda", gripperArmLinks(), gripperArmJoints(),
                                                        gripperArmCollisions()));
  EXPECT_EQ(errorOf(path, options()),
            path + ": tip: (missing): expected a tip link (--tip LINK, or tip: in a scene's robot), "
                   "since the tree below link0 has the leaves leftfinger, rightfinger; below hand "
                   "they branch");
}

TEST_F(UrdfWorldFilesTest, FingersBelowTheTipAreFixedGeometryOfTheTipLink) {
  const std::vector<FileJoint> joints = gripperArmJoints();
  const std::vector<FileCollision> collisions = gripperArmCollisions();
  const std::string path = write("panda.urdf", urdfText("panda", gripperArmLinks(), joints, collisions));
  for (const double opening : {0.0, 0.03}) {
    UrdfOptions o = options();
    o.tip_link = "hand";
    if (opening > 0) o.joint_positions["finger_joint1"] = opening;
    ::testing::internal::CaptureStderr();
    const RobotModel robot = loadUrdfRobot(path, o);
    // urdfdom's complaints about the undefined materials are not shown
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
    ASSERT_EQ(robot.dof(), 7);
    // the reference at random q: the hand is the end effector, and every corner of the
    // fingers' boxes (the mimic finger at the leader's opening) is inside link 7's capsules
    std::mt19937 rng(17);
    KinematicsData data(robot);
    for (int trial = 0; trial < 50; ++trial) {
      std::map<std::string, double> position = {{"finger_joint1", opening}};
      VectorQ q(7);
      for (int i = 0; i < 7; ++i) {
        q[i] = std::uniform_real_distribution<double>(joints[i].lower, joints[i].upper)(rng);
        position[joints[i].name] = q[i];
      }
      const auto X_W = referencePoses("link0", joints, position);
      forwardKinematics(robot, q, &data);
      ASSERT_LT((data.X_W_E.matrix() - X_W.at("hand").matrix()).cwiseAbs().maxCoeff(), 1e-12);
      for (const FileCollision& c : collisions) {
        if (c.link != "hand" && c.link != "leftfinger" && c.link != "rightfinger" && c.link != "link7") continue;
        for (const Vector3d& p : boxCorners(X_W.at(c.link) * originPose(c.xyz, c.rpy), c.box)) {
          ASSERT_LE(outsideLinkCapsules(robot, data, 6, p), 1e-9) << c.link << " at " << opening;
        }
      }
    }
    // and the check can fail: the right finger where the mimic did not follow its leader
    if (opening > 0) {
      forwardKinematics(robot, VectorQ::Zero(7), &data);
      std::map<std::string, double> position = {{"finger_joint1", opening}};
      const auto X_W = referencePoses("link0", joints, position);
      const FileCollision& right = collisions.back();
      const Isometry3d X_wrong = X_W.at("hand") * originPose(right.xyz + Vector3d(0, 0.3, 0), right.rpy);
      int outside = 0;
      for (const Vector3d& p : boxCorners(X_wrong, right.box)) outside += outsideLinkCapsules(robot, data, 6, p) > 1e-9;
      EXPECT_GT(outside, 0);
    }
  }
}

TEST_F(UrdfWorldFilesTest, ATipOnAFingerTakesItsPrismaticJointAndRefusesTheMimicBeside) {
  std::vector<FileJoint> joints = gripperArmJoints();
  joints[10].mimic.clear();  // an independent right finger: then the left finger is a chain tip
  const std::string path = write("panda.urdf", urdfText("panda", gripperArmLinks(), joints,
                                                        gripperArmCollisions()));
  UrdfOptions o = options();
  o.tip_link = "leftfinger";
  const RobotModel robot = loadUrdfRobot(path, o);
  ASSERT_EQ(robot.dof(), 8);
  EXPECT_EQ(robot.joints[7].type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(robot.joints[7].q_min, 0.0);
  EXPECT_DOUBLE_EQ(robot.joints[7].q_max, 0.04);
  EXPECT_DOUBLE_EQ(robot.joints[7].qd_max, 0.2);  // m/s, from the file

  // with the mimic, the right finger follows a chain joint: refused, with the advice
  const std::string mimic = write("mimic.urdf", urdfText("panda", gripperArmLinks(), gripperArmJoints(),
                                                         gripperArmCollisions()));
  const std::string error = errorOf(mimic, o);
  EXPECT_NE(error.find(mimic + ":"), std::string::npos) << error;
  EXPECT_NE(error.find("joint finger_joint2: mimic: finger_joint1: expected a leader off the chain"),
            std::string::npos) << error;
  // and the mimic joint itself in the chain, its leader off it
  o.tip_link = "rightfinger";
  const std::string in_chain = errorOf(mimic, o);
  EXPECT_NE(in_chain.find("joint finger_joint2: mimic: finger_joint1: expected a leader in the chain"),
            std::string::npos) << in_chain;
}

// A lift (prismatic, along a skewed axis) under three revolute joints, a translation task.
std::vector<FileJoint> liftJoints() {
  std::vector<FileJoint> j = {
      {"lift", "prismatic", "base", "carriage", {0.1, 0.0, 0.2}, {0.1, -0.2, 0.3}, {0.2, 0.1, 1.0}},
      {"shoulder", "revolute", "carriage", "upper", {0.0, 0.05, 0.1}, {0.0, 0.4, 0.0}, {0, 1, 0}},
      {"elbow", "continuous", "upper", "fore", {0.3, 0.0, 0.0}, {0.2, 0.0, -0.5}, {0, 0, 1}},
      {"wrist", "revolute", "fore", "tool", {0.25, 0.0, 0.02}, {0.0, 0.0, 0.0}, {1, 0, 1}},
  };
  j[0].lower = 0.0;
  j[0].upper = 0.6;
  return j;
}

TEST_F(UrdfWorldFilesTest, APrismaticLiftMatchesTheReferenceAndItsJacobianColumnIsItsAxis) {
  const std::vector<FileJoint> joints = liftJoints();
  const std::string path = write("lift.urdf", urdfText("lift", {"base", "carriage", "upper", "fore", "tool"}, joints,
                                                       {{"upper", {0.15, 0, 0}, {0, 1.5707963, 0}, {0.04, 0.04, 0.3}}}));
  UrdfOptions o = options();
  o.task_space = TaskSpace::kTranslation;
  const RobotModel robot = loadUrdfRobot(path, o);
  ASSERT_EQ(robot.dof(), 4);
  EXPECT_EQ(robot.joints[0].type, JointType::kPrismatic);
  EXPECT_EQ(robot.joints[1].type, JointType::kRevolute);
  EXPECT_TRUE(robot.joints[2].continuous);
  EXPECT_DOUBLE_EQ(robot.joints[0].q_max, 0.6);     // metres
  EXPECT_DOUBLE_EQ(robot.joints[0].qd_max, 0.2);    // metres per second
  KinematicsData data(robot);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    VectorQ q(4);
    std::map<std::string, double> position;
    for (int i = 0; i < 4; ++i) {
      q[i] = std::uniform_real_distribution<double>(joints[i].lower, joints[i].upper)(rng);
      position[joints[i].name] = q[i];
    }
    forwardKinematics(robot, q, &data);
    const auto X_W = referencePoses("base", joints, position);
    ASSERT_LT((data.X_W_E.matrix() - X_W.at("tool").matrix()).cwiseAbs().maxCoeff(), 1e-12) << trial;
    // the lift's column: its axis in the world, no rotation
    Matrix6Q J;
    pointJacobian(robot, data, 3, data.X_W_E.translation(), &J);
    const Vector3d axis_W = X_W.at("base").linear() * originPose(joints[0].xyz, joints[0].rpy).linear() *
                            joints[0].axis.normalized();
    EXPECT_LT((J.block<3, 1>(0, 0) - axis_W).norm(), 1e-12);
    EXPECT_EQ((J.block<3, 1>(3, 0).norm()), 0.0);
    // every column against central differences of the reference
    for (int i = 0; i < 4; ++i) {
      const double h = 1e-6;
      std::map<std::string, double> up = position, down = position;
      up[joints[i].name] += h;
      down[joints[i].name] -= h;
      const Vector3d dp = (referencePoses("base", joints, up).at("tool").translation() -
                           referencePoses("base", joints, down).at("tool").translation()) / (2 * h);
      EXPECT_LT((J.block<3, 1>(0, i) - dp).norm(), 1e-7) << "column " << i;
    }
  }
}

// An arm with mimic joints in its chain, as parallel-linkage arms and telescopes describe
// them: a link that follows a joint further out (j2m = -j3 + 0.1), a second telescope stage
// (stage2 = 2 telescope, limits [0, 0.15] m: the telescope keeps to [0, 0.075]) and a mimic of
// a mimic (j5 = 0.5 j2m). The chain: j1 j2 (j2m) j3 telescope (stage2) j4 (j5).
std::vector<FileJoint> linkageJoints() {
  const double h = M_PI / 2;
  std::vector<FileJoint> j = {
      {"j1", "revolute", "base", "l1", {0, 0, 0.1}, {0, 0, 0.3}},
      {"j2", "revolute", "l1", "l2", {0, 0.02, 0.1}, {-h, 0, 0}},
      {"j2m", "revolute", "l2", "l2b", {0.3, 0, 0}, {0, 0, 0.2}, {0, 0, 1}},
      {"j3", "revolute", "l2b", "l3", {0.05, 0, 0}, {0.1, 0, 0}, {0, 0, 1}},
      {"telescope", "prismatic", "l3", "l4", {0.1, 0, 0}, {0, 0, 0}, {1, 0, 0.2}},
      {"stage2", "prismatic", "l4", "l5", {0.05, 0, 0}, {0, 0.1, 0}, {1, 0, 0}},
      {"j4", "revolute", "l5", "l6", {0.1, 0, 0}, {h, 0, 0}, {0, 0, 1}},
      {"j5", "revolute", "l6", "l7", {0, 0, 0.05}, {0, 0, 0}, {1, 0, 0}},
      {"tool_joint", "fixed", "l7", "tool", {0, 0, 0.04}, {0, 0, 0}},
  };
  j[2].mimic = "j3";
  j[2].multiplier = -1.0;
  j[2].offset = 0.1;
  j[4].lower = 0.0;
  j[4].upper = 0.2;
  j[5].mimic = "telescope";
  j[5].multiplier = 2.0;
  j[5].lower = 0.0;
  j[5].upper = 0.15;
  j[7].mimic = "j2m";
  j[7].multiplier = 0.5;
  return j;
}

TEST_F(UrdfWorldFilesTest, MimicJointsInTheChainFollowTheirLeadersAndTheirLimitsFoldIn) {
  const std::vector<FileJoint> joints = linkageJoints();
  const std::vector<std::string> links = {"base", "l1", "l2", "l2b", "l3", "l4", "l5", "l6", "l7", "tool"};
  std::vector<FileCollision> collisions;
  for (std::size_t k = 1; k < links.size(); ++k) {
    collisions.push_back({links[k], {0.02, 0.01 * static_cast<double>(k % 3), 0.01}, {0.1 * static_cast<double>(k), 0.2, 0},
                          {0.06, 0.03 + 0.005 * static_cast<double>(k), 0.02}});
  }
  const std::string path = write("linkage.urdf", urdfText("linkage", links, joints, collisions));
  UrdfOptions o = options();
  o.task_space = TaskSpace::kTranslation;
  const RobotModel robot = loadUrdfRobot(path, o);
  ASSERT_EQ(robot.dof(), 5);
  ASSERT_EQ(robot.coupled.size(), 3u);
  ASSERT_EQ(robot.link_count(), 8);
  const std::vector<std::string> independent = {"j1", "j2", "j3", "telescope", "j4"};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(robot.joints[i].name, independent[i]);
  EXPECT_EQ(robot.coupled[0].joint.name, "j2m");
  EXPECT_EQ(robot.coupled[0].leader, 2);
  EXPECT_EQ(robot.coupled[0].after, 1);
  EXPECT_EQ(robot.coupled[1].leader, 3);
  EXPECT_EQ(robot.coupled[2].leader, 2);  // through j2m
  EXPECT_DOUBLE_EQ(robot.coupled[2].joint.sign, -0.5);
  EXPECT_DOUBLE_EQ(robot.coupled[2].joint.offset, 0.05);
  // the limits folded into the leaders: -j3 + 0.1 in [-2.5, 2.5], 2 telescope in [0, 0.15],
  // and the stage's speed 0.2 m/s at twice the telescope's
  EXPECT_DOUBLE_EQ(robot.joints[2].q_min, -2.4);
  EXPECT_DOUBLE_EQ(robot.joints[2].q_max, 2.5);
  EXPECT_DOUBLE_EQ(robot.joints[3].q_min, 0.0);
  EXPECT_DOUBLE_EQ(robot.joints[3].q_max, 0.075);
  EXPECT_DOUBLE_EQ(robot.joints[3].qd_max, 0.1);

  KinematicsData data(robot);
  std::mt19937 rng(23);
  for (int trial = 0; trial < 200; ++trial) {
    const VectorQ q = testing::randomConfiguration(robot, &rng);
    std::map<std::string, double> position;
    for (int i = 0; i < 5; ++i) position[independent[i]] = q[i];
    forwardKinematics(robot, q, &data);
    const auto X_W = referencePoses("base", joints, position);
    ASSERT_LT((data.X_W_E.matrix() - X_W.at("tool").matrix()).cwiseAbs().maxCoeff(), 1e-12) << trial;
    // every link's box inside its own link's capsules, the coupled links' included
    for (const FileCollision& c : collisions) {
      const std::string& body = c.link == "tool" ? "l7" : c.link;
      int link = -1;
      for (int i = 0; i < robot.link_count(); ++i) {
        if (robot.links[i].name == body) link = i;
      }
      ASSERT_GE(link, 0) << body;
      for (const Vector3d& p : boxCorners(X_W.at(c.link) * originPose(c.xyz, c.rpy), c.box)) {
        ASSERT_LE(outsideLinkCapsules(robot, data, link, p), 1e-9) << c.link << " trial " << trial;
      }
    }
    // the end effector's columns against central differences of the reference, whose mimic
    // joints follow the perturbed leader
    MatrixTQ J;
    endEffectorJacobian(robot, data, &J);
    for (int i = 0; i < 5; ++i) {
      const double h = 1e-6;
      std::map<std::string, double> up = position, down = position;
      up[independent[i]] += h;
      down[independent[i]] -= h;
      const Vector3d dp = (referencePoses("base", joints, up).at("tool").translation() -
                           referencePoses("base", joints, down).at("tool").translation()) / (2 * h);
      ASSERT_LT((J.col(i) - dp).norm(), 1e-7) << "column " << i << " trial " << trial;
    }
  }

  // a mimic whose limits its leader cannot keep: the joint, its limits and why
  std::vector<FileJoint> no_range = joints;
  no_range[5].lower = 0.5;
  no_range[5].upper = 0.6;  // the telescope would need [0.25, 0.3], past its 0.2
  const std::string bad = write("no_range.urdf", urdfText("linkage", links, no_range, collisions));
  const std::string error = errorOf(bad, o);
  EXPECT_NE(error.find(bad + ":"), std::string::npos) << error;
  EXPECT_NE(error.find("joint stage2: limit: 0.5 .. 0.6: expected limits that its leader telescope can keep"),
            std::string::npos) << error;
  // a multiplier of 0 holds the stage at its offset, which must be within its limits
  std::vector<FileJoint> held = joints;
  held[5].multiplier = 0.0;
  held[5].offset = 0.1;
  const RobotModel held_robot = loadUrdfRobot(write("held.urdf", urdfText("linkage", links, held, collisions)), o);
  EXPECT_DOUBLE_EQ(held_robot.joints[3].q_max, 0.2);  // the telescope keeps its own range
  held[5].offset = 0.2;
  const std::string outside = write("held_outside.urdf", urdfText("linkage", links, held, collisions));
  EXPECT_NE(errorOf(outside, o).find("joint stage2: limit: 0 .. 0.15: expected limits that hold its fixed "
                                     "position 0.2 (multiplier 0)"),
            std::string::npos) << errorOf(outside, o);
  // a mimic of a fixed joint in the chain
  std::vector<FileJoint> fixed_leader = joints;
  fixed_leader[7].mimic = "tool_joint";
  const std::string fixed = write("fixed_leader.urdf", urdfText("linkage", links, fixed_leader, collisions));
  EXPECT_NE(errorOf(fixed, o).find("joint j5: mimic: tool_joint: expected a leader in the chain"),
            std::string::npos) << errorOf(fixed, o);
}

// A 7-joint arm whose every link carries a binary STL mesh of `around * along`-ish triangles,
// in millimetres with scale="0.001 0.001 0.001", found through package://.
struct MeshArm {
  std::vector<FileJoint> joints;
  std::vector<FileCollision> collisions;
  std::vector<std::vector<Vector3d>> vertices_m;  // per link 1..7, in the collision frame [m]
  std::string urdf;
};

MeshArm writeMeshArm(const std::filesystem::path& package_root, int around, int along) {
  MeshArm arm;
  const double h = M_PI / 2;
  arm.joints = {
      {"a1", "revolute", "base", "l1", {0, 0, 0.15}, {0, 0, 0}},
      {"a2", "revolute", "l1", "l2", {0, 0, 0.2}, {-h, 0, 0}},
      {"a3", "revolute", "l2", "l3", {0, -0.3, 0}, {h, 0, 0}},
      {"a4", "revolute", "l3", "l4", {0.05, 0, 0.1}, {h, 0, 0}},
      {"a5", "revolute", "l4", "l5", {-0.05, 0.3, 0}, {-h, 0, 0}},
      {"a6", "revolute", "l5", "l6", {0, 0, 0.05}, {h, 0, 0}},
      {"a7", "revolute", "l6", "l7", {0.08, 0, 0}, {h, 0, 0}},
  };
  const std::filesystem::path meshes = package_root / "arm_description" / "meshes" / "collision";
  std::filesystem::create_directories(meshes);
  std::filesystem::create_directories(package_root / "arm_description" / "urdf");
  std::vector<std::string> links = {"base"};
  for (int i = 1; i <= 7; ++i) {
    const std::string link = "l" + std::to_string(i);
    links.push_back(link);
    // each link its own shape, in millimetres
    const std::vector<Triangle> tube = bentTube(180.0 + 20.0 * i, around, along, 0.1 * (i % 3));
    writeBinaryStl((meshes / (link + ".stl")).string(), tube);
    std::vector<Vector3d> m;
    for (const Vector3d& v : storedVertices(tube)) m.push_back(0.001 * v);
    arm.vertices_m.push_back(m);
    arm.collisions.push_back({link, {0.01 * i, -0.005 * i, -0.1}, {0.1 * i, -0.05 * i, 0.2}, {0, 0, 0},
                              "package://arm_description/meshes/collision/" + link + ".stl",
                              "0.001 0.001 0.001"});
  }
  arm.urdf = (package_root / "arm_description" / "urdf" / "arm.urdf").string();
  std::ofstream(arm.urdf) << urdfText("arm", links, arm.joints, arm.collisions);
  return arm;
}

TEST_F(UrdfWorldFilesTest, MillimetreMeshesOnEveryLinkAreInsideTheirCapsulesAndCached) {
  const MeshArm arm = writeMeshArm(dir_, 24, 41);  // 1,968 triangles per link
  const RobotModel robot = loadUrdfRobot(arm.urdf, options());
  ASSERT_EQ(robot.dof(), 7);
  std::map<std::string, double> zero;
  const auto X_W = referencePoses("base", arm.joints, zero);
  KinematicsData data(robot);
  forwardKinematics(robot, VectorQ::Zero(7), &data);
  for (int i = 0; i < 7; ++i) {
    const FileCollision& c = arm.collisions[i];
    const Isometry3d X_W_C = X_W.at(c.link) * originPose(c.xyz, c.rpy);
    double worst = -1e9;
    for (const Vector3d& v : arm.vertices_m[i]) worst = std::max(worst, outsideLinkCapsules(robot, data, i, X_W_C * v));
    EXPECT_LE(worst, 1e-9) << c.link;
    // metres, not millimetres: capsules about the link's size
    double largest = 0.0;
    for (const CapsuleModel& cap : robot.links[i].capsules) largest = std::max(largest, cap.radius);
    EXPECT_LT(largest, 0.2) << c.link;
    EXPECT_GE(robot.links[i].capsules.size(), 1u);
    EXPECT_LE(robot.links[i].capsules.size(), 6u);
    // the check can fail: the mesh read as metres is far outside
    int outside = 0;
    for (const Vector3d& v : arm.vertices_m[i]) outside += outsideLinkCapsules(robot, data, i, X_W_C * (1000.0 * v)) > 1e-9;
    EXPECT_GT(outside, static_cast<int>(arm.vertices_m[i].size()) / 2) << c.link;
  }
  // the same meshes without their scale: refused, with the advice
  {
    std::ifstream in(arm.urdf);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    for (std::size_t at = text.find(" scale=\"0.001 0.001 0.001\""); at != std::string::npos;
         at = text.find(" scale=\"0.001 0.001 0.001\"")) {
      text.erase(at, 26);
    }
    const std::string unscaled = (dir_ / "arm_description" / "urdf" / "unscaled.urdf").string();
    std::ofstream(unscaled) << text;
    const std::string error = errorOf(unscaled, options());
    EXPECT_NE(error.find("link l1: collision 0 radius: "), std::string::npos) << error;
    EXPECT_NE(error.find("(a mesh in millimetres needs scale=\"0.001 0.001 0.001\")"), std::string::npos) << error;
  }
  // the second load reads every mesh's capsules from the cache, the same to the bit
  MeshCapsulesRecipe recipe;
  recipe.mesh = (dir_ / "arm_description/meshes/collision/l3.stl").string();
  recipe.scale = Vector3d::Constant(0.001);
  recipe.max_capsules = UrdfOptions{}.mesh_parts;
  MeshCapsulesReport report;
  cachedMeshCapsules(recipe, options().cache_directory, &report);
  EXPECT_TRUE(report.from_cache);
  const RobotModel again = loadUrdfRobot(arm.urdf, options());
  for (int i = 0; i < 7; ++i) {
    ASSERT_EQ(again.links[i].capsules.size(), robot.links[i].capsules.size());
    for (std::size_t k = 0; k < robot.links[i].capsules.size(); ++k) {
      EXPECT_EQ(again.links[i].capsules[k].p_L_a, robot.links[i].capsules[k].p_L_a);
      EXPECT_EQ(again.links[i].capsules[k].radius, robot.links[i].capsules[k].radius);
    }
  }
  // a changed scale is another entry
  recipe.scale = Vector3d::Constant(0.002);
  cachedMeshCapsules(recipe, options().cache_directory, &report);
  EXPECT_FALSE(report.from_cache);
  EXPECT_EQ(report.triangles, 24 * 40 * 2 + 48);
}

TEST_F(UrdfWorldFilesTest, PackagesAreFoundOnRosPackagePathAndAmentPrefixPath) {
  // the package away from the URDF: found only through the environment
  const MeshArm arm = writeMeshArm(dir_ / "ws" / "src", 8, 5);
  const std::string away = write("elsewhere/arm.urdf", [&] {
    std::ifstream in(arm.urdf);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }());
  const std::string missing = errorOf(away, options());
  EXPECT_NE(missing.find(away + ":"), std::string::npos) << missing;
  EXPECT_NE(missing.find("link l1: collision 0 mesh: package://arm_description/meshes/collision/l1.stl: "
                         "expected a package arm_description on ROS_PACKAGE_PATH (unset)"),
            std::string::npos) << missing;
  // ROS 1: a directory holding the package
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + (dir_ / "ws" / "src").string()).c_str(), 1);
  EXPECT_EQ(errorOf(away, options()), "");
  ::unsetenv("ROS_PACKAGE_PATH");
  // ROS 2: <prefix>/share/<package>
  std::filesystem::create_directories(dir_ / "install" / "share");
  std::filesystem::create_directory_symlink(dir_ / "ws" / "src" / "arm_description",
                                            dir_ / "install" / "share" / "arm_description");
  ::setenv("AMENT_PREFIX_PATH", ("/opt/ros/none:" + (dir_ / "install").string()).c_str(), 1);
  EXPECT_EQ(errorOf(away, options()), "");
}

TEST_F(UrdfWorldFilesTest, BadDescriptionsAreClearErrorsNamingTheFile) {
  // xacro, by its name and by its text
  const std::string xacro = write("robot.urdf.xacro", "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\"/>\n");
  EXPECT_EQ(errorOf(xacro, options()),
            xacro + ": file: " + xacro + ": expected a URDF file, not xacro macros: expand it on a "
                    "machine with ROS (the ros-DISTRO-xacro package) with `xacro robot.urdf.xacro > "
                    "robot.urdf` and give glissade robot.urdf");
  const std::string disguised = write("robot.urdf", "<robot name=\"r\" xmlns:xacro=\"x\">\n<xacro:arm/>\n</robot>\n");
  EXPECT_NE(errorOf(disguised, options()).find("expected a URDF file, not xacro macros (it uses xacro:)"),
            std::string::npos);
  EXPECT_NE(errorOf(disguised, options()).find(disguised + ": file:"), std::string::npos);

  // a mesh reference that loops: the package directory is a symbolic link to itself
  std::vector<FileJoint> joints = liftJoints();
  std::vector<FileCollision> collision = {{"upper", {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, "package://looping/m.stl", ""}};
  std::filesystem::create_directories(dir_ / "pkgs");
  std::filesystem::create_directory_symlink(dir_ / "pkgs" / "looping", dir_ / "pkgs" / "looping");
  ::setenv("ROS_PACKAGE_PATH", (dir_ / "pkgs").string().c_str(), 1);
  const std::string loops = write("loops.urdf", urdfText("loops", {"base", "carriage", "upper", "fore", "tool"},
                                                         joints, collision));
  UrdfOptions o = options();
  o.task_space = TaskSpace::kTranslation;
  const std::string loop_error = errorOf(loops, o);
  EXPECT_NE(loop_error.find(loops + ":"), std::string::npos) << loop_error;
  EXPECT_NE(loop_error.find("package://looping/m.stl: expected a package directory ("), std::string::npos) << loop_error;
  EXPECT_NE(loop_error.find("is a symbolic link that loops)"), std::string::npos) << loop_error;
  // the mesh file itself a link that loops
  std::filesystem::create_directories(dir_ / "pkgs" / "fine");
  std::filesystem::create_symlink(dir_ / "pkgs" / "fine" / "m.stl", dir_ / "pkgs" / "fine" / "m.stl");
  collision[0].mesh = "package://fine/m.stl";
  const std::string file_loops = write("file_loops.urdf", urdfText("loops", {"base", "carriage", "upper", "fore", "tool"},
                                                                   joints, collision));
  EXPECT_NE(errorOf(file_loops, o).find("in package fine, is a symbolic link that loops)"), std::string::npos)
      << errorOf(file_loops, o);

  // a floating joint in the chain, with its line
  joints[1].type = "floating";
  const std::string floating = write("floating.urdf", urdfText("f", {"base", "carriage", "upper", "fore", "tool"}, joints, {}));
  const std::string floating_error = errorOf(floating, o);
  EXPECT_NE(floating_error.find(floating + ":"), std::string::npos) << floating_error;
  EXPECT_NE(floating_error.find(": joint shoulder: type: floating: expected revolute, continuous, prismatic or fixed"),
            std::string::npos) << floating_error;
  // a planar one
  joints[1].type = "planar";
  const std::string planar = write("planar.urdf", urdfText("p", {"base", "carriage", "upper", "fore", "tool"}, joints, {}));
  EXPECT_NE(errorOf(planar, o).find(": joint shoulder: type: planar: expected"), std::string::npos);

  // a stated position of a chain joint, and one outside its limits
  UrdfOptions stated = options();
  stated.tip_link = "hand";
  const std::string panda = write("panda.urdf", urdfText("panda", gripperArmLinks(), gripperArmJoints(),
                                                         gripperArmCollisions()));
  stated.joint_positions["j3"] = 0.1;
  EXPECT_NE(errorOf(panda, stated).find("joint_positions: j3: expected a joint off the chain link0 to hand"),
            std::string::npos) << errorOf(panda, stated);
  stated.joint_positions = {{"finger_joint1", 0.05}};
  EXPECT_NE(errorOf(panda, stated).find("joint finger_joint1: position: 0.05: expected a position within its limits [0, 0.04]"),
            std::string::npos) << errorOf(panda, stated);
}

TEST_F(UrdfWorldFilesTest, ScenesChooseTheChainAndTheFingers) {
  write("panda.urdf", urdfText("panda", gripperArmLinks(), gripperArmJoints(), gripperArmCollisions()));
  const std::string scene = write("grip.yaml", R"(name: grip
robot: {file: panda.urdf, tip: hand, joints: {finger_joint1: 0.02}}
start: [0, 0, 0, -1.5, 0, 1.8, 0]
)");
  const Scene loaded = loadScene(scene);
  EXPECT_EQ(loaded.robot.dof(), 7);
  const std::string bad = write("bad.yaml", R"(name: grip
robot: {file: panda.urdf, tip: hand, gripper: open}
start: [0, 0, 0, -1.5, 0, 1.8, 0]
)");
  try {
    loadScene(bad);
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ":2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("gripper"), std::string::npos) << e.what();
  }
  // a short chain with a translation task
  write("lift.urdf", urdfText("lift", {"base", "carriage", "upper", "fore", "tool"}, liftJoints(), {}));
  const std::string lift = write("lift.yaml", R"(name: lift
robot: {file: lift.urdf, task_space: translation}
start: [0.1, 0, 0, 0]
)");
  EXPECT_EQ(loadScene(lift).robot.task_space, TaskSpace::kTranslation);
  EXPECT_EQ(loadScene(lift).robot.joints[0].type, JointType::kPrismatic);
  // the conditioning limitation holds with a lift (its gradient counts slides: limitation
  // builder tests)
  const std::string conditioned = write("conditioned.yaml", R"(name: lift
robot: {file: lift.urdf, task_space: translation}
start: [0.1, 0, 0, 0]
limitations: {conditioning: true}
)");
  EXPECT_TRUE(loadScene(conditioned).limitations.conditioning_limitation);
  // a YAML robot has no chain to choose
  UrdfOptions tip;
  tip.tip_link = "hand";
  const std::string ur5 = std::string(GLISSADE_TEST_ASSET_DIR) + "/robots/ur5.yaml";
  try {
    loadRobotFile(ur5, tip);
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), ur5 + ": tip: hand: expected a URDF or MJCF robot (a glissade YAML robot is one chain already)");
  }
}

}  // namespace urdf_world_test
}  // namespace glissade
