// The example of controllers/README.md, built against the installed package only: the whole
// algorithm (ControlTick) inside a robot's own 1 kHz loop, its distances from the robot's own
// source.
//
//   one_khz_loop            a 3-joint arm described in code drives down into a floor it knows
//                           of (distances computed here, from its capsules and the plane); exits
//                           0 if it slides along the floor without entering it.
//   one_khz_loop FILE...    replays trials of glissade's simulator (record_trial.cc) through
//                           the same loop, tick for tick, and exits 0 if every tick gives
//                           exactly the joint velocities, command and status the simulator's
//                           tick gave.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include <glissade/controllers/control_tick.h>

#include "trial_recording.h"

using namespace glissade;

namespace {

// The README's loop: every tick, the distances from the robot's own source, then one call.
int slideOnTheFloor() {
  // a 3-joint arm, described in code (a real robot would load its own description)
  RobotModel robot;
  robot.task_space = TaskSpace::kTranslation;
  for (int i = 0; i < 3; ++i) {
    JointModel j;
    j.q_min = -3.0;
    j.q_max = 3.0;
    j.qd_max = 2.0;
    robot.joints.push_back(j);
    robot.links.emplace_back();
  }
  robot.joints[0].X_parent_joint.translation() = Eigen::Vector3d(0, 0, 0.3);
  robot.joints[1].X_parent_joint = Eigen::Isometry3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  robot.joints[2].X_parent_joint.translation() = Eigen::Vector3d(0.4, 0, 0);
  robot.X_Ln_E.translation() = Eigen::Vector3d(0.35, 0, 0);
  robot.links[1].capsules.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d(0.4, 0, 0), 0.03});
  robot.links[2].capsules.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d(0.35, 0, 0), 0.03});

  // once: the period and all storage are fixed here
  TeleopConfig config;
  config.period = 0.001;  // 1 kHz
  config.mode = FilterMode::kTrTr;
  config.limitations.activation_distance = 0.02;
  ControlTick control(robot, {}, config);
  const std::vector<ArmCapsule> capsules = armCapsules(robot);
  std::vector<GeometryDistance> distances;
  distances.reserve(capsules.size());

  VectorQ q(3), qd = VectorQ::Zero(3);
  q << 0.3, -0.4, 1.2;
  const double floor_z = 0.05;
  double lowest = kNoDistance;
  for (int tick = 0; tick < 3000; ++tick) {
    // the operator's command: forward and down, into the floor
    VectorT v_user(3);
    v_user << 0.1, 0.05, -0.2;

    // the robot's own distance source: each capsule's lowest point above the floor, for the
    // capsules within the distance the algorithm asks for
    const std::vector<double>& cull = control.cullDistances(q, qd);
    distances.clear();
    for (std::size_t c = 0; c < capsules.size(); ++c) {
      const Eigen::Isometry3d& X_W_L = control.kinematics().X_W_L[capsules[c].link];
      const Eigen::Vector3d a = X_W_L * capsules[c].capsule.p_L_a, b = X_W_L * capsules[c].capsule.p_L_b;
      const Eigen::Vector3d p = a.z() < b.z() ? a : b;
      GeometryDistance d;
      d.link = capsules[c].link;
      d.geometry = static_cast<int>(c);
      d.obstacle = 0;
      d.distance = p.z() - capsules[c].capsule.radius - floor_z;
      d.p_W_arm = p - capsules[c].capsule.radius * Eigen::Vector3d::UnitZ();
      d.p_W_obstacle = Eigen::Vector3d(p.x(), p.y(), floor_z);
      d.n_W = Eigen::Vector3d::UnitZ();
      if (d.distance < cull[c]) distances.push_back(d);
      lowest = std::min(lowest, d.distance);
    }

    // the whole algorithm: limitations, filter, joint velocities
    const TickResult& out = control.tick(q, qd, v_user, distances);
    qd = out.qd;        // send to the drives; here: the drives follow exactly
    q += qd * config.period;
  }
  const TickResult& out = control.result();
  const bool slid = control.kinematics().X_W_E.translation().x() > 0.0 && out.filter.status == FilterStatus::kSliding;
  std::printf("floor: lowest clearance %.4f m, status %s\n", lowest, toString(out.filter.status));
  return (lowest >= -1e-4 && slid) ? 0 : 1;
}

// The same loop over a trial of the simulator: its recorded inputs in, its outputs compared.
int replay(const char* path) {
  const package::TrialRecording trial = package::readRecording(path);
  ControlTick control(trial.robot, trial.zones, trial.config);
  int mismatches = 0, sliding = 0, limited = 0;
  double max_difference = 0.0;
  for (std::size_t k = 0; k < trial.ticks.size(); ++k) {
    const package::RecordedTick& t = trial.ticks[k];
    control.cullDistances(t.q, t.qd);
    const TickResult& out = control.tick(t.q, t.qd, t.v_user, t.distances);
    const double difference = std::max((out.qd - t.qd_sent).cwiseAbs().maxCoeff(),
                                       (out.filter.v_filtered - t.v_filtered).cwiseAbs().maxCoeff());
    max_difference = std::max(max_difference, difference);
    const bool same = out.qd == t.qd_sent && out.filter.v_filtered == t.v_filtered &&
                      static_cast<int>(out.filter.status) == t.status && out.filter.active_count == t.active_count;
    if (!same && mismatches++ < 5) {
      std::printf("%s: tick %zu differs: status %s (recorded %d), %d active (recorded %d), |difference| %.3g\n",
                  path, k, toString(out.filter.status), t.status, out.filter.active_count, t.active_count, difference);
    }
    sliding += out.filter.status == FilterStatus::kSliding ? 1 : 0;
    limited += out.filter.active_count > 0 ? 1 : 0;
  }
  std::printf("%s: %s %s, %zu ticks, %d with limitations acting, %d sliding, %d differ (max %.3g)\n", path,
              trial.scene.c_str(), toString(trial.config.mode), trial.ticks.size(), limited, sliding,
              mismatches, max_difference);
  // a trial in which nothing limited the arm would prove little
  if (limited == 0) {
    std::printf("%s: no tick had a limitation acting: expected a trial that meets its limitations\n", path);
    return 1;
  }
  return mismatches == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 1) return slideOnTheFloor();
  int failed = 0;
  for (int i = 1; i < argc; ++i) failed += replay(argv[i]);
  return failed == 0 ? 0 : 1;
}
