// `glissade render`: one frame of a scene drawn headless (EGL, or OSMesa) into a PNG.
#pragma once

#include <string>
#include <vector>

namespace glissade {

// Arguments of `glissade render`.
struct RenderCommandOptions {
  std::string scene = "ch3-zones";  // scene name or file
  std::vector<double> q;            // joint positions [rad]; empty: the scene's start
  std::string out;                  // PNG path
  int width = 640;                  // [px]
  int height = 480;                 // [px]
  bool panel = true;                // draw the control panel beside the view
  bool show_scan = false;           // draw the raw scan of a scanned scene under its hulls
  std::string gl = "auto";          // headless OpenGL: auto, egl or osmesa
};

// Renders the frame and writes it; returns the line that says what was written and which
// OpenGL drew it. Throws InputError on bad arguments.
std::string renderFrame(const RenderCommandOptions& options);

}  // namespace glissade
