#include "chain_parts.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "glissade/geometry/collision_points.h"
#include "glissade/io/input_error.h"

namespace glissade::chain_parts {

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

int elementLine(const std::string& text, const std::string& tag, const std::string& name) {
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

void mergeMassParts(const std::vector<MassPart>& parts, LinkModel* link) {
  link->mass = 0.0;
  link->p_L_com.setZero();
  link->I_com.setZero();
  for (const MassPart& p : parts) {
    link->mass += p.mass;
    link->p_L_com += p.mass * p.p_L_com;
  }
  if (link->mass > 0) link->p_L_com /= link->mass;
  if (parts.size() == 1) link->p_L_com = parts[0].p_L_com;  // exact for a single part
  for (const MassPart& p : parts) {
    const Eigen::Vector3d d = p.p_L_com - link->p_L_com;
    link->I_com +=
        p.I_com + p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
}

CapsuleModel boxCapsule(const Eigen::Vector3d& h) {
  Eigen::Index longest = 0;
  h.maxCoeff(&longest);
  CapsuleModel cap;
  cap.p_L_a = -h[longest] * Eigen::Vector3d::Unit(longest);
  cap.p_L_b = h[longest] * Eigen::Vector3d::Unit(longest);
  cap.radius = std::sqrt(h.squaredNorm() - h[longest] * h[longest]);
  return cap;
}

void placeCollisionPoints(const std::string& path, const std::string& text, const std::string& tag,
                          double spacing, RobotModel* robot) {
  for (int i = 0; i < robot->link_count(); ++i) {
    for (const CapsuleModel& cap : robot->links[i].capsules) {
      const double step = std::min(spacing, cap.radius);
      if (!placeSpheresAlongCapsule(i, cap, step, &robot->points)) {
        const std::string& link = robot->links[i].name;
        throw InputError(path, elementLine(text, tag, link), tag + " " + link + ": collision length",
                         number((cap.p_L_b - cap.p_L_a).norm()),
                         "a capsule that at most 10,000 spheres " + number(step) + " m apart cover");
      }
    }
  }
}

void foldCoupledLimits(const std::string& path, const std::string& text, const std::string& tag,
                       const CoupledJointModel& c, JointModel* leader) {
  const JointModel& j = c.joint;
  if (j.sign == 0.0) {
    // a multiplier of 0: it stays at its offset, which its limits must allow
    if (!j.continuous && (j.offset < j.q_min || j.offset > j.q_max)) {
      throw InputError(path, elementLine(text, tag, j.name), tag + " " + j.name + ": limit",
                       number(j.q_min) + " .. " + number(j.q_max),
                       "limits that hold its fixed position " + number(j.offset) + " (multiplier 0)");
    }
    return;
  }
  if (!j.continuous) {
    // theta = sign * q + offset in [q_min, q_max]
    double lo = (j.q_min - j.offset) / j.sign;
    double hi = (j.q_max - j.offset) / j.sign;
    if (lo > hi) std::swap(lo, hi);
    if (leader->continuous) {
      leader->continuous = false;
      leader->q_min = lo;
      leader->q_max = hi;
    } else {
      leader->q_min = std::max(leader->q_min, lo);
      leader->q_max = std::min(leader->q_max, hi);
    }
    if (!(leader->q_min < leader->q_max)) {
      throw InputError(path, elementLine(text, tag, j.name), tag + " " + j.name + ": limit",
                       number(j.q_min) + " .. " + number(j.q_max),
                       "limits that its leader " + leader->name + " can keep (multiplier " + number(j.sign) +
                           ", offset " + number(j.offset) + ": " + leader->name + " would have no range left)");
    }
  }
  leader->qd_max = std::min(leader->qd_max, j.qd_max / std::abs(j.sign));
}

void checkChain(const std::string& path, const std::string& chain_name, const RobotModel& robot) {
  const int n = robot.dof();
  if (n < 1 || n > kMaxDof) {
    throw InputError(path, 0, "chain", chain_name,
                     "1 to " + std::to_string(kMaxDof) + " revolute, continuous or prismatic joints (found " +
                         std::to_string(n) + ")");
  }
  // what the readers build: one link per joint, coupled joints placed and led within the chain
  for (const CoupledJointModel& c : robot.coupled) {
    if (c.leader < 0 || c.leader >= n || c.after < -1 || c.after >= n) {
      throw InputError(path, 0, "chain", chain_name,
                       "coupled joint " + c.joint.name + " led by a joint of the chain and placed in it");
    }
  }
  if (robot.links.size() != robot.joints.size() + robot.coupled.size()) {
    throw InputError(path, 0, "chain", chain_name, "one link per joint");
  }
  if (robot.task_space == TaskSpace::kTwist && n < 6) {
    throw InputError(path, 0, "task_space", "twist",
                     "translation for a robot with fewer than 6 joints (" + chain_name + " has " +
                         std::to_string(n) + "; --task-space translation, or task_space: in a "
                         "scene's robot)");
  }
  if (robot.task_space == TaskSpace::kTranslation && n < 3) {
    throw InputError(path, 0, "chain", chain_name, "at least 3 joints for a translation task");
  }
}

}  // namespace glissade::chain_parts
