// Frames of a simulation drawn headless (view and panel) and written as PNG files: used by
// `glissade render`, `glissade run --render-every` and `glissade bench --render`.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glissade/sim/simulation.h"
#include "gui/panel.h"
#include "render/headless_context.h"
#include "render/scene_renderer.h"

namespace glissade {

// The value of a command's --gl option ("auto", "egl", "osmesa"); throws InputError otherwise.
HeadlessGl headlessGlOption(const std::string& text);

// Which context drew, as a summary records it: {"backend": "egl-surfaceless", "renderer": ...}.
nlohmann::json headlessGlJson(const HeadlessContext& context);

// Time one frame took, by stage [ms].
struct FrameTiming {
  double draw_ms = 0.0;    // view and panel, until the pixels are read back
  double encode_ms = 0.0;  // PNG compression and write
};

// Owns a headless context and the scene's renderer. Not thread-safe.
class FrameRecorder {
 public:
  // Throws std::runtime_error if no headless context can be created.
  FrameRecorder(const Scene& scene, int width, int height, bool panel,
                HeadlessGl gl = HeadlessGl::kAuto);
  ~FrameRecorder();

  // Records the simulation's state in the panel's plots (call every tick; samples at 50 Hz).
  void observe(Simulation& sim);
  // Draws the simulation's current state into pixels().
  void draw(Simulation& sim);
  // Draws and writes `path`; returns how long each stage took.
  FrameTiming write(Simulation& sim, const std::string& path);

  // The last frame, RGBA8, top row first.
  const std::vector<std::uint8_t>& pixels() const { return rgba_; }
  const OrbitCamera& camera() const { return camera_; }
  // What the view shows (the panel's view settings), to change before drawing.
  RenderOptions& view() { return state_.settings.view; }
  int width() const { return width_; }
  int height() const { return height_; }
  // The context that draws (which API, which renderer).
  const HeadlessContext& context() const { return *context_; }

 private:
  int width_, height_;
  bool with_panel_;
  std::unique_ptr<HeadlessContext> context_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<HeadlessPanel> panel_;
  OrbitCamera camera_;
  PanelState state_;
  PanelInfo info_;
  PanelHistory history_;
  ViewSnapshot view_;
  PanelSnapshot panel_snapshot_;
  std::vector<std::uint8_t> rgba_;
  double last_observed_ = -1e18;  // [s]
};

}  // namespace glissade
