// A recorded trial of the simulator's control tick: the robot, its zones and tick settings, and
// for every tick what went in (q, qd, the user's command, the distances from the Bullet world)
// and what came out (joint velocities, filtered command, status). Written by record_trial.cc
// (built with the engine), read by one_khz_loop.cc (built against the installed controllers
// package only), so it depends on nothing but that package.
//
// One function, visit(), walks every field for both directions, so that what is written and
// what is read cannot drift apart. The format is raw native doubles and ints: the file is made
// and read on the same machine by the same test.
#pragma once

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <glissade/controllers/control_tick.h>

namespace glissade::package {

struct RecordedTick {
  VectorQ q, qd;                             // the tick's inputs
  VectorT v_user;
  std::vector<GeometryDistance> distances;
  VectorQ qd_sent;                           // its outputs
  VectorT v_filtered;
  int status = 0;
  int active_count = 0;
};

struct TrialRecording {
  std::string scene;
  RobotModel robot;
  std::vector<ProtectionZone> zones;
  TeleopConfig config;
  std::vector<RecordedTick> ticks;
};

class Writer {
 public:
  explicit Writer(const std::string& path) : out_(path, std::ios::binary) {
    if (!out_) throw std::runtime_error(path + ": cannot write");
  }
  static constexpr bool kReading = false;
  void raw(void* p, std::size_t n) { out_.write(static_cast<const char*>(p), static_cast<std::streamsize>(n)); }
  std::size_t size(std::size_t n) {
    std::uint64_t v = n;
    raw(&v, sizeof v);
    return n;
  }

 private:
  std::ofstream out_;
};

class Reader {
 public:
  explicit Reader(const std::string& path) : in_(path, std::ios::binary) {
    if (!in_) throw std::runtime_error(path + ": cannot read");
  }
  static constexpr bool kReading = true;
  void raw(void* p, std::size_t n) {
    if (!in_.read(static_cast<char*>(p), static_cast<std::streamsize>(n))) {
      throw std::runtime_error("recording: ends early");
    }
  }
  std::size_t size(std::size_t) {
    std::uint64_t v = 0;
    raw(&v, sizeof v);
    if (v > (1u << 26)) throw std::runtime_error("recording: a count of " + std::to_string(v));
    return static_cast<std::size_t>(v);
  }

 private:
  std::ifstream in_;
};

template <typename A>
void field(A& a, double& v) { a.raw(&v, sizeof v); }
template <typename A>
void field(A& a, int& v) { a.raw(&v, sizeof v); }
template <typename A>
void field(A& a, bool& v) {
  int i = v ? 1 : 0;
  field(a, i);
  v = i != 0;
}
template <typename A, typename E>
  requires std::is_enum_v<E>
void field(A& a, E& v) {
  int i = static_cast<int>(v);
  field(a, i);
  v = static_cast<E>(i);
}
template <typename A>
void field(A& a, std::string& s) {
  s.resize(a.size(s.size()));
  a.raw(s.data(), s.size());
}
template <typename A, typename Scalar, int R, int C, int O, int MR, int MC>
void field(A& a, Eigen::Matrix<Scalar, R, C, O, MR, MC>& m) {
  const std::size_t rows = a.size(static_cast<std::size_t>(m.rows()));
  const std::size_t cols = a.size(static_cast<std::size_t>(m.cols()));
  if constexpr (A::kReading) m.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  a.raw(m.data(), sizeof(Scalar) * rows * cols);
}
template <typename A>
void field(A& a, Eigen::Isometry3d& X) { field(a, X.matrix()); }
template <typename A, typename T>
void field(A& a, std::vector<T>& v) {
  v.resize(a.size(v.size()));
  for (T& x : v) field(a, x);
}

template <typename A>
void field(A& a, JointModel& j) {
  field(a, j.name), field(a, j.X_parent_joint), field(a, j.sign), field(a, j.offset);
  field(a, j.continuous), field(a, j.q_min), field(a, j.q_max), field(a, j.qd_max);
  field(a, j.torque_max), field(a, j.qdd_max);
}
template <typename A>
void field(A& a, CapsuleModel& c) { field(a, c.p_L_a), field(a, c.p_L_b), field(a, c.radius); }
template <typename A>
void field(A& a, LinkModel& l) {
  field(a, l.name), field(a, l.mass), field(a, l.p_L_com), field(a, l.I_com), field(a, l.capsules);
}
template <typename A>
void field(A& a, CollisionPointModel& p) { field(a, p.link), field(a, p.p_L), field(a, p.radius); }
template <typename A>
void field(A& a, SingularityModel& s) {
  field(a, s.name), field(a, s.kind), field(a, s.joint), field(a, s.values), field(a, s.link);
  field(a, s.p_L), field(a, s.tolerance);
}
template <typename A>
void field(A& a, RobotModel& r) {
  field(a, r.name), field(a, r.task_space), field(a, r.joints), field(a, r.links);
  field(a, r.X_Ln_E), field(a, r.points), field(a, r.singularities);
}
template <typename A>
void field(A& a, ProtectionZone& z) {
  field(a, z.name), field(a, z.region), field(a, z.X_W_Z), field(a, z.half_extents);
  field(a, z.radius), field(a, z.normals);
}
template <typename A>
void field(A& a, LimitationOptions& o) {
  field(a, o.geometry), field(a, o.activation), field(a, o.activation_distance);
  field(a, o.activation_angle), field(a, o.automatic_floor), field(a, o.automatic_factor);
  field(a, o.clearance), field(a, o.period), field(a, o.obstacles), field(a, o.joint_limits);
  field(a, o.singularities), field(a, o.zones), field(a, o.joint_limit_normal);
  field(a, o.conditioning_limitation), field(a, o.sigma_activation), field(a, o.sigma_min);
}
template <typename A>
void field(A& a, TeleopConfig& c) {
  field(a, c.mode), field(a, c.limitations), field(a, c.filter.task_dim), field(a, c.filter.period);
  field(a, c.filter.max_linear_speed), field(a, c.filter.max_angular_speed);
  field(a, c.filter.sliding.stuck_ratio), field(a, c.filter.sliding.tolerance);
  field(a, c.filter.vsd.mass), field(a, c.filter.vsd.stiffness), field(a, c.filter.vsd.damping);
  field(a, c.damping.sigma_threshold), field(a, c.damping.lambda_max), field(a, c.period);
}
template <typename A>
void field(A& a, GeometryDistance& d) {
  field(a, d.link), field(a, d.geometry), field(a, d.obstacle), field(a, d.distance);
  field(a, d.p_W_arm), field(a, d.p_W_obstacle), field(a, d.n_W), field(a, d.v_W_obstacle);
}
template <typename A>
void field(A& a, RecordedTick& t) {
  field(a, t.q), field(a, t.qd), field(a, t.v_user), field(a, t.distances);
  field(a, t.qd_sent), field(a, t.v_filtered), field(a, t.status), field(a, t.active_count);
}
template <typename A>
void field(A& a, TrialRecording& r) {
  field(a, r.scene), field(a, r.robot), field(a, r.zones), field(a, r.config), field(a, r.ticks);
}

inline void writeRecording(const std::string& path, TrialRecording recording) {
  Writer w(path);
  field(w, recording);
}

inline TrialRecording readRecording(const std::string& path) {
  Reader r(path);
  TrialRecording recording;
  field(r, recording);
  return recording;
}

}  // namespace glissade::package
