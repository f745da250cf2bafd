// `glissade run`: a scene headless, driven by a CSV of commands or the synthetic operator.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace glissade {

// Arguments of `glissade run`.
struct RunOptions {
  std::string scene;            // scene name or file
  std::string mode = "tr-tr";   // filter mode
  std::string input = "operator";  // FILE.csv or "operator"
  double duration = 0.0;        // [s]; 0: until the task is done or the operator gives up
  unsigned seed = 1;
  std::string out;              // output directory
  bool compare = false;         // every mode on the same scene and seed
  bool kinematic = false;       // integrate joint velocities exactly instead of dynamics
  bool one_axis = false;        // the pursuit operator drives one axis at a time
  std::string operator_kind = "pursuit";  // with input "operator": "pursuit" or "human"
  std::vector<std::string> human;         // NAME=VALUE settings of the human model
  int render_every = 0;         // > 0: a PNG (view and panel) every N ticks in OUT/frames/
  int render_width = 640;       // [px]
  int render_height = 480;      // [px]
  std::string gl = "auto";      // headless OpenGL: auto, egl or osmesa
};

// Runs one mode; writes OUT/trace.csv and OUT/summary.json (and OUT/frames/TICK.png with
// render_every); returns the summary.
nlohmann::json runScene(const RunOptions& options);

// Runs every mode into OUT/<mode>/, writes OUT/compare.json, returns the printed table.
std::string compareModes(const RunOptions& options);

}  // namespace glissade
