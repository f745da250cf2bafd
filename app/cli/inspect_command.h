// `glissade inspect`: why will the arm not go there? Everything one tick sees, as JSON.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace glissade {

// Arguments of `glissade inspect`.
struct InspectOptions {
  std::string scene;                    // scene name or file (robot, obstacles, zones, options)
  std::string robot = "ur5";            // robot name or file, when there is no scene
  std::string base;                     // with --robot: a URDF's base link (empty: its root)
  std::string tip;                      // with --robot: a URDF's tip link (empty: its only leaf)
  std::string task_space;               // with --robot: a URDF's task space (empty: twist)
  std::vector<double> q;                // configuration [rad]; empty: the robot's zero
  std::vector<double> command;          // optional user command to filter [m/s, rad/s]
  std::string mode = "tr-tr";           // filter mode for `command`
};

// Builds the inspect report. Throws InputError on bad options.
nlohmann::json inspect(const InspectOptions& options);

}  // namespace glissade
