// A scene for quick study trials in the tests: the 3-DOF Jaco of ch1-waypoints at its start
// pose, no obstacles, 100 Hz, and two targets 3 cm apart starting 3 cm from the end effector,
// so that a proportional pursuit does a trial in well under a second of simulated time.
#pragma once

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

#include "glissade/kinematics/kinematics.h"
#include "glissade/scene/scene.h"
#include "glissade/scene/scene_scans.h"

namespace glissade::study::testing {

inline void writeFile(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << text;
}

// Writes the scene to `path`; `assets` is the source tree's assets/ directory.
inline void writeQuickTrialScene(const std::string& path, const std::string& assets = GLISSADE_TEST_ASSET_DIR) {
  const Scene ch1 = loadSceneWithScans(assets + "/scenes/ch1-waypoints.yaml");
  KinematicsData data(ch1.robot);
  forwardKinematics(ch1.robot, ch1.q_start, &data);
  const Eigen::Vector3d p = data.X_W_E.translation();
  auto position = [](const Eigen::Vector3d& x) {
    std::ostringstream out;
    out << std::setprecision(17) << "[" << x.x() << ", " << x.y() << ", " << x.z() << "]";
    return out.str();
  };
  std::ostringstream start;
  start << std::setprecision(17) << "[";
  for (int i = 0; i < ch1.q_start.size(); ++i) start << (i ? ", " : "") << ch1.q_start[i];
  start << "]";
  writeFile(path, "name: reach\n"
                  "robot: " + assets + "/robots/jaco3.yaml\n"
                  "start: " + start.str() + "\n"
                  "control_rate: 100\n"
                  "task:\n"
                  "  - {name: near, position: " + position(p + Eigen::Vector3d(0.03, 0, 0)) +
                  ", tolerance: 0.01}\n"
                  "  - {name: far, position: " + position(p + Eigen::Vector3d(0.03, 0.03, 0)) +
                  ", tolerance: 0.01}\n");
}

}  // namespace glissade::study::testing
