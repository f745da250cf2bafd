// What the 3-D view draws in one frame: a plain copy of the simulation's state, taken by the
// control thread and read by the renderer (no pointers into the simulation).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "glissade/controllers/filter_status.h"
#include "glissade/sim/simulation.h"

namespace glissade {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// A line from a point of the arm to the nearest point of an obstacle.
struct DistanceLine {
  Eigen::Vector3d p_W_arm = Eigen::Vector3d::Zero();       // [m]
  Eigen::Vector3d p_W_obstacle = Eigen::Vector3d::Zero();  // [m]
  double distance = 0.0;                                   // signed [m]
  double activation_distance = 0.05;                       // where it starts to act [m]
};

// One frame's worth of state.
struct ViewSnapshot {
  double t = 0.0;                           // simulated time [s]
  VectorQ q;                                // [rad]
  std::vector<Eigen::Isometry3d> X_W_L;     // every link frame
  Eigen::Isometry3d X_W_E = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> X_W_O;     // every obstacle
  Vector6d V_W_user = Vector6d::Zero();      // the command at the tool [m/s, rad/s]
  Vector6d V_W_executed = Vector6d::Zero();  // what the arm did [m/s, rad/s]
  std::vector<DistanceLine> distance_lines;  // nearest obstacle of each arm geometry
  std::vector<Eigen::Vector3d> active_normals;  // linear part of each active limitation [-]
  std::vector<bool> zone_occupied;          // the tool is inside zone i
  int target = 0;                           // current target (== task size when done)
  FilterStatus status = FilterStatus::kFree;
  bool in_contact = false;
};

// Takes a snapshot of `sim` after its last tick.
void takeSnapshot(Simulation& sim, ViewSnapshot* out);

}  // namespace glissade
