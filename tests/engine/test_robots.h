// Shared helpers for tests: the robots of assets/robots and seeded random configurations.
#pragma once

#include <random>
#include <string>

#include "glissade/kinematics/kinematics.h"
#include "glissade/scene/robot_file.h"

namespace glissade::testing {

// Loads assets/robots/NAME.yaml from the source tree.
inline RobotModel loadAssetRobot(const std::string& name) {
  return loadRobotFile(std::string(GLISSADE_TEST_ASSET_DIR) + "/robots/" + name + ".yaml");
}

// A uniformly random configuration within the joint limits (continuous joints in [-pi, pi]).
inline VectorQ randomConfiguration(const RobotModel& robot, std::mt19937* rng,
                                   double inset = 0.0) {
  VectorQ q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const JointModel& j = robot.joints[i];
    const double lo = j.continuous ? -M_PI : j.q_min + inset;
    const double hi = j.continuous ? M_PI : j.q_max - inset;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(*rng);
  }
  return q;
}

// The UR5 with four coupled joints in its chain (as URDF's <mimic> makes them), each with a
// capsule of its own: a revolute one between joints 1 and 2 that follows joint 4 (a leader
// further out, theta = -0.7 q4 + 0.2), a prismatic one after the last joint that follows
// joint 1 (theta = 0.05 q1 + 0.01 m), a revolute one before the first joint that follows
// joint 5 (theta = 0.3 q5) and a prismatic one right after the first coupled one that follows
// joint 0 (theta = 0.02 q0 m). The chain: coupled 2, 0, 1, coupled 0, coupled 3, 2, 3, 4, 5,
// coupled 1 (links 8, 0, 1, 6, 9, 2, 3, 4, 5, 7).
inline RobotModel ur5WithCoupledJoints() {
  RobotModel robot = loadAssetRobot("ur5");
  robot.name = "ur5 with coupled joints";
  CoupledJointModel elbow;
  elbow.joint.name = "coupled_elbow";
  elbow.joint.X_parent_joint = Eigen::Translation3d(0.02, -0.01, 0.04) *
                               Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX());
  elbow.joint.sign = -0.7;
  elbow.joint.offset = 0.2;
  elbow.joint.continuous = true;
  elbow.joint.qd_max = 3.0;
  elbow.joint.torque_max = 150.0;  // N m, as the UR5's elbow
  elbow.leader = 4;
  elbow.after = 1;
  CoupledJointModel slide;
  slide.joint.name = "coupled_slide";
  slide.joint.type = JointType::kPrismatic;
  slide.joint.X_parent_joint = Eigen::Translation3d(0.0, 0.03, 0.02) *
                               Eigen::AngleAxisd(-0.6, Eigen::Vector3d::UnitY());
  slide.joint.sign = 0.05;
  slide.joint.offset = 0.01;
  slide.joint.q_min = -0.5;
  slide.joint.q_max = 0.5;
  slide.joint.qd_max = 0.5;
  slide.joint.torque_max = 200.0;
  slide.leader = 1;
  slide.after = 5;
  CoupledJointModel turntable;
  turntable.joint.name = "coupled_turntable";
  turntable.joint.X_parent_joint = Eigen::Translation3d(0.01, 0.0, 0.02) *
                                   Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY());
  turntable.joint.sign = 0.3;
  turntable.joint.continuous = true;
  turntable.joint.qd_max = 3.0;
  turntable.joint.torque_max = 1000.0;  // N m: it carries the whole arm
  turntable.leader = 5;
  turntable.after = -1;
  CoupledJointModel elbow_slide = slide;
  elbow_slide.joint.name = "coupled_elbow_slide";
  elbow_slide.joint.X_parent_joint = Eigen::Translation3d(0.0, 0.0, 0.03) *
                                     Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX());
  elbow_slide.joint.sign = 0.02;
  elbow_slide.joint.offset = 0.0;
  elbow_slide.leader = 0;
  elbow_slide.after = 1;
  robot.coupled = {elbow, slide, turntable, elbow_slide};
  LinkModel elbow_link;
  elbow_link.name = "coupled_elbow_link";
  elbow_link.mass = 0.4;
  elbow_link.p_L_com = Eigen::Vector3d(0.0, 0.0, 0.03);
  elbow_link.I_com = Eigen::Vector3d(2e-3, 2e-3, 1e-3).asDiagonal();
  elbow_link.capsules = {{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.06}, 0.04}};
  LinkModel slide_link = elbow_link;
  slide_link.name = "coupled_slide_link";
  slide_link.capsules = {{{0.0, 0.0, 0.0}, {0.05, 0.0, 0.03}, 0.02}};
  LinkModel turntable_link = elbow_link;
  turntable_link.name = "coupled_turntable_link";
  LinkModel elbow_slide_link = slide_link;
  elbow_slide_link.name = "coupled_elbow_slide_link";
  robot.links.push_back(elbow_link);
  robot.links.push_back(slide_link);
  robot.links.push_back(turntable_link);
  robot.links.push_back(elbow_slide_link);
  // the tool flange on the slide's link
  robot.X_Ln_E = Eigen::Translation3d(0.01, 0.0, 0.05) * Eigen::Isometry3d::Identity();
  return robot;
}

}  // namespace glissade::testing
