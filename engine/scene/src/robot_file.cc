#include "glissade/scene/robot_file.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "glissade/geometry/collision_points.h"
#include "glissade/io/yaml_reader.h"
#include "glissade/scene/mjcf_robot.h"
#include "glissade/scene/urdf_robot.h"

namespace glissade {
namespace {

// Standard Denavit-Hartenberg link transform after the joint rotation: Tz(d) Tx(a) Rx(alpha).
Eigen::Isometry3d dhFixedTransform(double d, double a, double alpha) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(0, 0, d));
  X.translate(Eigen::Vector3d(a, 0, 0));
  X.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  return X;
}

Eigen::Matrix3d readInertia(const YamlField& f) {
  // [ixx, iyy, izz] or [ixx, iyy, izz, ixy, ixz, iyz], about the CoM in link axes
  const std::size_t n = f.size();
  if (n != 3 && n != 6) f.fail("[ixx, iyy, izz] or [ixx, iyy, izz, ixy, ixz, iyz] in kg m^2");
  Eigen::VectorXd v = f.asVector(static_cast<int>(n));
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  I.diagonal() = v.head<3>();
  if (n == 6) {
    I(0, 1) = I(1, 0) = v[3];
    I(0, 2) = I(2, 0) = v[4];
    I(1, 2) = I(2, 1) = v[5];
  }
  for (int i = 0; i < 3; ++i) {
    if (I(i, i) < 0) f.fail("non-negative principal moments");
  }
  // a physical inertia is positive semi-definite and obeys the triangle inequality
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  const Eigen::Vector3d e = eig.eigenvalues();
  if (e.minCoeff() < -1e-12 || e[0] + e[1] < e[2] - 1e-12) {
    f.fail("a physical inertia (positive, triangle inequality on principal moments)");
  }
  return I;
}

JointModel readJoint(const YamlField& f, bool dh, Eigen::Isometry3d* X_after) {
  f.expectKeys({"name", "dh", "origin", "sign", "offset", "limits", "continuous", "speed_limit",
                "torque_limit", "acceleration_limit"});
  JointModel j;
  j.name = f["name"].asString();
  if (dh) {
    const YamlField p = f["dh"];
    p.expectKeys({"d", "a", "alpha"});
    *X_after = dhFixedTransform(p["d"].asDouble(), p["a"].asDouble(), p["alpha"].asAngle());
  } else {
    j.X_parent_joint = f["origin"].asPose();
  }
  if (f.has("sign")) {
    const double s = f["sign"].asDouble();
    if (s != 1.0 && s != -1.0) f["sign"].fail("1 or -1");
    j.sign = s;
  }
  if (f.has("offset")) j.offset = f["offset"].asAngle();
  j.continuous = f.has("continuous") && f["continuous"].asBool();
  if (!j.continuous) {
    const YamlField lim = f["limits"];
    lim.expectKeys({"lower", "upper"});
    j.q_min = lim["lower"].asAngle();
    j.q_max = lim["upper"].asAngle();
    if (!(j.q_min < j.q_max)) lim["upper"].fail("an upper limit above the lower limit");
  } else if (f.has("limits")) {
    f["limits"].fail("no limits on a continuous joint");
  }
  j.qd_max = f["speed_limit"].asDoubleIn(1e-6, 100.0, "a speed limit in (0, 100] rad/s");
  j.torque_max = f["torque_limit"].asDoubleIn(0.0, 1e5, "a torque limit in [0, 1e5] N m");
  if (f.has("acceleration_limit")) {
    j.qdd_max = f["acceleration_limit"].asDoubleIn(1e-3, 1e5,
                                                    "an acceleration limit in [1e-3, 1e5] rad/s^2");
  }
  return j;
}

LinkModel readLink(const YamlField& f) {
  f.expectKeys({"name", "mass", "com", "inertia", "capsules"});
  LinkModel l;
  l.name = f["name"].asString();
  l.mass = f["mass"].asDoubleIn(0.0, 1e4, "a mass in [0, 1e4] kg");
  if (f.has("com")) l.p_L_com = f["com"].asVector3();
  if (f.has("inertia")) l.I_com = readInertia(f["inertia"]);
  if (f.has("capsules")) {
    const YamlField caps = f["capsules"];
    for (std::size_t i = 0; i < caps.size(); ++i) {
      const YamlField c = caps.at(i);
      c.expectKeys({"from", "to", "radius"});
      CapsuleModel cap;
      cap.p_L_a = c["from"].asVector3();
      cap.p_L_b = c["to"].asVector3();
      cap.radius = c["radius"].asDoubleIn(1e-4, 1.0, "a radius in [1e-4, 1] m");
      l.capsules.push_back(cap);
    }
  }
  return l;
}

// Spheres along every capsule axis, at most `spacing` apart, ends included (thesis Fig. 3.3).
void placeCollisionPoints(const YamlField& f, RobotModel* robot) {
  f.expectKeys({"spacing"});
  const double spacing = f["spacing"].asDoubleIn(1e-3, 1.0, "a spacing in [1e-3, 1] m");
  for (int i = 0; i < robot->link_count(); ++i) {
    for (const CapsuleModel& cap : robot->links[i].capsules) {
      if (spacing > cap.radius) {
        f["spacing"].fail("a spacing no larger than every link radius (" +
                          std::to_string(cap.radius) + " m on link " + robot->links[i].name +
                          "), so that the spheres cover the links");
      }
      if (!placeSpheresAlongCapsule(i, cap, spacing, &robot->points)) {
        f["spacing"].fail("a spacing that puts at most 10,000 spheres along each capsule (link " +
                          robot->links[i].name + "'s is " +
                          std::to_string((cap.p_L_b - cap.p_L_a).norm()) + " m long)");
      }
    }
  }
}

SingularityModel readSingularity(const YamlField& f, const RobotModel& robot) {
  f.expectKeys({"name", "kind", "joint", "values", "link", "point", "tolerance"});
  SingularityModel s;
  s.name = f["name"].asString();
  const std::string kind = f["kind"].asString();
  const int n = robot.dof();
  const int joint = f["joint"].asInt();
  if (joint < 1 || joint > n) f["joint"].fail("a joint number in 1.." + std::to_string(n));
  s.joint = joint - 1;
  if (kind == "joint_value") {
    const YamlField values = f["values"];
    for (std::size_t i = 0; i < values.size(); ++i) s.values.push_back(values.at(i).asAngle());
    if (s.values.empty()) values.fail("at least one singular joint value");
    s.kind = SingularityModel::Kind::kJointValue;
    s.tolerance = f["tolerance"].asAngle();
  } else if (kind == "point_plane") {
    if (joint >= n) f["joint"].fail("a joint number in 1.." + std::to_string(n - 1));
    const int link = f["link"].asInt();
    if (link < 1 || link > n) f["link"].fail("a link number in 1.." + std::to_string(n));
    s.link = link - 1;
    s.p_L = f["point"].asVector3();
    s.kind = SingularityModel::Kind::kPointPlane;
    s.tolerance = f["tolerance"].asDouble();
  } else {
    f["kind"].fail("joint_value or point_plane");
  }
  if (!(s.tolerance > 0)) f["tolerance"].fail("a positive tolerance");
  return s;
}

}  // namespace

RobotModel parseRobot(const std::string& text, const std::string& name) {
  const YamlField root = YamlField::loadString(text, name);
  root.expectKeys({"name", "description", "task_space", "kinematics", "joints", "tool", "links",
                   "collision_points", "singularities"});
  RobotModel robot;
  robot.source = name;
  robot.name = root["name"].asString();
  const std::string task = root["task_space"].asString();
  if (task == "twist") {
    robot.task_space = TaskSpace::kTwist;
  } else if (task == "translation") {
    robot.task_space = TaskSpace::kTranslation;
  } else {
    root["task_space"].fail("twist or translation");
  }
  const std::string convention = root["kinematics"].asString();
  if (convention != "dh" && convention != "origins") root["kinematics"].fail("dh or origins");
  const bool dh = convention == "dh";

  // joints: in DH form, the transform after joint i is the origin of joint i+1
  const YamlField joints = root["joints"];
  const std::size_t n = joints.size();
  if (n < 1 || n > static_cast<std::size_t>(kMaxDof)) {
    joints.fail("1 to " + std::to_string(kMaxDof) + " joints");
  }
  Eigen::Isometry3d X_next = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Isometry3d X_after = Eigen::Isometry3d::Identity();
    JointModel j = readJoint(joints.at(i), dh, &X_after);
    if (dh) {
      j.X_parent_joint = X_next;
      X_next = X_after;
    }
    robot.joints.push_back(j);
  }
  const Eigen::Isometry3d X_tool =
      root.has("tool") ? root["tool"].asPose() : Eigen::Isometry3d::Identity();
  robot.X_Ln_E = dh ? X_next * X_tool : X_tool;
  if (robot.task_space == TaskSpace::kTwist && n < 6) {
    root["task_space"].fail("translation for a robot with fewer than 6 joints");
  }
  if (robot.task_space == TaskSpace::kTranslation && n < 3) {
    root["joints"].fail("at least 3 joints for a translation task");
  }

  const YamlField links = root["links"];
  if (links.size() != n) links.fail("one link per joint (" + std::to_string(n) + ")");
  for (std::size_t i = 0; i < n; ++i) robot.links.push_back(readLink(links.at(i)));

  if (root.has("collision_points")) placeCollisionPoints(root["collision_points"], &robot);
  if (root.has("singularities")) {
    const YamlField sing = root["singularities"];
    for (std::size_t i = 0; i < sing.size(); ++i) {
      robot.singularities.push_back(readSingularity(sing.at(i), robot));
    }
  }
  return robot;
}

RobotModel loadRobotFile(const std::string& path) { return loadRobotFile(path, UrdfOptions{}); }

RobotModel loadRobotFile(const std::string& path, const UrdfOptions& urdf) {
  // a URDF arm (or the advice to expand a xacro file into one)
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".urdf" || extension == ".xacro") return loadUrdfRobot(path, urdf);
  // an MJCF model (MuJoCo's XML: <mujoco> first), or a URDF in a .xml file
  if (isMjcfFile(path)) return loadMjcfRobot(path, urdf);
  if (extension == ".xml") return loadUrdfRobot(path, urdf);
  if (!urdf.base_link.empty() || !urdf.tip_link.empty() || !urdf.joint_positions.empty()) {
    const std::string field = !urdf.base_link.empty() ? "base" : !urdf.tip_link.empty() ? "tip" : "joint_positions";
    const std::string value = !urdf.base_link.empty() ? urdf.base_link : urdf.tip_link;
    throw InputError(path, 0, field, value,
                     "a URDF or MJCF robot (a glissade YAML robot is one chain already)");
  }
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "file", path, "a readable robot YAML file");
  std::stringstream text;
  text << in.rdbuf();
  return parseRobot(text.str(), path);
}

bool isFile(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && !ec;
}

std::string assetDirectory() {
  if (const char* env = std::getenv("GLISSADE_ASSETS"); env != nullptr && *env != '\0') {
    return env;
  }
  return GLISSADE_SOURCE_ASSET_DIR;
}

std::string resolveRobotPath(const std::string& name_or_path) {
  if (isFile(name_or_path)) return name_or_path;
  const std::string candidate = assetDirectory() + "/robots/" + name_or_path + ".yaml";
  if (isFile(candidate)) return candidate;
  const std::string urdf = assetDirectory() + "/robots/" + name_or_path + ".urdf";
  if (isFile(urdf)) return urdf;
  // a file name under assets/robots/ ("ur5.urdf")
  const std::string named = assetDirectory() + "/robots/" + name_or_path;
  if (isFile(named)) return named;
  throw InputError("robot: " + name_or_path +
                   ": expected a robot file or a name in " + assetDirectory() + "/robots/");
}

}  // namespace glissade
