#include "glissade/scene/mjcf_robot.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "glissade/geometry/enclosing_capsule.h"
#include "glissade/io/input_error.h"

#include "chain_parts.h"

namespace glissade {
namespace {

using chain_parts::joined;
using chain_parts::MassPart;
using chain_parts::number;

using MjModelPtr = std::unique_ptr<mjModel, void (*)(mjModel*)>;

// The file being read and its compiled model, for errors that point at a body or a joint.
struct MjcfSource {
  std::string path;
  std::string text;
  const mjModel* m = nullptr;

  std::string name(int type, int id, const char* what) const {
    const char* n = mj_id2name(m, type, id);
    return n != nullptr && n[0] != '\0' ? n : std::string(what) + " #" + std::to_string(id);
  }
  std::string bodyName(int b) const { return name(mjOBJ_BODY, b, "body"); }
  std::string jointName(int j) const { return name(mjOBJ_JOINT, j, "joint"); }

  // Rejects FIELD of the element <TAG name="NAME">: "FILE:LINE: TAG NAME: FIELD: VALUE: ...".
  [[noreturn]] void fail(const std::string& tag, const std::string& element_name,
                         const std::string& field, const std::string& value,
                         const std::string& expected) const {
    throw InputError(path, chain_parts::elementLine(text, tag, element_name),
                     tag + " " + element_name + ": " + field, value, expected);
  }
};

Eigen::Isometry3d poseOf(const mjtNum* pos, const mjtNum* quat) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return X;
}

Eigen::Vector3d vec3(const mjtNum* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

std::string mjcfJointTypeName(int type) {
  switch (type) {
    case mjJNT_FREE: return "free";
    case mjJNT_BALL: return "ball";
    case mjJNT_SLIDE: return "slide";
    case mjJNT_HINGE: return "hinge";
    default: return "unknown";
  }
}

// The motion joint j (hinge or slide) gives its body at displacement theta from qpos0, in the
// body's frame: a turn about the axis through the anchor, or a slide along the axis.
Eigen::Isometry3d jointMotion(const mjModel& m, int j, double theta) {
  const Eigen::Vector3d axis = vec3(m.jnt_axis + 3 * j).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (m.jnt_type[j] == mjJNT_SLIDE) {
    X.translate(theta * axis);
  } else {
    const Eigen::Vector3d anchor = vec3(m.jnt_pos + 3 * j);
    X.translate(anchor).rotate(Eigen::AngleAxisd(theta, axis)).translate(-anchor);
  }
  return X;
}

// The position [rad or m] of joint j off the chain, carried as fixed geometry: its
// options.joint_positions entry, or 0 clamped into its range.
double carriedJointPosition(const MjcfSource& src, int j, const UrdfOptions& options) {
  const mjModel& m = *src.m;
  const std::string name = src.jointName(j);
  if (m.jnt_type[j] != mjJNT_HINGE && m.jnt_type[j] != mjJNT_SLIDE) {
    src.fail("joint", name, "type", mjcfJointTypeName(m.jnt_type[j]),
             "a hinge or slide joint below the chain (carried as fixed geometry)");
  }
  const bool limited = m.jnt_limited[j] != 0 && m.jnt_range[2 * j] <= m.jnt_range[2 * j + 1];
  const double lo = m.jnt_range[2 * j], hi = m.jnt_range[2 * j + 1];
  const auto stated = options.joint_positions.find(name);
  if (stated == options.joint_positions.end()) return limited ? std::clamp(0.0, lo, hi) : 0.0;
  if (!std::isfinite(stated->second) || (limited && (stated->second < lo || stated->second > hi))) {
    src.fail("joint", name, "position", number(stated->second),
             limited ? "a position within its range [" + number(lo) + ", " + number(hi) + "]"
                     : "a finite position");
  }
  return stated->second;
}

// The capsules, in the geom's frame, that contain collision geom g of body `body`.
std::vector<CapsuleModel> geomCapsules(const MjcfSource& src, int g, const std::string& body,
                                       const UrdfOptions& options) {
  const mjModel& m = *src.m;
  const mjtNum* size = m.geom_size + 3 * g;
  const char* geom_name = mj_id2name(&m, mjOBJ_GEOM, g);
  const std::string field = geom_name != nullptr && geom_name[0] != '\0' ? "geom " + std::string(geom_name)
                                                                        : "geom #" + std::to_string(g);
  std::vector<CapsuleModel> capsules;
  CapsuleModel cap;
  switch (m.geom_type[g]) {
    case mjGEOM_SPHERE:
      cap.radius = size[0];
      break;
    case mjGEOM_CAPSULE:
    case mjGEOM_CYLINDER:  // a cylinder lies in the capsule of its axis and radius
      cap.p_L_a = Eigen::Vector3d(0, 0, -size[1]);
      cap.p_L_b = Eigen::Vector3d(0, 0, size[1]);
      cap.radius = size[0];
      break;
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID:  // an ellipsoid lies in the box of its radii
      cap = chain_parts::boxCapsule(vec3(size));
      break;
    case mjGEOM_MESH: {
      const int mesh = m.geom_dataid[g];
      const int first_vertex = m.mesh_vertadr[mesh], first_face = m.mesh_faceadr[mesh];
      std::vector<Eigen::Vector3d> vertices(m.mesh_vertnum[mesh]);
      for (int v = 0; v < m.mesh_vertnum[mesh]; ++v) {
        const float* p = m.mesh_vert + 3 * (first_vertex + v);
        vertices[v] = Eigen::Vector3d(p[0], p[1], p[2]);
      }
      std::vector<std::array<int, 3>> triangles(m.mesh_facenum[mesh]);
      for (int f = 0; f < m.mesh_facenum[mesh]; ++f) {
        const int* t = m.mesh_face + 3 * (first_face + f);
        triangles[f] = {t[0], t[1], t[2]};
      }
      if (triangles.empty()) {
        src.fail("body", body, field + " mesh", src.name(mjOBJ_MESH, mesh, "mesh"), "a mesh with triangles");
      }
      capsules = enclosingCapsules(vertices, triangles, options.mesh_parts);
      // MuJoCo keeps the vertices as float, moved into the mesh's own frame: grown by a few
      // roundings of the largest coordinate, the file's vertices are inside too
      double extent = 0.0;
      for (const Eigen::Vector3d& v : vertices) extent = std::max(extent, v.cwiseAbs().maxCoeff());
      for (CapsuleModel& c : capsules) c.radius += 4e-7 * extent;
      break;
    }
    default:
      src.fail("body", body, field + " type", m.geom_type[g] == mjGEOM_PLANE ? "plane" : "hfield",
               "a sphere, capsule, cylinder, box, ellipsoid or mesh on a moving body");
  }
  if (capsules.empty()) capsules.push_back(cap);
  for (const CapsuleModel& c : capsules) {
    if (!(c.radius >= 1e-4 && c.radius <= 1.0)) {
      src.fail("body", body, field + " radius", number(c.radius),
               m.geom_type[g] == mjGEOM_MESH && c.radius > 1.0
                   ? "a radius in [1e-4, 1] m (a mesh in millimetres needs scale=\"0.001 0.001 0.001\" on its <mesh>)"
                   : "a radius in [1e-4, 1] m");
    }
  }
  return capsules;
}

// Adds body b (its frame X_L_B in glissade's link frame L) to `link`: its collision geoms as
// capsules and its mass as a part, and so every body hanging from it off the chain.
void addBody(const MjcfSource& src, const std::vector<std::vector<int>>& children,
             const std::set<int>& chain, int b, const Eigen::Isometry3d& X_L_B,
             const UrdfOptions& options, LinkModel* link, std::vector<MassPart>* parts) {
  const mjModel& m = *src.m;
  const std::string body = src.bodyName(b);
  for (int g = 0; g < m.ngeom; ++g) {
    if (m.geom_bodyid[g] != b || (m.geom_contype[g] == 0 && m.geom_conaffinity[g] == 0)) continue;
    const Eigen::Isometry3d X_L_G = X_L_B * poseOf(m.geom_pos + 3 * g, m.geom_quat + 4 * g);
    for (const CapsuleModel& c : geomCapsules(src, g, body, options)) {
      link->capsules.push_back({X_L_G * c.p_L_a, X_L_G * c.p_L_b, c.radius});
    }
  }
  MassPart part;
  const Eigen::Isometry3d X_L_I = X_L_B * poseOf(m.body_ipos + 3 * b, m.body_iquat + 4 * b);
  part.mass = m.body_mass[b];
  part.p_L_com = X_L_I.translation();
  part.I_com = X_L_I.linear() * vec3(m.body_inertia + 3 * b).asDiagonal() * X_L_I.linear().transpose();
  parts->push_back(part);
  for (const int c : children[b]) {
    if (chain.count(c) != 0) continue;
    Eigen::Isometry3d X_B_C = poseOf(m.body_pos + 3 * c, m.body_quat + 4 * c);
    for (int k = 0; k < m.body_jntnum[c]; ++k) {
      const int j = m.body_jntadr[c] + k;
      X_B_C = X_B_C * jointMotion(m, j, carriedJointPosition(src, j, options) - m.qpos0[m.jnt_qposadr[j]]);
    }
    addBody(src, children, chain, c, X_L_B * X_B_C, options, link, parts);
  }
}

// The joint model of chain joint j (a hinge or a slide), limits included.
JointModel readJoint(const MjcfSource& src, int j, const UrdfOptions& options) {
  const mjModel& m = *src.m;
  JointModel joint;
  joint.name = src.jointName(j);
  const bool slide = m.jnt_type[j] == mjJNT_SLIDE;
  joint.type = slide ? JointType::kPrismatic : JointType::kRevolute;
  joint.offset = -m.qpos0[m.jnt_qposadr[j]];
  if (m.jnt_limited[j] == 0) {
    if (slide) src.fail("joint", joint.name, "range", "", "limits for a slide joint (limited=\"true\" range=\"LO HI\")");
    joint.continuous = true;
  } else {
    joint.q_min = m.jnt_range[2 * j];
    joint.q_max = m.jnt_range[2 * j + 1];
    if (!(joint.q_min < joint.q_max)) {
      src.fail("joint", joint.name, "range", number(joint.q_min) + " " + number(joint.q_max),
               "an upper limit above the lower limit");
    }
  }
  joint.qd_max = slide ? options.default_linear_speed_limit : options.default_speed_limit;
  joint.torque_max = options.default_torque_limit;
  for (int a = 0; a < m.nu; ++a) {
    if (m.actuator_trntype[a] != mjTRN_JOINT || m.actuator_trnid[2 * a] != j || m.actuator_forcelimited[a] == 0) continue;
    const double force = std::max(std::abs(m.actuator_forcerange[2 * a]), std::abs(m.actuator_forcerange[2 * a + 1]));
    joint.torque_max = force * std::abs(m.actuator_gear[6 * a]);
    if (!(joint.torque_max >= 0.0 && joint.torque_max <= 1e5)) {
      src.fail("joint", joint.name, "actuator forcerange", number(joint.torque_max),
               slide ? "a force limit in [0, 1e5] N" : "a torque limit in [0, 1e5] N m");
    }
  }
  return joint;
}

// The body named `name` (`field`: base or tip), or an InputError listing the bodies.
int findBody(const MjcfSource& src, const std::string& field, const std::string& name) {
  const int b = mj_name2id(src.m, mjOBJ_BODY, name.c_str());
  if (b >= 0) return b;
  std::vector<std::string> names;
  for (int i = 0; i < src.m->nbody; ++i) names.push_back(src.bodyName(i));
  throw InputError(src.path, 0, field, name, "a body of the model (" + joined(names) + ")");
}

// MuJoCo's warnings while compiling, kept instead of printed.
std::mutex warning_mutex;
std::string* captured_warnings = nullptr;
void keepWarning(const char* message) {
  if (captured_warnings != nullptr) *captured_warnings += std::string(message) + "\n";
}

MjModelPtr compileQuietly(const std::string& path, std::string* error) {
  const std::lock_guard<std::mutex> lock(warning_mutex);
  std::string warnings;
  captured_warnings = &warnings;
  void (*previous)(const char*) = mju_user_warning;
  mju_user_warning = keepWarning;
  char buffer[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, buffer, sizeof(buffer));
  mju_user_warning = previous;
  captured_warnings = nullptr;
  // MuJoCo's message spans lines (the reason, then the element): one line in glissade's
  *error = buffer;
  std::replace(error->begin(), error->end(), '\n', ' ');
  while (!error->empty() && error->back() == ' ') error->pop_back();
  return MjModelPtr(m, mj_deleteModel);
}

}  // namespace

bool isMjcfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  // the first element after the XML declaration, comments and processing instructions
  for (std::size_t at = head.find('<'); at != std::string::npos; at = head.find('<', at + 1)) {
    if (head.compare(at, 4, "<!--") == 0) {
      at = head.find("-->", at);
      if (at == std::string::npos) return false;
      continue;
    }
    if (head.compare(at, 2, "<?") == 0 || head.compare(at, 2, "<!") == 0) continue;
    return head.compare(at, 7, "<mujoco") == 0 &&
           (at + 7 >= head.size() || std::isspace(static_cast<unsigned char>(head[at + 7])) || head[at + 7] == '>');
  }
  return false;
}

RobotModel loadMjcfRobot(const std::string& path, const UrdfOptions& options) {
  MjcfSource src{path, "", nullptr};
  {
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "file", path, "a readable MJCF model");
    std::stringstream text;
    text << in.rdbuf();
    src.text = text.str();
  }
  std::string mujoco_error;
  const MjModelPtr model = compileQuietly(path, &mujoco_error);
  if (!model) {
    throw InputError(path, 0, "file", path,
                     "an MJCF model that MuJoCo " + std::string(mj_versionString()) + " compiles (MuJoCo: " +
                         (mujoco_error.empty() ? std::string("no reason given") : mujoco_error) + ")");
  }
  const mjModel& m = *model;
  src.m = &m;

  // the chain from the base to the tip
  std::vector<std::vector<int>> children(m.nbody);
  for (int b = 1; b < m.nbody; ++b) children[m.body_parentid[b]].push_back(b);
  const int base = options.base_link.empty() ? 0 : findBody(src, "base", options.base_link);
  int tip = -1;
  if (!options.tip_link.empty()) {
    tip = findBody(src, "tip", options.tip_link);
  } else {
    std::vector<int> leaves;
    std::function<void(int)> visit = [&](int b) {
      if (children[b].empty() && b != base) leaves.push_back(b);
      for (const int c : children[b]) visit(c);
    };
    visit(base);
    if (leaves.size() != 1) {
      std::vector<std::string> names;
      for (const int l : leaves) names.push_back(src.bodyName(l));
      throw InputError(path, 0, "tip", "",
                       "a tip body (--tip BODY, or tip: in a scene's robot), since the tree below " +
                           src.bodyName(base) + " has " +
                           (names.empty() ? std::string("no body") : "the leaves " + joined(names)));
    }
    tip = leaves[0];
  }
  std::vector<int> chain;
  for (int b = tip; b != base; b = m.body_parentid[b]) {
    if (b == 0) {
      throw InputError(path, chain_parts::elementLine(src.text, "body", src.bodyName(tip)), "tip",
                       src.bodyName(tip), "a body below the base body " + src.bodyName(base));
    }
    chain.push_back(b);
  }
  std::reverse(chain.begin(), chain.end());
  const std::set<int> on_chain(chain.begin(), chain.end());
  for (const auto& [name, position] : options.joint_positions) {
    const int j = mj_name2id(&m, mjOBJ_JOINT, name.c_str());
    if (j < 0 || on_chain.count(m.jnt_bodyid[j]) != 0) {
      throw InputError(path, 0, "joint_positions", name,
                       "a joint off the chain " + src.bodyName(base) + " to " + src.bodyName(tip) +
                           " (fingers, tools below the tip)");
    }
  }

  // MJCF's mimic joints: a joint equality makes a chain joint follow another chain joint
  std::map<int, int> follows;  // follower joint -> its equality
  for (int e = 0; e < m.neq; ++e) {
    if (m.eq_type[e] != mjEQ_JOINT || m.eq_active[e] == 0) continue;
    const int j1 = m.eq_obj1id[e];
    const int j2 = m.eq_obj2id[e];
    const bool on1 = on_chain.count(m.jnt_bodyid[j1]) != 0;
    const bool on2 = j2 >= 0 && on_chain.count(m.jnt_bodyid[j2]) != 0;
    if (!on1 && !on2) continue;  // between joints off the chain: carried as they stand
    if (!on1 || !on2) {
      src.fail("joint", src.jointName(on1 ? j1 : j2), "equality",
               src.jointName(j1) + (j2 >= 0 ? " follows " + src.jointName(j2) : " is held"),
               "a joint equality between two joints of the chain (a joint off the chain is carried at "
               "a fixed position; --base and --tip choose the chain)");
    }
    const mjtNum* poly = m.eq_data + mjNEQDATA * e;
    if (poly[2] != 0.0 || poly[3] != 0.0 || poly[4] != 0.0) {
      src.fail("joint", src.jointName(j1), "equality polycoef",
               number(poly[0]) + " " + number(poly[1]) + " " + number(poly[2]) + " " + number(poly[3]) + " " +
                   number(poly[4]),
               "a linear coupling (polycoef=\"a0 a1 0 0 0\"), as URDF's mimic");
    }
    if (follows.count(j1) != 0 || follows.count(j2) != 0) {
      src.fail("joint", src.jointName(j1), "equality", src.jointName(j2),
               "a leader that follows no other joint and one equality per follower");
    }
    follows[j1] = e;
  }
  for (const auto& [follower, e] : follows) {
    if (follows.count(m.eq_obj2id[e]) != 0) {
      src.fail("joint", src.jointName(follower), "equality", src.jointName(m.eq_obj2id[e]),
               "a leader that follows no other joint");
    }
  }
  // the chain's independent joints, numbered base first
  std::map<int, int> independent;
  for (const int b : chain) {
    if (m.body_jntnum[b] != 1 || follows.count(m.body_jntadr[b]) != 0) continue;
    const int index = static_cast<int>(independent.size());
    independent[m.body_jntadr[b]] = index;
  }

  RobotModel robot;
  robot.name = std::filesystem::path(path).stem().string();
  if (const char* model_name = m.names; model_name != nullptr && model_name[0] != '\0') robot.name = model_name;
  robot.source = path;
  robot.task_space = options.task_space;
  // the link each chain body belongs to (-1: before the first joint, the base's), and its frame
  // in that link's frame
  std::vector<int> link_of(chain.size(), -1);
  std::vector<Eigen::Isometry3d> X_L_B(chain.size(), Eigen::Isometry3d::Identity());
  Eigen::Isometry3d X_G_B = Eigen::Isometry3d::Identity();  // the last body in the last link frame
  // the independent joints' links first, then the coupled joints'
  robot.links.resize(independent.size() + follows.size());
  int last_link = -1;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const int b = chain[k];
    const std::string body = src.bodyName(b);
    const Eigen::Isometry3d X_P_B = poseOf(m.body_pos + 3 * b, m.body_quat + 4 * b);
    if (m.body_jntnum[b] > 1) {
      src.fail("body", body, "joints", std::to_string(m.body_jntnum[b]),
               "at most one joint per body of the chain (glissade's joints are one axis each)");
    }
    if (m.body_jntnum[b] == 0) {
      X_G_B = X_G_B * X_P_B;  // welded to the body before it
    } else {
      const int j = m.body_jntadr[b];
      if (m.jnt_type[j] != mjJNT_HINGE && m.jnt_type[j] != mjJNT_SLIDE) {
        src.fail("joint", src.jointName(j), "type", mjcfJointTypeName(m.jnt_type[j]),
                 "hinge or slide in the chain from " + src.bodyName(base) + " (--base and --tip choose the chain)");
      }
      const Eigen::Vector3d axis = vec3(m.jnt_axis + 3 * j);
      const Eigen::Vector3d anchor = vec3(m.jnt_pos + 3 * j);
      // glissade's joint frame: the body's frame at the anchor, z turned onto the axis
      Eigen::Isometry3d X_B_J = Eigen::Isometry3d::Identity();
      X_B_J.translation() = anchor;
      X_B_J.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
      JointModel joint = readJoint(src, j, options);
      joint.X_parent_joint = X_G_B * X_P_B * X_B_J;
      const auto follower = follows.find(j);
      if (follower == follows.end()) {
        robot.joints.push_back(joint);
        last_link = robot.dof() - 1;
      } else {
        // qpos - qpos0 = a0 + a1 (qpos_leader - qpos0_leader), MuJoCo's joint equality; theta is
        // qpos - qpos0 (readJoint's offset), its limits the range less qpos0
        const int e = follower->second;
        const int leader = m.eq_obj2id[e];
        const mjtNum* poly = m.eq_data + mjNEQDATA * e;
        const double qpos0 = -joint.offset;
        const auto found = independent.find(leader);
        if (found == independent.end()) {
          src.fail("joint", joint.name, "equality", src.jointName(leader),
                   "a leader that is the only joint of its chain body");
        }
        CoupledJointModel coupled;
        coupled.leader = found->second;
        coupled.after = robot.dof() - 1;
        joint.sign = poly[1];
        joint.offset = poly[0] - poly[1] * m.qpos0[m.jnt_qposadr[leader]];
        joint.q_min -= qpos0;
        joint.q_max -= qpos0;
        coupled.joint = joint;
        robot.coupled.push_back(coupled);
        last_link = static_cast<int>(independent.size() + robot.coupled.size()) - 1;
      }
      robot.links[last_link].name = body;
      X_G_B = X_B_J.inverse();
    }
    link_of[k] = last_link;
    X_L_B[k] = X_G_B;
  }
  robot.X_Ln_E = X_G_B;
  // every link's geometry and mass: its bodies on the chain and what hangs from them
  std::vector<std::vector<MassPart>> parts(robot.links.size());
  for (std::size_t k = 0; k < chain.size(); ++k) {
    if (link_of[k] < 0) continue;
    addBody(src, children, on_chain, chain[k], X_L_B[k], options, &robot.links[link_of[k]], &parts[link_of[k]]);
  }
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    chain_parts::mergeMassParts(parts[i], &robot.links[i]);
    if (!(robot.links[i].mass <= 1e4)) {
      src.fail("body", robot.links[i].name, "mass", number(robot.links[i].mass), "a mass in [0, 1e4] kg");
    }
  }

  for (const CoupledJointModel& c : robot.coupled) {
    chain_parts::foldCoupledLimits(path, src.text, "joint", c, &robot.joints[c.leader]);
  }
  chain_parts::checkChain(path, src.bodyName(base) + " to " + src.bodyName(tip), robot);
  chain_parts::placeCollisionPoints(path, src.text, "body", options.point_spacing, &robot);
  return robot;
}

}  // namespace glissade
