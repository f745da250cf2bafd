#include "glissade/scene/urdf_robot.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <system_error>
#include <vector>

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "glissade/io/input_error.h"
#include "glissade/scene/mesh_capsules_cache.h"

#include "chain_parts.h"

namespace glissade {
namespace {

// The file being read, for errors that point at one of its elements.
struct UrdfSource {
  std::string path;
  std::string text;

  // Line of the first <tag ...> element with name="NAME" (1-based), or 0 if not found.
  int lineOf(const std::string& tag, const std::string& name) const {
    return chain_parts::elementLine(text, tag, name);
  }

  // Line of the first `needle` inside the k-th <collision> element (0-based) of <link
  // name="NAME"> (1-based), or the link's own line if it is not found there.
  int lineOfCollision(const std::string& link, std::size_t k, const std::string& needle) const {
    const int element = lineOf("link", link);
    if (element == 0) return 0;
    std::size_t at = 0;
    for (int line = 1; line < element && at != std::string::npos; ++line) at = text.find('\n', at) + 1;
    const std::size_t end = text.find("</link>", at);
    for (std::size_t n = 0; at != std::string::npos; ++n) {
      at = text.find("<collision", at);
      if (at == std::string::npos || at > end) return element;
      if (n == k) break;
      ++at;
    }
    const std::size_t found = text.find(needle, at);
    if (found == std::string::npos || found > end) return element;
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + found, '\n'));
  }

  // Rejects FIELD of the element <tag name="NAME">: "FILE:LINE: tag NAME: FIELD: VALUE: ...".
  [[noreturn]] void fail(const std::string& tag, const std::string& name, const std::string& field,
                         const std::string& value, const std::string& expected) const {
    throw InputError(path, lineOf(tag, name), tag + " " + name + ": " + field, value, expected);
  }
};

using chain_parts::joined;
using chain_parts::MassPart;
using chain_parts::number;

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

// Whether a path is a regular file, a directory, missing (or something else), or a symbolic link
// that loops.
enum class PathState { kFile, kDirectory, kMissing, kLoop };

PathState pathState(const std::filesystem::path& p) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(p, ec);
  if (ec) {
    return ec == std::errc::too_many_symbolic_link_levels ? PathState::kLoop : PathState::kMissing;
  }
  if (std::filesystem::is_regular_file(status)) return PathState::kFile;
  if (std::filesystem::is_directory(status)) return PathState::kDirectory;
  return PathState::kMissing;
}

// The directories of a colon-separated environment variable, in order.
std::vector<std::filesystem::path> pathList(const char* variable) {
  std::vector<std::filesystem::path> dirs;
  if (const char* value = std::getenv(variable)) {
    std::stringstream list(value);
    for (std::string dir; std::getline(list, dir, ':');) {
      if (!dir.empty()) dirs.emplace_back(dir);
    }
  }
  return dirs;
}

// The file a URDF <mesh filename> names, or why there is none.
struct MeshLookup {
  std::string path;      // the mesh file (empty: not found)
  std::string expected;  // what was expected, with what was looked at
};

// "package://PKG/REST" in the package directory PKG: a directory of $ROS_PACKAGE_PATH named PKG
// or holding PKG, <prefix>/share/PKG for a prefix of $AMENT_PREFIX_PATH, or a directory named
// PKG, or holding PKG, beside or above the URDF file (as description packages are laid out:
// PKG/urdf/robot.urdf); "file://PATH"; or a path relative to the URDF file.
MeshLookup findMesh(const UrdfSource& src, const std::string& filename) {
  namespace fs = std::filesystem;
  const fs::path urdf_dir = fs::absolute(src.path).parent_path();
  auto checked = [](const fs::path& p, const std::string& what) -> MeshLookup {
    switch (pathState(p)) {
      case PathState::kFile: return {p.string(), ""};
      case PathState::kLoop:
        return {"", "a mesh file (" + p.string() + ", " + what + ", is a symbolic link that loops)"};
      default: return {"", "a mesh file (" + p.string() + ", " + what + ", is not a file)"};
    }
  };
  const std::string package = "package://", file = "file://";
  if (filename.rfind(file, 0) == 0) return checked(filename.substr(file.size()), "its path");
  if (filename.rfind(package, 0) != 0) {
    const fs::path p(filename);
    return checked(p.is_absolute() ? p : urdf_dir / p, "relative to the URDF");
  }
  const std::string rest = filename.substr(package.size());
  const std::size_t slash = rest.find('/');
  if (slash == std::string::npos || slash == 0) {
    return {"", "package://PKG/PATH (a package name, then the file's path in it)"};
  }
  const std::string name = rest.substr(0, slash), inside = rest.substr(slash + 1);
  // the package's candidate directories, in the order ROS looks
  std::vector<fs::path> candidates;
  for (const fs::path& dir : pathList("ROS_PACKAGE_PATH")) {
    if (dir.filename() == name) candidates.push_back(dir);
    candidates.push_back(dir / name);
  }
  for (const fs::path& prefix : pathList("AMENT_PREFIX_PATH")) candidates.push_back(prefix / "share" / name);
  for (fs::path up = urdf_dir; !up.empty(); up = up.parent_path()) {
    if (up.filename() == name) candidates.push_back(up);
    candidates.push_back(up / name);
    if (up == up.parent_path()) break;
  }
  std::string found_packages;
  for (const fs::path& dir : candidates) {
    const PathState state = pathState(dir);
    if (state == PathState::kLoop) {
      return {"", "a package directory (" + dir.string() + " is a symbolic link that loops)"};
    }
    if (state != PathState::kDirectory) continue;
    const MeshLookup in_package = checked(dir / inside, "in package " + name);
    if (!in_package.path.empty()) return in_package;
    if (pathState(dir / inside) == PathState::kLoop) return in_package;
    found_packages += (found_packages.empty() ? "" : ", ") + dir.string();
  }
  if (!found_packages.empty()) {
    return {"", "a mesh file " + inside + " in package " + name + " (found at " + found_packages +
                    ", without it)"};
  }
  const char* ros = std::getenv("ROS_PACKAGE_PATH");
  const char* ament = std::getenv("AMENT_PREFIX_PATH");
  return {"", "a package " + name + " on ROS_PACKAGE_PATH (" + (ros ? ros : "unset") +
                  "), as share/" + name + " of AMENT_PREFIX_PATH (" + (ament ? ament : "unset") +
                  "), or beside or above the URDF (" + urdf_dir.string() + ")"};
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
    const int line = src.lineOfCollision(link.name, k, m.filename);
    const MeshLookup found = findMesh(src, m.filename);
    if (found.path.empty()) {
      throw InputError(src.path, line, "link " + link.name + ": " + field + " mesh", m.filename,
                       found.expected);
    }
    const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
    if (!scale.allFinite() || scale.minCoeff() <= 0.0) {
      throw InputError(src.path, line, "link " + link.name + ": " + field + " mesh scale",
                       number(scale.x()) + " " + number(scale.y()) + " " + number(scale.z()),
                       "three positive factors");
    }
    MeshCapsulesRecipe recipe;
    recipe.mesh = found.path;
    recipe.scale = scale;
    recipe.max_capsules = options.mesh_parts;
    try {
      capsules = cachedMeshCapsules(recipe, options.cache_directory);
    } catch (const InputError& e) {
      throw InputError(src.path, line, "link " + link.name + ": " + field + " mesh", m.filename,
                       std::string("a mesh glissade can read (") + e.what() + ")");
    }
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
      cap = chain_parts::boxCapsule(0.5 * Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z));
    }
    capsules.push_back(cap);
  }
  for (const CapsuleModel& cap : capsules) {
    if (!(cap.radius >= 1e-4 && cap.radius <= 1.0)) {
      const bool large_mesh = geometry.type == urdf::Geometry::MESH && cap.radius > 1.0;
      src.fail("link", link.name, field + " radius", number(cap.radius),
               large_mesh ? "a radius in [1e-4, 1] m (a mesh in millimetres needs "
                            "scale=\"0.001 0.001 0.001\")"
                          : "a radius in [1e-4, 1] m");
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

// The position of a joint off the chain, carried as fixed geometry [rad or m]: a mimic joint's
// multiplier * its leader's + offset; another joint's options.joint_positions entry, or 0
// clamped into its limits.
double carriedPosition(const UrdfSource& src, const urdf::ModelInterface& model,
                       const urdf::Joint& joint, const std::set<std::string>& chain,
                       const UrdfOptions& options, int depth = 0) {
  if (joint.mimic) {
    const std::string& leader_name = joint.mimic->joint_name;
    const urdf::JointConstSharedPtr leader = model.getJoint(leader_name);
    if (!leader) src.fail("joint", joint.name, "mimic", leader_name, "a joint of the URDF");
    if (chain.count(leader_name) != 0) {
      src.fail("joint", joint.name, "mimic", leader_name,
               "a leader off the chain (a link that follows chain joint " + leader_name +
                   " cannot be carried as fixed geometry: give a tip link above " + leader_name +
                   ")");
    }
    if (depth > 64 || options.joint_positions.count(joint.name) != 0) {
      src.fail("joint", joint.name, "mimic", leader_name,
               depth > 64 ? "mimic joints that end in an independent joint"
                          : "no stated position for a mimic joint (it follows " + leader_name + ")");
    }
    return joint.mimic->multiplier *
               carriedPosition(src, model, *leader, chain, options, depth + 1) +
           joint.mimic->offset;
  }
  const bool limited = (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::PRISMATIC) &&
                       joint.limits && joint.limits->lower <= joint.limits->upper;
  const auto stated = options.joint_positions.find(joint.name);
  if (stated == options.joint_positions.end()) {
    return limited ? std::clamp(0.0, joint.limits->lower, joint.limits->upper) : 0.0;
  }
  if (!std::isfinite(stated->second) ||
      (limited && (stated->second < joint.limits->lower || stated->second > joint.limits->upper))) {
    src.fail("joint", joint.name, "position", number(stated->second),
             limited ? "a position within its limits [" + number(joint.limits->lower) + ", " +
                           number(joint.limits->upper) + "]"
                     : "a finite position");
  }
  return stated->second;
}

// The pose of a carried joint's child link in its parent link at position `value`.
Eigen::Isometry3d carriedTransform(const urdf::Joint& joint, double value) {
  Eigen::Isometry3d X = toIsometry(joint.parent_to_joint_origin_transform);
  Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  if (!axis.allFinite() || axis.norm() < 1e-9 || value == 0.0) return X;
  axis.normalize();
  if (joint.type == urdf::Joint::PRISMATIC) {
    X.translate(value * axis);
  } else if (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS) {
    X.rotate(Eigen::AngleAxisd(value, axis));
  }
  return X;
}

// The rigid body that glissade's link frame L carries: `child` (whose frame is X_L_U in L),
// every link hanging from it by fixed joints, and every link hanging from those by joints off
// the chain (carried at carriedPosition), merged into one mass and one set of capsules.
LinkModel readBody(const UrdfSource& src, const urdf::ModelInterface& model,
                   const urdf::Link& child, const Eigen::Isometry3d& X_L_U,
                   const std::set<std::string>& chain, const UrdfOptions& options) {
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
        // links on fixed joints move with this one, and so do links off the chain
        for (const urdf::JointSharedPtr& j : link.child_joints) {
          if (j->type != urdf::Joint::FIXED && chain.count(j->name) != 0) continue;
          const Eigen::Isometry3d X_link_next =
              j->type == urdf::Joint::FIXED
                  ? toIsometry(j->parent_to_joint_origin_transform)
                  : carriedTransform(*j, carriedPosition(src, model, *j, chain, options));
          for (const urdf::LinkSharedPtr& next : link.child_links) {
            if (next->name == j->child_link_name) visit(*next, X_L_link * X_link_next);
          }
        }
      };
  visit(child, X_L_U);

  chain_parts::mergeMassParts(parts, &body);
  if (body.mass > 1e4) {
    src.fail("link", child.name, "mass", number(body.mass), "a mass in [0, 1e4] kg");
  }
  return body;
}

// The joint model of a revolute, continuous or prismatic URDF joint, limits included (metres
// and metres per second for a prismatic one).
JointModel readJointLimits(const UrdfSource& src, const urdf::Joint& joint,
                           const UrdfOptions& options) {
  JointModel j;
  j.name = joint.name;
  const bool prismatic = joint.type == urdf::Joint::PRISMATIC;
  j.type = prismatic ? JointType::kPrismatic : JointType::kRevolute;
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
  const double default_speed = prismatic ? options.default_linear_speed_limit : options.default_speed_limit;
  j.qd_max = lim != nullptr && lim->velocity > 0 ? lim->velocity : default_speed;
  const double top_speed = prismatic ? 10.0 : 100.0;
  if (!(j.qd_max > 1e-6 && j.qd_max <= top_speed)) {
    src.fail("joint", joint.name, "limit velocity", number(j.qd_max),
             prismatic ? "a speed limit in (0, 10] m/s" : "a speed limit in (0, 100] rad/s");
  }
  j.torque_max = lim != nullptr && lim->effort > 0 ? lim->effort : options.default_torque_limit;
  if (!(j.torque_max >= 0.0 && j.torque_max <= 1e5)) {
    src.fail("joint", joint.name, "limit effort", number(j.torque_max),
             prismatic ? "a force limit in [0, 1e5] N" : "a torque limit in [0, 1e5] N m");
  }
  return j;
}

// The independent chain joint that a mimic joint in the chain follows (through other mimic
// joints of the chain, if its leader is one), and theta = sign * q[leader] + offset.
void coupledLeader(const UrdfSource& src, const urdf::ModelInterface& model, const urdf::Joint& joint,
                   const std::map<std::string, int>& independent, int* leader, double* sign,
                   double* offset) {
  *sign = 1.0;
  *offset = 0.0;
  const urdf::Joint* follower = &joint;
  for (int depth = 0; follower->mimic; ++depth) {
    const std::string& leader_name = follower->mimic->joint_name;
    const urdf::JointConstSharedPtr next = model.getJoint(leader_name);
    const double multiplier = follower->mimic->multiplier;
    const double mimic_offset = follower->mimic->offset;
    if (!std::isfinite(multiplier) || !std::isfinite(mimic_offset)) {
      src.fail("joint", follower->name, "mimic", number(multiplier) + " " + number(mimic_offset),
               "a finite multiplier and offset");
    }
    if (!next) src.fail("joint", follower->name, "mimic", leader_name, "a joint of the URDF");
    if (depth > 64) {
      src.fail("joint", joint.name, "mimic", leader_name, "mimic joints that end in an independent joint");
    }
    // theta = sign * theta_follower + offset, and theta_follower = m * theta_leader + o
    *offset += *sign * mimic_offset;
    *sign *= multiplier;
    if (!next->mimic) {
      const auto found = independent.find(leader_name);
      if (found == independent.end()) {
        src.fail("joint", follower->name, "mimic", leader_name,
                 "a leader in the chain (a revolute, continuous or prismatic joint between the "
                 "base and the tip: " + leader_name + " is not one; --base and --tip choose the "
                 "chain)");
      }
      *leader = found->second;
      return;
    }
    follower = next.get();
  }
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
    tip = findLink(src, model, "tip", tip_name);
  } else {
    std::vector<std::string> leaves;
    std::function<void(const urdf::Link&)> visit = [&](const urdf::Link& l) {
      if (l.child_links.empty()) leaves.push_back(l.name);
      for (const auto& c : l.child_links) visit(*c);
    };
    visit(base);
    if (leaves.size() != 1) {
      // the last link the leaves share, the usual tip of an arm with a gripper
      std::vector<std::string> shared;
      for (urdf::LinkConstSharedPtr l = model.getLink(leaves[0]); l; l = l->getParent()) {
        shared.insert(shared.begin(), l->name);
        if (l->name == base.name) break;
      }
      for (const std::string& leaf : leaves) {
        std::vector<std::string> up;
        for (urdf::LinkConstSharedPtr l = model.getLink(leaf); l; l = l->getParent()) {
          up.insert(up.begin(), l->name);
          if (l->name == base.name) break;
        }
        std::size_t k = 0;
        while (k < shared.size() && k < up.size() && shared[k] == up[k]) ++k;
        shared.resize(k);
      }
      const std::string common =
          shared.empty() || shared.back() == base.name ? "" : "; below " + shared.back() + " they branch";
      throw InputError(src.path, 0, "tip", "",
                       "a tip link (--tip LINK, or tip: in a scene's robot), since the tree below " +
                           base.name + " has the leaves " + joined(leaves) + common);
    }
    tip = model.getLink(leaves[0]);
  }
  // walk up from the tip to the base
  std::vector<urdf::JointConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr l = tip; l->name != base.name; l = l->getParent()) {
    if (!l->parent_joint || !l->getParent()) {
      throw InputError(src.path, src.lineOf("link", tip->name), "tip", tip->name,
                       "a link below the base link " + base.name);
    }
    chain.push_back(l->parent_joint);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// Refuses a xacro file (by its name, or by its text when given) with the command that expands it.
void refuseXacro(const std::string& path, const std::string& text) {
  const std::string name = std::filesystem::path(path).filename().string();
  const bool named = name.size() >= 6 && name.compare(name.size() - 6, 6, ".xacro") == 0;
  const bool macros = text.find("xmlns:xacro") != std::string::npos || text.find("<xacro:") != std::string::npos;
  if (!named && !macros) return;
  std::string urdf = name.substr(0, named ? name.size() - 6 : name.size());
  if (urdf.size() < 5 || urdf.compare(urdf.size() - 5, 5, ".urdf") != 0) urdf += ".urdf";
  throw InputError(path, 0, "file", path,
                   std::string("a URDF file, not xacro macros") + (named ? "" : " (it uses xacro:)") +
                       ": expand it on a machine with ROS (the ros-DISTRO-xacro package) with `xacro " +
                       name + " > " + urdf + "` and give glissade " + urdf);
}

// urdfdom's console output, kept instead of printed.
class CapturedConsole : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
  }
  std::string first_error;
};

// urdf::parseURDF with its console output captured; the first error it reported in `error`.
urdf::ModelInterfaceSharedPtr parseQuietly(const std::string& text, std::string* error) {
  // console_bridge's handler is global: one parse at a time
  static std::mutex console_mutex;
  const std::lock_guard<std::mutex> lock(console_mutex);
  CapturedConsole capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (...) {
    console_bridge::restorePreviousOutputHandler();
    *error = capture.first_error;
    throw;
  }
  console_bridge::restorePreviousOutputHandler();
  *error = capture.first_error;
  return model;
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
  refuseXacro(path, "");
  UrdfSource src{path, ""};
  {
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "file", path, "a readable URDF robot description");
    std::stringstream text;
    text << in.rdbuf();
    src.text = text.str();
  }
  refuseXacro(path, src.text);
  // urdfdom reports to the console (warnings about materials on a good file, its reason on a
  // bad one): captured, and the first error goes into glissade's own
  urdf::ModelInterfaceSharedPtr model;
  std::string urdfdom_error;
  try {
    // TinyXML 2.6 (under urdfdom) steps over a UTF-8 lead byte's whole length, so a file ending
    // in one makes it read past the terminating NUL (found by fuzz_urdf under ASan: a heap
    // overflow read in TiXmlBase::ReadName); NULs after the text stop it within the buffer
    model = parseQuietly(src.text + std::string(8, '\0'), &urdfdom_error);
  } catch (const std::exception& e) {
    throw InputError(path, 0, "file", path,
                     std::string("a URDF robot description (") + e.what() + ")");
  }
  if (!model || !model->getRoot()) {
    throw InputError(path, 0, "file", path,
                     "a URDF robot description (well-formed XML that urdfdom accepts" +
                         (urdfdom_error.empty() ? std::string() : "; urdfdom: " + urdfdom_error) +
                         ")");
  }

  // the chain from the base to the tip
  const urdf::LinkConstSharedPtr base = options.base_link.empty()
                                            ? model->getRoot()
                                            : findLink(src, *model, "base", options.base_link);
  const std::vector<urdf::JointConstSharedPtr> chain =
      chainJoints(src, *model, *base, options.tip_link);
  std::set<std::string> chain_names;
  for (const urdf::JointConstSharedPtr& joint : chain) chain_names.insert(joint->name);
  for (const auto& [name, position] : options.joint_positions) {
    if (!model->getJoint(name) || chain_names.count(name) != 0) {
      throw InputError(path, 0, "joint_positions", name,
                       "a joint off the chain " + base->name + " to " +
                           (chain.empty() ? base->name : chain.back()->child_link_name) +
                           " (fingers, tools below the tip)");
    }
  }

  // the chain's independent joints, numbered base first; a mimic joint in the chain follows one
  std::map<std::string, int> independent;
  for (const urdf::JointConstSharedPtr& joint : chain) {
    if (joint->type != urdf::Joint::FIXED && !joint->mimic) {
      const int index = static_cast<int>(independent.size());
      independent[joint->name] = index;
    }
  }

  RobotModel robot;
  robot.name = model->getName();
  robot.source = path;
  robot.task_space = options.task_space;
  // X_G_U: the current URDF frame in the last glissade link frame (the base: identical)
  Eigen::Isometry3d X_G_U = Eigen::Isometry3d::Identity();
  std::vector<LinkModel> coupled_links;  // links of the coupled joints, after the others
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
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS &&
        joint->type != urdf::Joint::PRISMATIC) {
      src.fail("joint", joint->name, "type", jointTypeName(joint->type),
               "revolute, continuous, prismatic or fixed in the chain from " + base->name +
                   " (--base and --tip choose the chain)");
    }
    // glissade's link frame: the child frame turned so that z is the joint axis (of rotation or
    // of translation)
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
    X_G_U = R_U_G.inverse();
    LinkModel body = readBody(src, *model, *model->getLink(joint->child_link_name), X_G_U,
                              chain_names, options);
    if (joint->mimic) {
      CoupledJointModel coupled;
      coupled.after = robot.dof() - 1;
      coupledLeader(src, *model, *joint, independent, &coupled.leader, &j.sign, &j.offset);
      coupled.joint = j;
      robot.coupled.push_back(coupled);
      coupled_links.push_back(std::move(body));
      continue;
    }
    robot.joints.push_back(j);
    robot.links.push_back(std::move(body));
  }
  robot.X_Ln_E = X_G_U;
  for (LinkModel& body : coupled_links) robot.links.push_back(std::move(body));
  for (const CoupledJointModel& c : robot.coupled) {
    chain_parts::foldCoupledLimits(path, src.text, "joint", c, &robot.joints[c.leader]);
  }

  // the checks a YAML robot gets
  chain_parts::checkChain(path, base->name + " to " + (chain.empty() ? base->name : chain.back()->child_link_name),
                          robot);
  chain_parts::placeCollisionPoints(path, src.text, "link", options.point_spacing, &robot);
  return robot;
}

}  // namespace glissade
