// What the limitations need to know of the robot's surroundings: the signed distances between
// pieces of the arm's geometry and nearby obstacles, from any source (glissade's Bullet world,
// FCL, a depth camera). Plain structs: the limitation builder reads nothing else of the world.
#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "glissade/kinematics/robot_model.h"

namespace glissade {

// The distance to nothing: no obstacle near, or none at all [m].
inline constexpr double kNoDistance = std::numeric_limits<double>::infinity();

// Which geometry of the arm the distances are measured from.
enum class ArmGeometry {
  kCapsules,  // the link capsules: every part of a link is covered
  kPoints,    // the thesis's collision points (spheres with the link radius, Fig. 3.3)
};

// The signed distance between one piece of arm geometry and one obstacle.
struct GeometryDistance {
  int link = -1;      // link carrying the arm geometry
  int geometry = -1;  // capsule index (in the robot's order, all links) or point index
  int obstacle = -1;  // obstacle index
  double distance = 0.0;  // signed distance, < 0 when they overlap [m]
  Eigen::Vector3d p_W_arm = Eigen::Vector3d::Zero();       // witness point on the arm
  Eigen::Vector3d p_W_obstacle = Eigen::Vector3d::Zero();  // witness point on the obstacle
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();  // unit normal from the obstacle to the arm
  Eigen::Vector3d v_W_obstacle = Eigen::Vector3d::Zero();  // velocity of the obstacle's witness
                                                           // point (scripted obstacles) [m/s]
};

// A flat list of all link capsules of a robot, with their link.
struct ArmCapsule {
  int link = 0;
  CapsuleModel capsule;
};

// Collects the capsules of every link, in link order.
std::vector<ArmCapsule> armCapsules(const RobotModel& robot);

}  // namespace glissade
