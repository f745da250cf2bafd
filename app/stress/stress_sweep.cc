#include "stress/stress_sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <random>
#include <thread>

#include "glissade/geometry/collision_world.h"
#include "glissade/geometry/convex_decomposition.h"
#include "glissade/geometry/triangle_mesh.h"
#include "glissade/io/input_error.h"
#include "glissade/scene/robot_file.h"
#include "glissade/sim/portable_random.h"
#include "glissade/sim/standard_normal_vector.h"

namespace glissade {
namespace {

// How an episode drives the arm.
enum class Strategy {
  kTowardObstacle,     // at the nearest obstacle, and into the limitations in force
  kTowardJointLimit,   // along the end-effector motion one joint makes toward its nearer limit
  kTowardSingularity,  // stretching the arm out (or folding it onto the base axis)
  kRandom,             // a random twist, renewed every 0.1 to 0.3 s
  kSignFlips,          // at the nearest obstacle, the sign flipped every 2 to 10 ticks
  kGarbage,            // NaN, infinite and huge values, with a valid command now and then
  kDeeperThenOut,      // a start inside a limitation: deeper for half the episode, then out
};
constexpr int kDrivenStrategies = 6;  // the first six; kDeeperThenOut goes with its starts

enum class Start { kFree, kInsideObstacle, kPastJointLimit };

constexpr double kSpeed = 0.25;         // linear command [m/s]
constexpr double kAngularSpeed = 0.6;   // angular command [rad/s]

// One episode, the same for every mode.
struct Episode {
  Scene scene;
  Strategy strategy = Strategy::kRandom;
  Start start = Start::kFree;
  int joint = 0;             // kTowardJointLimit, kPastJointLimit: the joint
  double joint_sign = 1.0;   // toward its limit: +1 the upper, -1 the lower
  int inside_obstacle = -1;  // kInsideObstacle: the obstacle the arm starts in
  unsigned command_seed = 0;
};

// What one episode did under one mode.
struct EpisodeResult {
  long ticks = 0, limited_ticks = 0, speed_excess_ticks = 0;
  double penetration = 0, joint_excess = 0, speed_excess = 0, stuck_s = 0;
  bool nan = false, recovered = false, garbage_moved = false;
};

// A bumpy rock, as a scanner would see it, split into convex hulls by the scan pipeline's
// decomposition (HACD): the parts, about the rock's centre.
std::vector<ConvexPart> scannedRock() {
  const TriangleMesh sphere = sphereMesh(0.07, 18);
  TriangleSoup soup;
  for (const Eigen::Vector3f& p : sphere.positions) {
    const Eigen::Vector3d d = p.cast<double>();
    const double theta = std::atan2(d.y(), d.x()), phi = std::acos(std::clamp(d.z() / d.norm(), -1.0, 1.0));
    // lobes and a dent: clearly not convex
    const double r = 1.0 + 0.35 * std::sin(3 * theta) * std::sin(phi) + 0.25 * std::cos(2 * phi);
    soup.vertices.push_back(d * r);
  }
  for (std::size_t i = 0; i + 2 < sphere.indices.size(); i += 3) {
    soup.triangles.push_back({static_cast<int>(sphere.indices[i]), static_cast<int>(sphere.indices[i + 1]),
                              static_cast<int>(sphere.indices[i + 2])});
  }
  DecompositionOptions options;
  options.max_parts = 6;
  options.max_hull_vertices = 24;
  DecompositionReport report;
  return decomposeConvex(soup, options, &report, {});
}

double clearanceTo(const RobotModel& robot, const KinematicsData& data, const std::vector<ObstacleModel>& obstacles) {
  if (obstacles.empty()) return 1e9;
  CollisionWorld world(robot, obstacles);
  world.setArmPose(data);
  double clearance = 1e9;
  for (int i = 0; i < static_cast<int>(world.capsules().size()); ++i) {
    for (int o = 0; o < static_cast<int>(obstacles.size()); ++o) {
      if (!obstacles[o].is_protected) continue;
      clearance = std::min(clearance, world.distance(ArmGeometry::kCapsules, i, o).distance);
    }
  }
  return clearance;
}

VectorQ randomConfiguration(const RobotModel& robot, RandomEngine& rng, double inset) {
  VectorQ q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const JointModel& j = robot.joints[i];
    const double lo = j.continuous ? -M_PI : j.q_min + inset;
    const double hi = j.continuous ? M_PI : j.q_max - inset;
    q[i] = uniformReal(rng, lo, hi);
  }
  return q;
}

// Builds episode `e` of the sweep seeded `seed`.
Episode makeEpisode(const std::vector<RobotModel>& robots, const std::vector<ConvexPart>& rock,
                    unsigned seed, int e) {
  std::seed_seq seq{seed, static_cast<unsigned>(e), 0x57e55u};
  RandomEngine rng(seq);
  Episode ep;
  Scene& scene = ep.scene;
  scene.name = "stress-" + std::to_string(e);
  scene.robot = robots[e % robots.size()];
  scene.limitations.activation_distance = 0.03;
  const RobotModel& robot = scene.robot;
  scene.q_start = randomConfiguration(robot, rng, 0.1);
  const double kind = uniform01(rng);
  ep.start = kind < 0.15 ? Start::kInsideObstacle : kind < 0.3 ? Start::kPastJointLimit : Start::kFree;
  ep.strategy = static_cast<Strategy>(uniformInt(rng, 0, kDrivenStrategies - 1));
  std::vector<int> limited;  // joints with limits
  for (int j = 0; j < robot.dof(); ++j) {
    if (!robot.joints[j].continuous) limited.push_back(j);
  }
  ep.joint = limited.empty() ? 0 : limited[uniformBelow(rng, limited.size())];
  ep.joint_sign = uniform01(rng) < 0.5 ? -1.0 : 1.0;
  if (ep.start == Start::kPastJointLimit && !limited.empty()) {
    const JointModel& j = robot.joints[ep.joint];
    scene.q_start[ep.joint] = ep.joint_sign > 0 ? j.q_max + 0.005 + 0.045 * uniform01(rng)
                                                : j.q_min - 0.005 - 0.045 * uniform01(rng);
    ep.strategy = Strategy::kDeeperThenOut;
  }
  KinematicsData data(robot);
  forwardKinematics(robot, scene.q_start, &data);

  // obstacles 5 mm to 5 cm from random points of the links, clear of the arm (but one, for a
  // start inside an obstacle, 2 to 10 mm into it)
  const std::vector<ArmCapsule> caps = armCapsules(robot);
  const int count = 3 + uniformInt(rng, 0, 2);
  for (int k = 0; k < count; ++k) {
    const bool inside = ep.start == Start::kInsideObstacle && k == 0;
    for (int attempt = 0; attempt < 100; ++attempt) {
      int idx;
      do {
        idx = static_cast<int>(uniformBelow(rng, caps.size()));
      } while (caps[idx].link == data.chain.front());  // not the link at the base
      const CapsuleModel& cap = caps[idx].capsule;
      const Eigen::Isometry3d& X = data.X_W_L[caps[idx].link];
      const Eigen::Vector3d p = X * (cap.p_L_a + uniform01(rng) * (cap.p_L_b - cap.p_L_a));
      const Eigen::Vector3d axis = (X.linear() * (cap.p_L_b - cap.p_L_a)).normalized();
      Eigen::Vector3d dir = standardNormalVector(rng);
      if (axis.allFinite()) dir -= dir.dot(axis) * axis;
      dir.normalize();
      const double gap = inside ? -(0.002 + 0.008 * uniform01(rng)) : 0.005 + 0.045 * uniform01(rng);
      const double shape = uniform01(rng);
      std::vector<ObstacleModel> added;
      if (shape < 0.3 || inside) {
        ObstacleModel o;
        o.shape = ObstacleShape::kSphere;
        o.radius = 0.03 + 0.08 * uniform01(rng);
        o.X_W_O.translation() = p + dir * (cap.radius + gap + o.radius);
        added.push_back(o);
      } else if (shape < 0.55) {
        ObstacleModel o;
        o.shape = ObstacleShape::kBox;
        const double size = 0.03 + 0.08 * uniform01(rng);
        o.half_extents = Eigen::Vector3d(size, 0.5 * size + 0.02, size);
        o.X_W_O.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), dir).toRotationMatrix();
        o.X_W_O.translation() = p + dir * (cap.radius + gap + size);
        added.push_back(o);
      } else if (shape < 0.7) {
        ObstacleModel o;
        o.shape = ObstacleShape::kCapsule;
        o.radius = 0.02 + 0.03 * uniform01(rng);
        o.length = 0.1 + 0.2 * uniform01(rng);
        o.X_W_O.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.cross(dir)).toRotationMatrix();
        o.X_W_O.translation() = p + dir * (cap.radius + gap + o.radius);
        added.push_back(o);
      } else {
        // the scanned rock, turned at random (a quaternion's w, x, y, z drawn in that order),
        // its parts as hull obstacles
        const double w = standardNormal(rng);
        const Eigen::Vector3d xyz = standardNormalVector(rng);
        const Eigen::Quaterniond turn = Eigen::Quaterniond(w, xyz.x(), xyz.y(), xyz.z()).normalized();
        const Eigen::Vector3d centre = p + dir * (cap.radius + gap + 0.1);
        for (const ConvexPart& part : rock) {
          ObstacleModel o;
          o.shape = ObstacleShape::kHull;
          o.points = part.points;
          o.margin = part.margin;
          o.X_W_O.linear() = turn.toRotationMatrix();
          o.X_W_O.translation() = centre;
          added.push_back(o);
        }
      }
      std::vector<ObstacleModel> all = scene.obstacles;
      all.insert(all.end(), added.begin(), added.end());
      // every other obstacle clear of the arm; the one to start in, really in
      const double others = clearanceTo(robot, data, scene.obstacles);
      const double with = clearanceTo(robot, data, all);
      const bool ok = inside ? with < -0.001 && others > 0.002 : with > 0.002;
      if (!ok) continue;
      if (inside) ep.inside_obstacle = static_cast<int>(scene.obstacles.size());
      for (ObstacleModel& o : added) {
        o.name = "o" + std::to_string(scene.obstacles.size());
        scene.obstacles.push_back(o);
      }
      break;
    }
  }
  if (ep.start == Start::kInsideObstacle) {
    if (ep.inside_obstacle < 0) {
      ep.start = Start::kFree;  // no placement gave a start inside: a free one instead
    } else {
      ep.strategy = Strategy::kDeeperThenOut;
    }
  }
  ep.command_seed = static_cast<unsigned>(rng());
  return ep;
}

// The user's command of one tick.
class Commander {
 public:
  Commander(const Episode& ep, double duration) : ep_(ep), duration_(duration), rng_(ep.command_seed) {}

  // `garbage` is set when the command is NaN, infinite or out of range on purpose.
  VectorT command(Simulation& sim, bool* garbage) {
    *garbage = false;
    const Scene& scene = ep_.scene;
    const int dim = scene.robot.task_dim();
    const SimulationStep& last = sim.last();
    const double t = last.t;
    const Eigen::Vector3d p_E = last.X_W_E.translation();
    VectorT v = VectorT::Zero(dim);
    auto nearestObstacle = [&]() -> Eigen::Vector3d {
      Eigen::Vector3d best = Eigen::Vector3d::Zero();
      double d = 1e18;
      for (const ObstacleModel& o : scene.obstacles) {
        const double di = (o.X_W_O.translation() - p_E).norm();
        if (di < d) {
          d = di;
          best = o.X_W_O.translation() - p_E;
        }
      }
      return best;
    };
    auto jointMotion = [&](double sign) {
      // the end-effector twist one joint makes
      const MatrixTQ& J = sim.controller().jacobian();
      VectorT out = VectorT::Zero(dim);
      if (J.cols() > ep_.joint) out = sign * J.col(ep_.joint);
      return out;
    };
    switch (ep_.strategy) {
      case Strategy::kTowardObstacle: {
        const LimitationSet& set = sim.controller().limitations();
        for (int i = 0; i < set.count; ++i) v -= set[i].normal;
        v.head<3>() += nearestObstacle().normalized();
        break;
      }
      case Strategy::kTowardJointLimit:
        v = jointMotion(ep_.joint_sign);
        break;
      case Strategy::kTowardSingularity: {
        Eigen::Vector3d radial = p_E;
        if (ep_.command_seed % 2 == 1) radial = -Eigen::Vector3d(p_E.x(), p_E.y(), 0.0);  // onto the base axis
        v.head<3>() = radial;
        break;
      }
      case Strategy::kRandom:
        if (t >= renew_at_) {
          random_ = VectorT::Zero(dim);
          for (int i = 0; i < dim; ++i) random_[i] = standardNormal(rng_);
          renew_at_ = t + 0.1 + 0.2 * uniform01(rng_);
        }
        v = random_;
        break;
      case Strategy::kSignFlips:
        if (--flip_in_ <= 0) {
          sign_ = -sign_;
          flip_in_ = uniformInt(rng_, 2, 10);
        }
        v.head<3>() = sign_ * nearestObstacle();
        if (dim == 6) v.tail<3>() = sign_ * Eigen::Vector3d(0.3, -0.2, 1.0);
        break;
      case Strategy::kGarbage: {
        const double r = uniform01(rng_);
        if (r > 0.1) {
          *garbage = true;
          const int i = uniformInt(rng_, 0, dim - 1);
          v.setConstant(0.05);
          v[i] = r < 0.4 ? std::numeric_limits<double>::quiet_NaN()
                 : r < 0.7 ? (r < 0.55 ? 1.0 : -1.0) * std::numeric_limits<double>::infinity()
                           : 1e6;
          return v;
        }
        v.head<3>() = nearestObstacle();
        break;
      }
      case Strategy::kDeeperThenOut: {
        // deeper, then out, turning over 0.1 s as a hand on a stick does (abrupt reversals are
        // kSignFlips' part, from free starts)
        const double sign = std::clamp((0.5 * duration_ - t) / 0.05, -1.0, 1.0);
        if (ep_.start == Start::kPastJointLimit) {
          v = jointMotion(sign * ep_.joint_sign);
        } else {
          // deeper: at the obstacle and against the limitations; out: along their normals
          const Eigen::Vector3d to = scene.obstacles[ep_.inside_obstacle].X_W_O.translation() - p_E;
          const LimitationSet& set = sim.controller().limitations();
          for (int i = 0; i < set.count; ++i) v -= sign * set[i].normal;
          if (sign > 0 || v.norm() < 1e-9) v.head<3>() += sign * to.normalized();
        }
        break;
      }
    }
    // at the sweep's speeds, keeping the direction: the linear part at kSpeed, or the angular
    // part of a 6-D command at kAngularSpeed, whichever comes first
    if (!v.allFinite() || v.norm() < 1e-12) return VectorT::Zero(dim);
    double scale = 1e18;
    const double linear = v.head<3>().norm();
    if (linear > 1e-12) scale = kSpeed / linear;
    if (dim == 6 && v.tail<3>().norm() > 1e-12) scale = std::min(scale, kAngularSpeed / v.tail<3>().norm());
    VectorT out = v * scale;
    if (ep_.strategy == Strategy::kDeeperThenOut) out *= std::min(1.0, std::abs(0.5 * duration_ - t) / 0.05);
    return out;
  }

 private:
  const Episode& ep_;
  double duration_;
  RandomEngine rng_;
  VectorT random_;
  double renew_at_ = -1.0;
  double sign_ = 1.0;
  int flip_in_ = 5;
};

double jointExcess(const RobotModel& robot, const VectorQ& q, int j) {
  const JointModel& joint = robot.joints[j];
  if (joint.continuous) return 0.0;
  return std::max({0.0, joint.q_min - q[j], q[j] - joint.q_max});
}

EpisodeResult runEpisode(const Episode& ep, FilterMode mode, const StressOptions& options) {
  const RobotModel& robot = ep.scene.robot;
  SimulationOptions sim_options;
  sim_options.mode = mode;
  sim_options.dynamics = options.dynamics;
  Simulation sim(ep.scene, sim_options);
  // where the start stands: the depth it starts in an obstacle, how far past each limit
  KinematicsData data(robot);
  forwardKinematics(robot, ep.scene.q_start, &data);
  const double start_penetration = std::max(0.0, -clearanceTo(robot, data, ep.scene.obstacles));
  std::vector<double> start_excess(robot.dof());
  for (int j = 0; j < robot.dof(); ++j) start_excess[j] = jointExcess(robot, ep.scene.q_start, j);

  EpisodeResult r;
  Commander commander(ep, options.episode_s);
  const double period = ep.scene.period();
  const long ticks = std::lround(options.episode_s / period);
  double clearance_at_turn = 0.0, excess_at_turn = 0.0;
  for (long k = 0; k < ticks; ++k) {
    bool garbage = false;
    const VectorT v_user = commander.command(sim, &garbage);
    const SimulationStep& s = sim.step(v_user);
    const TickResult& tick = sim.controller().result();
    ++r.ticks;
    if (s.status != FilterStatus::kFree) ++r.limited_ticks;
    r.nan = r.nan || !s.q.allFinite() || !s.qd.allFinite() || !s.v_executed.allFinite() ||
            !s.X_W_E.matrix().allFinite();
    r.penetration = std::max(r.penetration, -s.min_clearance_protected - start_penetration);
    for (int j = 0; j < robot.dof(); ++j) {
      r.joint_excess = std::max(r.joint_excess, jointExcess(robot, s.q, j) - start_excess[j]);
    }
    // the twist the controller sends, against the command (nothing on a garbage command): the
    // whole twist's norm, as the sliding filters treat it
    const VectorT& sent = tick.v_executed;
    const double user = garbage ? 0.0 : v_user.norm();
    const double user_linear = garbage ? 0.0 : v_user.head<3>().norm();
    const double excess = sent.norm() - user;
    if (excess > 1e-9 + 1e-9 * user) {
      ++r.speed_excess_ticks;
      r.speed_excess = std::max(r.speed_excess, excess);
    }
    if (garbage && sent.norm() > 1e-3) r.garbage_moved = true;
    if (!garbage && user_linear > 0.01 && sent.head<3>().norm() < 0.1 * user_linear) r.stuck_s += period;
    if (k == ticks / 2) {
      clearance_at_turn = s.min_clearance_protected;
      excess_at_turn = jointExcess(robot, s.q, ep.joint);
    }
  }
  const SimulationStep& end = sim.last();
  // told to move out for the second half: out by 1 mm, or clear
  if (ep.start == Start::kInsideObstacle) {
    r.recovered = end.min_clearance_protected > 0.0 ||
                  end.min_clearance_protected > clearance_at_turn + 0.001;
  } else if (ep.start == Start::kPastJointLimit) {
    const double excess = jointExcess(robot, end.q, ep.joint);
    r.recovered = excess == 0.0 || excess < excess_at_turn - 0.001;
  }
  return r;
}

}  // namespace

std::string robotsLabel(const std::vector<RobotModel>& robots) {
  std::string label;
  for (const RobotModel& robot : robots) {
    const std::vector<int> chain = chainLinks(robot);
    if (!label.empty()) label += "; ";
    label += robot.name + " (" + std::to_string(robot.dof()) + " joints";
    if (!chain.empty()) label += ", " + robot.links[chain.front()].name + " to " + robot.links[chain.back()].name;
    label += ")";
  }
  return label;
}

StressReport runStress(const StressOptions& options, const std::function<void(int)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<RobotModel> robots =
      !options.robots.empty() ? options.robots
                              : std::vector<RobotModel>{loadRobotFile(resolveRobotPath("ur5")),
                                                        loadRobotFile(resolveRobotPath("jaco3"))};
  for (const RobotModel& robot : robots) {
    // the episodes place obstacles beside the capsules of the links that move
    const std::vector<int> chain = chainLinks(robot);
    bool beside = false;
    for (const ArmCapsule& c : armCapsules(robot)) beside |= chain.empty() || c.link != chain.front();
    if (!beside) {
      throw InputError("--robot: " + robot.name +
                       ": expected capsules on a link past the first of its chain (the sweep places "
                       "obstacles beside the links that move)");
    }
  }
  const std::vector<ConvexPart> rock = scannedRock();
  const int n = options.episodes;
  const int modes = static_cast<int>(options.modes.size());
  std::vector<EpisodeResult> results(static_cast<std::size_t>(n) * modes);
  std::vector<Start> starts(n);
  std::vector<Strategy> strategies(n);
  std::atomic<int> next{0}, done{0};
  std::mutex progress_mutex;
  auto worker = [&] {
    for (int e = next++; e < n; e = next++) {
      const Episode ep = makeEpisode(robots, rock, options.seed, options.first_episode + e);
      starts[e] = ep.start;
      strategies[e] = ep.strategy;
      for (int m = 0; m < modes; ++m) results[static_cast<std::size_t>(e) * modes + m] = runEpisode(ep, options.modes[m], options);
      const int d = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(d);
      }
    }
  };
  const int threads = std::max(1, std::min(n, options.threads > 0 ? options.threads
                                                                    : static_cast<int>(std::thread::hardware_concurrency())));
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();

  // summed in episode order: the same report whatever the threads
  StressReport report;
  report.options = options;
  report.options.robots.clear();
  report.robots = robotsLabel(robots);
  for (int m = 0; m < modes; ++m) {
    ModeStress s;
    s.mode = options.modes[m];
    for (int e = 0; e < n; ++e) {
      const EpisodeResult& r = results[static_cast<std::size_t>(e) * modes + m];
      ++s.episodes;
      s.ticks += r.ticks;
      s.limited_ticks += r.limited_ticks;
      s.penetrations += r.penetration > 1e-3;
      keepWorst(r.penetration, options.first_episode + e, &s.worst_penetration,
                &s.worst_penetration_episode);
      s.joint_limit_violations += r.joint_excess > 1e-3;
      keepWorst(r.joint_excess, options.first_episode + e, &s.worst_joint_excess,
                &s.worst_joint_excess_episode);
      s.nan += r.nan;
      s.speed_excess_ticks += r.speed_excess_ticks;
      s.worst_speed_excess = std::max(s.worst_speed_excess, r.speed_excess);
      s.stuck_us += std::lround(r.stuck_s * 1e6);
      if (starts[e] == Start::kInsideObstacle) {
        ++s.inside_starts;
        s.inside_recovered += r.recovered;
      } else if (starts[e] == Start::kPastJointLimit) {
        ++s.past_limit_starts;
        s.past_limit_recovered += r.recovered;
      }
      if (strategies[e] == Strategy::kGarbage) {
        ++s.garbage_episodes;
        s.garbage_moved += r.garbage_moved;
      }
      const bool violated = r.penetration > 1e-3 || r.joint_excess > 1e-3 || r.nan || r.speed_excess_ticks > 0;
      if (violated && s.violating.size() < 20) s.violating.push_back(options.first_episode + e);
    }
    report.modes.push_back(s);
  }
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

std::string stressTable(const StressReport& report) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line,
                "%d episodes from %d, of %.1f s, seed %u, %s, in %.0f s\n",
                report.options.episodes, report.options.first_episode, report.options.episode_s, report.options.seed,
                report.options.dynamics == Dynamics::kKinematic ? "kinematic" : "dynamics", report.wall_s);
  out += line;
  if (!report.robots.empty()) out += "robots: " + report.robots + "\n";
  std::snprintf(line, sizeof line, "%-7s %8s %8s %9s %6s %5s %8s %9s %12s %12s %9s\n", "mode", "penetr.", "joint",
                "NaN", "speed", "", "stuck[s]", "limited", "inside out", "past lim. out", "garbage");
  out += line;
  for (const ModeStress& s : report.modes) {
    std::snprintf(line, sizeof line, "%-7s %8d %8d %9d %6ld %5s %8.1f %8.0f%% %5d of %-4d %5d of %-4d %3d of %d\n",
                  toString(s.mode), s.penetrations, s.joint_limit_violations, s.nan, s.speed_excess_ticks, "",
                  s.stuck_us * 1e-6, 100.0 * s.limited_ticks / std::max(1L, s.ticks), s.inside_recovered,
                  s.inside_starts, s.past_limit_recovered, s.past_limit_starts, s.garbage_moved,
                  s.garbage_episodes);
    out += line;
  }
  for (const ModeStress& s : report.modes) {
    if (s.violating.empty()) continue;
    out += std::string(toString(s.mode)) + " violated in episode" + (s.violating.size() > 1 ? "s" : "");
    for (int e : s.violating) out += " " + std::to_string(e);
    out += s.violating.size() == 20 ? " ... (the first 20)\n" : "\n";
  }
  out += "penetr.: episodes with a penetration > 1 mm beyond the start; joint: past a limit > 1 mrad beyond "
         "the start;\nspeed: ticks where the sent twist |J qd| beat the command; inside/past lim. out: starts "
         "inside a limitation that got out\nwhen told to; garbage: episodes moved by NaN, infinite or huge "
         "commands\n";
  return out;
}

nlohmann::json stressJson(const StressReport& report) {
  const StressOptions& o = report.options;
  nlohmann::json modes = nlohmann::json::object(), names = nlohmann::json::array();
  for (const ModeStress& s : report.modes) {
    names.push_back(toString(s.mode));
    modes[toString(s.mode)] = {{"episodes", s.episodes},
                               {"ticks", s.ticks},
                               {"limited_ticks", s.limited_ticks},
                               {"penetrations", s.penetrations},
                               {"worst_penetration_m", s.worst_penetration},
                               {"worst_penetration_episode", s.worst_penetration_episode},
                               {"joint_limit_violations", s.joint_limit_violations},
                               {"worst_joint_excess_rad", s.worst_joint_excess},
                               {"worst_joint_excess_episode", s.worst_joint_excess_episode},
                               {"nan", s.nan},
                               {"speed_excess_ticks", s.speed_excess_ticks},
                               {"worst_speed_excess", s.worst_speed_excess},
                               {"stuck_us", s.stuck_us},
                               {"inside_starts", s.inside_starts},
                               {"inside_recovered", s.inside_recovered},
                               {"past_limit_starts", s.past_limit_starts},
                               {"past_limit_recovered", s.past_limit_recovered},
                               {"garbage_episodes", s.garbage_episodes},
                               {"garbage_moved", s.garbage_moved},
                               {"violating_episodes", s.violating}};
  }
  return {{"sweep",
           {{"seed", o.seed},
            {"first_episode", o.first_episode},
            {"episodes", o.episodes},
            {"episode_s", o.episode_s},
            {"dynamics", o.dynamics == Dynamics::kKinematic ? "kinematic" : "multibody"},
            {"modes", names},
            {"robots", report.robots},
            {"wall_s", report.wall_s}}},
          {"modes", modes}};
}

}  // namespace glissade
