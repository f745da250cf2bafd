// `glissade render`: one frame of a scene drawn headless (OSMesa) into a PNG.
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
};

// Renders the frame and writes it; throws InputError on bad arguments.
void renderFrame(const RenderCommandOptions& options);

}  // namespace glissade
