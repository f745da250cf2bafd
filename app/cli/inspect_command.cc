#include "cli/inspect_command.h"

#include <cmath>

#include "cli/robot_option.h"
#include "glissade/io/input_error.h"
#include "glissade/scene/scene.h"
#include "glissade/scene/scene_scans.h"
#include "glissade/sim/teleop_controller.h"

namespace glissade {
namespace {

nlohmann::json toJson(const Eigen::Ref<const Eigen::VectorXd>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

}  // namespace

nlohmann::json inspect(const InspectOptions& options) {
  Scene scene;
  if (!options.scene.empty()) {
    if (const std::string given = givenChainOption(options.base, options.tip, options.task_space);
        !given.empty()) {
      throw InputError(given + ": expected --robot (a scene chooses its chain with robot: {file, "
                               "base, tip, task_space})");
    }
    scene = loadSceneWithScans(resolveScenePath(options.scene));
  } else {
    scene.robot = loadRobotOption(options.robot, options.base, options.tip, options.task_space);
    scene.q_start = VectorQ::Zero(scene.robot.dof());
  }
  const RobotModel& robot = scene.robot;
  const int n = robot.dof();
  VectorQ q = scene.q_start;
  if (!options.q.empty()) {
    if (static_cast<int>(options.q.size()) != n) {
      throw InputError("--q: " + std::to_string(options.q.size()) + " values: expected " +
                       std::to_string(n) + " joint positions for " + robot.name);
    }
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(options.q[i])) {
        throw InputError("--q: " + std::to_string(options.q[i]) +
                         ": expected a finite joint position [rad]");
      }
      q[i] = options.q[i];
    }
  }
  FilterMode mode;
  if (!parseFilterMode(options.mode.c_str(), &mode)) {
    throw InputError("--mode: " + options.mode + ": expected off, stop, vsd, tr-tr, tt-rr or qp");
  }
  VectorT command = VectorT::Zero(robot.task_dim());
  if (!options.command.empty()) {
    if (static_cast<int>(options.command.size()) != robot.task_dim()) {
      throw InputError("--command: " + std::to_string(options.command.size()) +
                       " values: expected " + std::to_string(robot.task_dim()));
    }
    for (int i = 0; i < robot.task_dim(); ++i) {
      if (!std::isfinite(options.command[i])) {
        throw InputError("--command: " + std::to_string(options.command[i]) +
                         ": expected a finite velocity [m/s or rad/s]");
      }
      command[i] = options.command[i];
    }
  }

  CollisionWorld world(robot, scene.obstacles);
  TeleopConfig config;
  config.mode = mode;
  config.period = scene.period();
  config.limitations = scene.limitations;
  TeleopController controller(robot, &world, scene.zones, config);
  const TickResult& tick = controller.tick(q, command);
  const KinematicsData& kin = controller.kinematics();

  nlohmann::json out;
  out["robot"] = robot.name;
  // where the surroundings came from: fragments, and scans decomposed or read from the cache
  nlohmann::json scans = nlohmann::json::array();
  for (const SceneScan& s : scene.scans) {
    scans.push_back({{"name", s.name},
                     {"input", s.recipe.input},
                     {"parts", s.obstacle_count},
                     {"max_margin", s.report.max_margin},
                     {"from_cache", s.report.from_cache},
                     {"cache_key", s.cache_key}});
  }
  out["surroundings"] = {{"obstacles", scene.obstacles.size()},
                  {"zones", scene.zones.size()},
                  {"fragments", scene.fragments},
                  {"scans", scans}};
  out["q"] = toJson(q);
  const Eigen::Quaterniond quat(kin.X_W_E.linear());
  out["ee"] = {{"position", toJson(kin.X_W_E.translation())},
               {"quaternion", {quat.w(), quat.x(), quat.y(), quat.z()}}};
  // every collision point and every capsule with its nearest obstacle (exact, no culling)
  auto nearest = [&](ArmGeometry geometry, int index, nlohmann::json* e) {
    (*e)["obstacle"] = nullptr;
    (*e)["distance"] = nullptr;
    (*e)["normal"] = nullptr;
    double best = 1e18;
    for (int o = 0; o < static_cast<int>(scene.obstacles.size()); ++o) {
      const GeometryDistance d = world.distance(geometry, index, o);
      if (d.distance >= best) continue;
      best = d.distance;
      (*e)["obstacle"] = scene.obstacles[o].name;
      (*e)["protected"] = scene.obstacles[o].is_protected;
      (*e)["distance"] = d.distance;
      (*e)["normal"] = toJson(d.n_W);
      (*e)["witness"] = toJson(d.p_W_arm);
    }
  };
  nlohmann::json points = nlohmann::json::array();
  for (int i = 0; i < static_cast<int>(robot.points.size()); ++i) {
    const CollisionPointModel& p = robot.points[i];
    nlohmann::json e = {{"link", p.link},
                        {"position", toJson(kin.X_W_L[p.link] * p.p_L)},
                        {"radius", p.radius}};
    nearest(ArmGeometry::kPoints, i, &e);
    points.push_back(e);
  }
  out["points"] = points;
  nlohmann::json capsules = nlohmann::json::array();
  for (int i = 0; i < static_cast<int>(world.capsules().size()); ++i) {
    const ArmCapsule& c = world.capsules()[i];
    nlohmann::json e = {{"link", c.link},
                        {"from", toJson(kin.X_W_L[c.link] * c.capsule.p_L_a)},
                        {"to", toJson(kin.X_W_L[c.link] * c.capsule.p_L_b)},
                        {"radius", c.capsule.radius}};
    nearest(ArmGeometry::kCapsules, i, &e);
    capsules.push_back(e);
  }
  out["capsules"] = capsules;
  if (!options.scene.empty()) out["scene"] = scene.name;
  nlohmann::json limitations = nlohmann::json::array();
  const LimitationSet& set = controller.limitations();
  for (int i = 0; i < set.count; ++i) {
    nlohmann::json name = nullptr;
    if (set[i].source == LimitationSource::kObstacle) name = scene.obstacles[set[i].other].name;
    if (set[i].source == LimitationSource::kSingularity &&
        set[i].index < static_cast<int>(robot.singularities.size())) {
      name = robot.singularities[set[i].index].name;
    }
    if (set[i].source == LimitationSource::kJointLimit) name = robot.joints[set[i].index].name;
    if (set[i].source == LimitationSource::kZone) name = scene.zones[set[i].index].name;
    limitations.push_back({{"source", toString(set[i].source)},
                           {"name", name},
                           {"index", set[i].index},
                           {"distance", set[i].distance},
                           {"activation_distance", set[i].activation_distance},
                           {"vector", toJson(set[i].normal)}});
  }
  out["limitations"] = limitations;
  out["condition_number"] = tick.condition_number;
  nlohmann::json joints = nlohmann::json::array();
  for (int i = 0; i < n; ++i) {
    const JointModel& j = robot.joints[i];
    nlohmann::json e = {{"name", j.name}, {"q", q[i]}};
    if (j.type == JointType::kPrismatic) e["type"] = "prismatic";
    if (!j.continuous) {
      e["to_lower"] = q[i] - j.q_min;
      e["to_upper"] = j.q_max - q[i];
    }
    joints.push_back(e);
  }
  out["joints"] = joints;
  // joints that follow another (URDF's mimic joints in the chain): where they are now
  nlohmann::json coupled = nlohmann::json::array();
  for (const CoupledJointModel& c : robot.coupled) {
    nlohmann::json e = {{"name", c.joint.name},
                        {"leader", robot.joints[c.leader].name},
                        {"multiplier", c.joint.sign},
                        {"offset", c.joint.offset},
                        {"position", jointAngle(c.joint, q[c.leader])}};
    if (c.joint.type == JointType::kPrismatic) e["type"] = "prismatic";
    coupled.push_back(e);
  }
  if (!robot.coupled.empty()) out["coupled_joints"] = coupled;
  if (!options.command.empty()) {
    out["command"] = {{"mode", toString(mode)},
                      {"user", toJson(command)},
                      {"filtered", toJson(tick.filter.v_filtered)},
                      {"executed", toJson(tick.v_executed)},
                      {"status", toString(tick.filter.status)},
                      {"qd", toJson(tick.qd)}};
  }
  return out;
}

}  // namespace glissade
