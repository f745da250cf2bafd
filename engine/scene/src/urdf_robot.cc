#include "glissade/scene/urdf_robot.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <vector>

#include <Eigen/Eigenvalues>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "glissade/geometry/collision_points.h"
#include "glissade/geometry/convex_decomposition.h"
#include "glissade/geometry/enclosing_capsule.h"
#include "glissade/io/input_error.h"
#include "glissade/io/mesh_file.h"

namespace glissade {
namespace {

// The file being read, for errors that point at one of its elements.
struct UrdfSource {
  std::string path;
  std::string text;

  // Line of the first <tag ...> element with name="NAME" (1-based), or 0 if not found.
  int lineOf(const std::string& tag, const std::string& name) const {
    const std::string open = "<" + tag;
    for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
      const std::size_t after = at + open.size();
      if (after >= text.size() || !std::isspace(static_cast<unsigned char>(text[after]))) continue;
      const std::string element = text.substr(at, text.find('>', at) - at);
      if (element.find("name=\"" + name + "\"") != std::string::npos ||
          element.find("name='" + name + "'") != std::string::npos) {
        return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
      }
    }
    return 0;
  }

  // Rejects FIELD of the element <tag name="NAME">: "FILE:LINE: tag NAME: FIELD: VALUE: ...".
  [[noreturn]] void fail(const std::string& tag, const std::string& name, const std::string& field,
                         const std::string& value, const std::string& expected) const {
    throw InputError(path, lineOf(tag, name), tag + " " + name + ": " + field, value, expected);
  }
};

std::string number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                  pose.rotation.z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

std::string jointTypeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

// A piece of a rigid body: mass, centre of mass and inertia about it, in the body's frame.
struct MassPart {
  double mass = 0.0;                                  // [kg]
  Eigen::Vector3d p_L_com = Eigen::Vector3d::Zero();  // [m]
  Eigen::Matrix3d I_com = Eigen::Matrix3d::Zero();    // [kg m^2]
};

// The file a URDF <mesh filename> names: "package://PKG/REST" in a directory PKG found on
// $ROS_PACKAGE_PATH or above the URDF file, "file://PATH", or a path relative to the URDF file.
// Empty when it cannot be found.
std::string meshPath(const UrdfSource& src, const std::string& filename) {
  namespace fs = std::filesystem;
  const fs::path urdf_dir = fs::absolute(src.path).parent_path();
  auto existing = [](const fs::path& p) { return fs::is_regular_file(p) ? p.string() : std::string(); };
  const std::string package = "package://", file = "file://";
  if (filename.rfind(file, 0) == 0) return existing(filename.substr(file.size()));
  if (filename.rfind(package, 0) != 0) {
    const fs::path p(filename);
    return existing(p.is_absolute() ? p : urdf_dir / p);
  }
  const std::string rest = filename.substr(package.size());
  const std::size_t slash = rest.find('/');
  if (slash == std::string::npos) return "";
  const std::string name = rest.substr(0, slash), inside = rest.substr(slash + 1);
  std::vector<fs::path> roots;
  if (const char* ros = std::getenv("ROS_PACKAGE_PATH")) {
    std::stringstream dirs(ros);
    for (std::string dir; std::getline(dirs, dir, ':');) {
      if (!dir.empty()) roots.emplace_back(dir);
    }
  }
  // the package's own directory, as a description package is laid out (PKG/urdf/robot.urdf)
  for (fs::path up = urdf_dir; !up.empty(); up = up.parent_path()) {
    if (up.filename() == name) roots.push_back(up.parent_path());
    if (up == up.parent_path()) break;
  }
  for (const fs::path& root : roots) {
    if (std::string found = existing(root / name / inside); !found.empty()) return found;
  }
  return "";
}

// The capsules containing one collision element, in the element's own frame: a primitive gives
// one; a mesh goes through the convex decomposition of scans (at most options.mesh_parts
// convex parts, each enclosing its share of the mesh's vertices within a margin) and each part
// becomes the capsule that encloses it, so that the capsules enclose every mesh vertex.
std::vector<CapsuleModel> collisionCapsules(const UrdfSource& src, const urdf::Link& link,
                                            std::size_t k, const urdf::Geometry& geometry,
                                            const UrdfOptions& options) {
  const std::string field = "collision " + std::to_string(k);
  std::vector<CapsuleModel> capsules;
  if (geometry.type == urdf::Geometry::MESH) {
    const auto& m = static_cast<const urdf::Mesh&>(geometry);
    const std::string path = meshPath(src, m.filename);
    if (path.empty()) {
      src.fail("link", link.name, field + " mesh", m.filename,
               "a mesh file (package://PKG/... on $ROS_PACKAGE_PATH or above the URDF, "
               "file://PATH, or a path relative to the URDF)");
    }
    const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
    if (!scale.allFinite() || scale.minCoeff() <= 0.0) {
      src.fail("link", link.name, field + " mesh scale",
               number(scale.x()) + " " + number(scale.y()) + " " + number(scale.z()),
               "three positive factors");
    }
    TriangleSoup mesh;
    std::vector<ConvexPart> parts;
    try {
      mesh = readMeshFile(path);
      for (Eigen::Vector3d& v : mesh.vertices) v = v.cwiseProduct(scale);
      DecompositionOptions decomposition;
      decomposition.max_parts = options.mesh_parts;
      parts = decomposeConvex(mesh, decomposition, nullptr);
    } catch (const InputError& e) {
      src.fail("link", link.name, field + " mesh", m.filename, std::string("a mesh assimp can read (") + e.what() + ")");
    }
    for (const ConvexPart& part : parts) capsules.push_back(enclosingCapsule(part.points, part.margin));
  } else {
    CapsuleModel cap;
    if (geometry.type == urdf::Geometry::CYLINDER) {
      // URDF cylinders lie along their local z: the capsule on that axis covers them
      const auto& c = static_cast<const urdf::Cylinder&>(geometry);
      cap.p_L_a = Eigen::Vector3d(0, 0, -0.5 * c.length);
      cap.p_L_b = Eigen::Vector3d(0, 0, 0.5 * c.length);
      cap.radius = c.radius;
    } else if (geometry.type == urdf::Geometry::SPHERE) {
      cap.radius = static_cast<const urdf::Sphere&>(geometry).radius;
    } else {
      // a box: along its longest axis, wide enough for the cross-section's diagonal
      const auto& b = static_cast<const urdf::Box&>(geometry);
      const Eigen::Vector3d dim(b.dim.x, b.dim.y, b.dim.z);
      Eigen::Index longest = 0;
      dim.maxCoeff(&longest);
      cap.p_L_a = -0.5 * dim[longest] * Eigen::Vector3d::Unit(longest);
      cap.p_L_b = 0.5 * dim[longest] * Eigen::Vector3d::Unit(longest);
      cap.radius = 0.5 * std::sqrt(dim.squaredNorm() - dim[longest] * dim[longest]);
    }
    capsules.push_back(cap);
  }
  for (const CapsuleModel& cap : capsules) {
    if (!(cap.radius >= 1e-4 && cap.radius <= 1.0)) {
      src.fail("link", link.name, field + " radius", number(cap.radius), "a radius in [1e-4, 1] m");
    }
  }
  return capsules;
}

// The inertial element of `link` in the body frame L, where the link's frame is X_L_U.
MassPart readInertial(const UrdfSource& src, const urdf::Link& link,
                      const Eigen::Isometry3d& X_L_U) {
  MassPart part;
  if (!link.inertial) return part;
  const urdf::Inertial& in = *link.inertial;
  if (!(in.mass >= 0.0 && in.mass <= 1e4)) {
    src.fail("link", link.name, "mass", number(in.mass), "a mass in [0, 1e4] kg");
  }
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  // a physical inertia is positive semi-definite and obeys the triangle inequality
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  if (!I.allFinite() || e.minCoeff() < -1e-12 || e[0] + e[1] < e[2] - 1e-12) {
    src.fail("link", link.name, "inertia",
             number(in.ixx) + " " + number(in.iyy) + " " + number(in.izz) + " " +
                 number(in.ixy) + " " + number(in.ixz) + " " + number(in.iyz),
             "a physical inertia (positive, triangle inequality on principal moments)");
  }
  // the inertial frame's axes (origin rpy) and then glissade's link axes
  const Eigen::Isometry3d X_L_I = X_L_U * toIsometry(in.origin);
  part.mass = in.mass;
  part.p_L_com = X_L_I.translation();
  part.I_com = X_L_I.linear() * I * X_L_I.linear().transpose();
  return part;
}

// The rigid body that glissade's link frame L carries: `child` (whose frame is X_L_U in L) and
// every link hanging from it by fixed joints, merged into one mass and one set of capsules.
LinkModel readBody(const UrdfSource& src, const urdf::Link& child, const Eigen::Isometry3d& X_L_U,
                   const UrdfOptions& options) {
  LinkModel body;
  body.name = child.name;
  std::vector<MassPart> parts;
  std::function<void(const urdf::Link&, const Eigen::Isometry3d&)> visit =
      [&](const urdf::Link& link, const Eigen::Isometry3d& X_L_link) {
        parts.push_back(readInertial(src, link, X_L_link));
        for (std::size_t k = 0; k < link.collision_array.size(); ++k) {
          const urdf::Collision& c = *link.collision_array[k];
          if (!c.geometry) {
            src.fail("link", link.name, "collision " + std::to_string(k), "", "a geometry");
          }
          const Eigen::Isometry3d X_L_C = X_L_link * toIsometry(c.origin);
          for (const CapsuleModel& local : collisionCapsules(src, link, k, *c.geometry, options)) {
            body.capsules.push_back({X_L_C * local.p_L_a, X_L_C * local.p_L_b, local.radius});
          }
        }
        // links on fixed joints move with this one
        for (const urdf::JointSharedPtr& j : link.child_joints) {
          if (j->type != urdf::Joint::FIXED) continue;
          for (const urdf::LinkSharedPtr& next : link.child_links) {
            if (next->name == j->child_link_name) {
              visit(*next, X_L_link * toIsometry(j->parent_to_joint_origin_transform));
            }
          }
        }
      };
  visit(child, X_L_U);

  // total mass, combined centre of mass, inertia about it (parallel axes)
  for (const MassPart& p : parts) {
    body.mass += p.mass;
    body.p_L_com += p.mass * p.p_L_com;
  }
  if (body.mass > 0) body.p_L_com /= body.mass;
  if (parts.size() == 1) body.p_L_com = parts[0].p_L_com;  // exact for a single part
  for (const MassPart& p : parts) {
    const Eigen::Vector3d d = p.p_L_com - body.p_L_com;
    body.I_com +=
        p.I_com + p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  if (body.mass > 1e4) {
    src.fail("link", child.name, "mass", number(body.mass), "a mass in [0, 1e4] kg");
  }
  return body;
}

// The joint model of a revolute or continuous URDF joint, limits included.
JointModel readJointLimits(const UrdfSource& src, const urdf::Joint& joint,
                           const UrdfOptions& options) {
  JointModel j;
  j.name = joint.name;
  j.continuous = joint.type == urdf::Joint::CONTINUOUS;
  const urdf::JointLimits* lim = joint.limits.get();
  if (!j.continuous) {
    if (lim == nullptr) src.fail("joint", joint.name, "limit", "", "lower and upper limits");
    if (!(lim->lower < lim->upper) || !std::isfinite(lim->lower) || !std::isfinite(lim->upper)) {
      src.fail("joint", joint.name, "limit", number(lim->lower) + " .. " + number(lim->upper),
               "an upper limit above the lower limit");
    }
    j.q_min = lim->lower;
    j.q_max = lim->upper;
  }
  j.qd_max = lim != nullptr && lim->velocity > 0 ? lim->velocity : options.default_speed_limit;
  if (!(j.qd_max > 1e-6 && j.qd_max <= 100.0)) {
    src.fail("joint", joint.name, "limit velocity", number(j.qd_max),
             "a speed limit in (0, 100] rad/s");
  }
  j.torque_max = lim != nullptr && lim->effort > 0 ? lim->effort : options.default_torque_limit;
  if (!(j.torque_max >= 0.0 && j.torque_max <= 1e5)) {
    src.fail("joint", joint.name, "limit effort", number(j.torque_max),
             "a torque limit in [0, 1e5] N m");
  }
  if (joint.mimic) {
    src.fail("joint", joint.name, "mimic", joint.mimic->joint_name, "an independent joint");
  }
  return j;
}

std::vector<std::string> linkNames(const urdf::ModelInterface& model) {
  std::vector<urdf::LinkSharedPtr> links;
  model.getLinks(links);
  std::vector<std::string> names;
  for (const auto& l : links) names.push_back(l->name);
  std::sort(names.begin(), names.end());
  return names;
}

// The named link, or an InputError listing the links.
urdf::LinkConstSharedPtr findLink(const UrdfSource& src, const urdf::ModelInterface& model,
                                  const std::string& option, const std::string& name) {
  urdf::LinkConstSharedPtr link = model.getLink(name);
  if (!link) {
    throw InputError(src.path, 0, option, name,
                     "a link of the URDF (" + joined(linkNames(model)) + ")");
  }
  return link;
}

// The joints from `base` to the tip, base first.
std::vector<urdf::JointConstSharedPtr> chainJoints(const UrdfSource& src,
                                                   const urdf::ModelInterface& model,
                                                   const urdf::Link& base,
                                                   const std::string& tip_name) {
  // the tip: given, or the only leaf below the base
  urdf::LinkConstSharedPtr tip;
  if (!tip_name.empty()) {
    tip = findLink(src, model, "tip_link", tip_name);
  } else {
    std::vector<std::string> leaves;
    std::function<void(const urdf::Link&)> visit = [&](const urdf::Link& l) {
      if (l.child_links.empty()) leaves.push_back(l.name);
      for (const auto& c : l.child_links) visit(*c);
    };
    visit(base);
    if (leaves.size() != 1) {
      throw InputError(src.path, 0, "tip_link", "",
                       "a tip link, since the tree below " + base.name + " has the leaves " +
                           joined(leaves));
    }
    tip = model.getLink(leaves[0]);
  }
  // walk up from the tip to the base
  std::vector<urdf::JointConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr l = tip; l->name != base.name; l = l->getParent()) {
    if (!l->parent_joint || !l->getParent()) {
      throw InputError(src.path, src.lineOf("link", tip->name), "tip_link", tip->name,
                       "a link below the base link " + base.name);
    }
    chain.push_back(l->parent_joint);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// Spheres along every capsule axis, at most min(spacing, radius) apart, ends included.
void placeCollisionPoints(const UrdfSource& src, double spacing, RobotModel* robot) {
  for (int i = 0; i < robot->dof(); ++i) {
    for (const CapsuleModel& cap : robot->links[i].capsules) {
      const double step = std::min(spacing, cap.radius);
      if (!placeSpheresAlongCapsule(i, cap, step, &robot->points)) {
        src.fail("link", robot->links[i].name, "collision length", number((cap.p_L_b - cap.p_L_a).norm()),
                 "a capsule that at most 10,000 spheres " + number(step) + " m apart cover");
      }
    }
  }
}

void checkOptions(const std::string& path, const UrdfOptions& o) {
  if (!(o.point_spacing >= 1e-3 && o.point_spacing <= 1.0)) {
    throw InputError(path, 0, "point_spacing", number(o.point_spacing), "a spacing in [1e-3, 1] m");
  }
  if (!(o.default_speed_limit > 1e-6 && o.default_speed_limit <= 100.0)) {
    throw InputError(path, 0, "default_speed_limit", number(o.default_speed_limit),
                     "a speed limit in (0, 100] rad/s");
  }
  if (o.mesh_parts < 1 || o.mesh_parts > 64) {
    throw InputError(path, 0, "mesh_parts", std::to_string(o.mesh_parts), "1 to 64 capsules per mesh");
  }
  if (!(o.default_torque_limit >= 0.0 && o.default_torque_limit <= 1e5)) {
    throw InputError(path, 0, "default_torque_limit", number(o.default_torque_limit),
                     "a torque limit in [0, 1e5] N m");
  }
}

}  // namespace

RobotModel loadUrdfRobot(const std::string& path, const UrdfOptions& options) {
  checkOptions(path, options);
  UrdfSource src{path, ""};
  {
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "file", path, "a readable URDF robot description");
    std::stringstream text;
    text << in.rdbuf();
    src.text = text.str();
  }
  // urdfdom prints its own diagnostic to the console and returns null
  urdf::ModelInterfaceSharedPtr model;
  try {
    // TinyXML 2.6 (under urdfdom) steps over a UTF-8 lead byte's whole length, so a file ending
    // in one makes it read past the terminating NUL (found by fuzz_urdf under ASan: a heap
    // overflow read in TiXmlBase::ReadName); NULs after the text stop it within the buffer
    model = urdf::parseURDF(src.text + std::string(8, '\0'));
  } catch (const std::exception& e) {
    throw InputError(path, 0, "file", path,
                     std::string("a URDF robot description (") + e.what() + ")");
  }
  if (!model || !model->getRoot()) {
    throw InputError(path, 0, "file", path,
                     "a URDF robot description (well-formed XML that urdfdom accepts)");
  }

  // the chain from the base to the tip
  const urdf::LinkConstSharedPtr base = options.base_link.empty()
                                            ? model->getRoot()
                                            : findLink(src, *model, "base_link", options.base_link);
  const std::vector<urdf::JointConstSharedPtr> chain =
      chainJoints(src, *model, *base, options.tip_link);

  RobotModel robot;
  robot.name = model->getName();
  robot.source = path;
  robot.task_space = options.task_space;
  // X_G_U: the current URDF frame in the last glissade link frame (the base: identical)
  Eigen::Isometry3d X_G_U = Eigen::Isometry3d::Identity();
  for (const urdf::JointConstSharedPtr& joint : chain) {
    const Eigen::Isometry3d X_origin = toIsometry(joint->parent_to_joint_origin_transform);
    if (!X_origin.matrix().allFinite()) {
      src.fail("joint", joint->name, "origin", "", "a finite xyz and rpy");
    }
    if (joint->type == urdf::Joint::FIXED) {
      // folded into the next joint's transform (or the end effector)
      X_G_U = X_G_U * X_origin;
      continue;
    }
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS) {
      src.fail("joint", joint->name, "type", jointTypeName(joint->type),
               "revolute, continuous or fixed");
    }
    // glissade's link frame: the child frame turned so that z is the joint axis
    const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-9) {
      src.fail("joint", joint->name, "axis",
               number(axis.x()) + " " + number(axis.y()) + " " + number(axis.z()),
               "a non-zero axis");
    }
    Eigen::Isometry3d R_U_G = Eigen::Isometry3d::Identity();
    R_U_G.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized())
            .toRotationMatrix();
    JointModel j = readJointLimits(src, *joint, options);
    j.X_parent_joint = X_G_U * X_origin * R_U_G;
    robot.joints.push_back(j);
    X_G_U = R_U_G.inverse();
    robot.links.push_back(readBody(src, *model->getLink(joint->child_link_name), X_G_U, options));
  }
  robot.X_Ln_E = X_G_U;

  // the checks a YAML robot gets
  const int n = robot.dof();
  const std::string chain_name =
      base->name + " to " + (chain.empty() ? base->name : chain.back()->child_link_name);
  if (n < 1 || n > kMaxDof) {
    throw InputError(path, 0, "chain", chain_name,
                     "1 to " + std::to_string(kMaxDof) + " revolute or continuous joints (found " +
                         std::to_string(n) + ")");
  }
  if (robot.task_space == TaskSpace::kTwist && n < 6) {
    throw InputError(path, 0, "task_space", "twist",
                     "translation for a robot with fewer than 6 joints (" + chain_name + " has " +
                         std::to_string(n) + ")");
  }
  if (robot.task_space == TaskSpace::kTranslation && n < 3) {
    throw InputError(path, 0, "chain", chain_name, "at least 3 joints for a translation task");
  }
  placeCollisionPoints(src, options.point_spacing, &robot);
  return robot;
}

}  // namespace glissade
