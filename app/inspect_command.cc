#include "inspect_command.h"

#include "glissade/engine/input_error.h"
#include "glissade/engine/robot_file.h"
#include "glissade/engine/teleop_controller.h"

namespace glissade {
namespace {

nlohmann::json toJson(const Eigen::Ref<const Eigen::VectorXd>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

}  // namespace

nlohmann::json inspect(const InspectOptions& options) {
  const RobotModel robot = loadRobotFile(resolveRobotPath(options.robot));
  const int n = robot.dof();
  VectorQ q = VectorQ::Zero(n);
  if (!options.q.empty()) {
    if (static_cast<int>(options.q.size()) != n) {
      throw InputError("--q: " + std::to_string(options.q.size()) + " values: expected " +
                       std::to_string(n) + " joint positions for " + robot.name);
    }
    for (int i = 0; i < n; ++i) q[i] = options.q[i];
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
    for (int i = 0; i < robot.task_dim(); ++i) command[i] = options.command[i];
  }

  CollisionWorld world(robot, {});
  TeleopConfig config;
  config.mode = mode;
  TeleopController controller(robot, &world, {}, config);
  const TickResult& tick = controller.tick(q, command);
  const KinematicsData& kin = controller.kinematics();

  nlohmann::json out;
  out["robot"] = robot.name;
  out["q"] = toJson(q);
  const Eigen::Quaterniond quat(kin.X_W_E.linear());
  out["ee"] = {{"position", toJson(kin.X_W_E.translation())},
               {"quaternion", {quat.w(), quat.x(), quat.y(), quat.z()}}};
  nlohmann::json points = nlohmann::json::array();
  for (const CollisionPointModel& p : robot.points) {
    points.push_back({{"link", p.link},
                      {"position", toJson(kin.X_W_L[p.link] * p.p_L)},
                      {"radius", p.radius},
                      {"obstacle", nullptr},
                      {"distance", nullptr},
                      {"normal", nullptr}});
  }
  out["points"] = points;
  nlohmann::json limitations = nlohmann::json::array();
  const LimitationSet& set = controller.limitations();
  for (int i = 0; i < set.count; ++i) {
    limitations.push_back({{"source", toString(set[i].source)},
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
    if (!j.continuous) {
      e["to_lower"] = q[i] - j.q_min;
      e["to_upper"] = j.q_max - q[i];
    }
    joints.push_back(e);
  }
  out["joints"] = joints;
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
