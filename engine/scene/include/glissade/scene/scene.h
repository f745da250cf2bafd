// A scene: the robot, where it starts, its surroundings and the task (assets/scenes/*.yaml).
#pragma once

#include <string>
#include <vector>

#include "glissade/controllers/limitation_builder.h"
#include "glissade/controllers/protection_zone.h"
#include "glissade/geometry/obstacle.h"
#include "glissade/io/input_error.h"
#include "glissade/kinematics/robot_model.h"
#include "glissade/scan/scan_pipeline.h"

namespace glissade {

// One target of the task: reach a position, optionally an orientation, within tolerances.
struct TaskTarget {
  std::string name;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // target position of the end effector [m]
  double tolerance = 0.02;                        // distance within which it counts [m]
  bool has_orientation = false;
  Eigen::Quaterniond R_W = Eigen::Quaterniond::Identity();  // target orientation of the tool
  double angle_tolerance = 0.0;                   // [rad]

  // True if the end-effector pose X_W_E satisfies the target.
  bool reachedBy(const Eigen::Isometry3d& X_W_E) const;
};

// A scripted obstacle motion: poses at key times, interpolated linearly (slerp for rotation).
struct ObstaclePath {
  int obstacle = -1;                     // index in Scene::obstacles
  std::vector<double> times;             // increasing key times [s]
  std::vector<Eigen::Isometry3d> poses;  // X_W_O at each key time
  bool loop = false;                     // restart after the last key time

  // Pose at time t (held before the first and after the last key, unless looping).
  Eigen::Isometry3d poseAt(double t) const;
  // Linear velocity of the obstacle frame's origin at time t [m/s].
  Eigen::Vector3d velocityAt(double t) const;
  // Angular velocity of the obstacle frame at time t, in the world [rad/s].
  Eigen::Vector3d angularVelocityAt(double t) const;
};

// A scan a scene names by its recipe (`scans:`). loadScene reads the recipe only; its obstacles
// come from resolveScans (scene_scans.h): decomposed once, then read from the cache.
struct SceneScan {
  std::string name;        // its obstacles are NAME_0, NAME_1, ...
  ScanRecipe recipe;
  bool is_protected = true;
  InputLocation name_field, input_field;  // where the recipe was read, for later errors
  bool resolved = false;   // its obstacles are in Scene::obstacles
  ScanReport report;       // report.from_cache: read from the cache rather than decomposed
  std::string cache_key;
  int first_obstacle = 0;  // index of NAME_0 in Scene::obstacles (before resolving: where they go)
  int obstacle_count = 0;
};

// A whole scene, read once and validated. Its surroundings (obstacles, zones, scans and scan
// meshes) may come from fragment files it includes.
struct Scene {
  std::string name;
  std::string description;
  std::string source;  // the file it was read from
  RobotModel robot;
  VectorQ q_start;
  double control_rate = 500.0;  // [Hz]
  LimitationOptions limitations;
  std::vector<ObstacleModel> obstacles;
  std::vector<ObstaclePath> paths;
  std::vector<ProtectionZone> zones;
  std::vector<TaskTarget> task;
  std::vector<SceneScan> scans;
  std::vector<std::string> scan_meshes;  // cleaned scans behind the obstacles, display only
  std::vector<std::string> fragments;    // the fragment files read, in order

  double period() const { return 1.0 / control_rate; }
};

// Reads and validates a scene file (schema: assets/scenes/README.md) and the fragments it
// includes: it reads files and nothing else. Scans named by recipe are read as recipes, their
// obstacles left out until resolveScans (scene_scans.h) decomposes them or reads them from the
// cache. Errors are InputErrors naming the file, line, field, value and what was expected.
Scene loadScene(const std::string& path);

// Resolves a scene argument: an existing path, or a name under assets/scenes/ ("ch3-zones").
std::string resolveScenePath(const std::string& name_or_path);

}  // namespace glissade
