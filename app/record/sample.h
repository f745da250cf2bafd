// One recorded control tick of a trial, as the samples table stores it.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <string>
#include <string_view>

namespace glissade::record {

// Joint columns of the samples table (q1..q8): the engine's kMaxDof.
inline constexpr int kSampleMaxDof = 8;
// Twist columns of each velocity (vx vy vz wx wy wz): the engine's kMaxTaskDim.
inline constexpr int kSampleMaxTaskDim = 6;

// The state of one control tick. Fixed-size arrays, so that a buffer of samples never
// allocates; the entries past `dof` and `task_dim` are stored as NULL, and so is NaN, which
// reads back as NaN.
struct Sample {
  std::int64_t tick = 0;  // control tick since the trial started
  double t = 0.0;         // simulation time [s]
  int dof = 0;            // joints in q, at most kSampleMaxDof
  std::array<double, kSampleMaxDof> q{};  // measured joint positions [rad]
  int task_dim = 0;       // components in the twists, at most kSampleMaxTaskDim
  std::array<double, kSampleMaxTaskDim> V_WE_user{};      // the command [m/s, rad/s]
  std::array<double, kSampleMaxTaskDim> V_WE_executed{};  // reached, J(q) qd [m/s, rad/s]
  std::array<double, 3> p_WE{};  // end-effector position in the world [m]
  double min_clearance = 0.0;    // signed distance of the arm to the obstacles [m]
  std::string_view status;       // the filter's status, e.g. "sliding"
  std::string_view mode;         // the filter mode, e.g. "trtr"
};

// Short texts (a sample's status and mode) kept once, so that buffered and read-back samples
// can point at them: a name is copied the first time it is seen, never again.
class NameTable {
 public:
  // Returns a view of the kept copy of `name`, which lives as long as the table.
  std::string_view intern(std::string_view name) {
    for (const std::string& kept : names_) {
      if (kept == name) return kept;
    }
    return names_.emplace_back(name);
  }

 private:
  std::deque<std::string> names_;  // a deque never moves its elements: the views stay valid
};

}  // namespace glissade::record
