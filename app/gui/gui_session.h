// `glissade gui`: the desktop app. An SDL2 window with an OpenGL 3.3 core context, the 3-D view
// and the Dear ImGui panel at the display rate, the control loop at the scene's rate on its
// own thread, and the gamepad (hot-plug), a 6-axis joystick or the keyboard as input.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "glissade/sim/simulation.h"

namespace glissade {

// Arguments of `glissade gui`.
struct GuiOptions {
  std::string scene = "ch3-zones";  // scene name or file
  std::string mode = "tr-tr";       // initial filter mode
  std::string mapping;              // pad mapping file (default: assets/input/default.yaml)
  std::string controller_db;        // an SDL game controller database (gamecontrollerdb.txt)
  std::string virtual_gamepad;      // CSV feeding a virtual controller (tests, CI)
  bool synthetic_operator = false;  // the synthetic operator drives (a demo; a benchmark)
  unsigned seed = 1;                // its seed
  double exit_after = 0.0;          // quit after this much simulated time [s]; 0: never
  std::string screenshot;           // PNG of the last frame, written on exit
  std::string out;                  // directory for summary.json and trace.csv
  int width = 1280;                 // window size [px]
  int height = 720;
  bool kinematic = false;           // exact integration instead of dynamics
  bool vsync = true;                // sync to the display (and cap at 60 fps); false: uncapped
  int msaa = -1;                    // multisamples of the window; -1: 4, or none on a
                                    // software rasteriser (llvmpipe) where they cost 2.5x
};

// A recorded run to play back (glissade replay --gui): its scene, its simulation options
// exactly, and the user's command at each tick.
struct GuiReplay {
  Scene scene;
  SimulationOptions options;
  std::vector<VectorT> commands;
};

// Runs the app until the window closes or `exit_after` passes; with `replay`, its scene,
// options and commands replace the scene, mode and dynamics of `options`. Throws InputError for
// bad arguments and std::runtime_error when SDL or OpenGL cannot start; returns the exit code.
int runGui(const GuiOptions& options, std::optional<GuiReplay> replay = std::nullopt);

}  // namespace glissade
