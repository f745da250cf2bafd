#include "cli/frame_recorder.h"

#include <algorithm>
#include <chrono>

#include "glissade/io/input_error.h"
#include "render/png_writer.h"

namespace glissade {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

HeadlessGl headlessGlOption(const std::string& text) {
  HeadlessGl gl;
  if (!parseHeadlessGl(text, &gl)) {
    throw InputError("--gl: " + text + ": expected auto (EGL, else OSMesa), egl or osmesa");
  }
  return gl;
}

nlohmann::json headlessGlJson(const HeadlessContext& context) {
  nlohmann::json out = {{"backend", context.backendName()}, {"renderer", context.renderer()}};
  if (!context.fallbackReason().empty()) out["egl_unavailable"] = context.fallbackReason();
  return out;
}

FrameRecorder::FrameRecorder(const Scene& scene, int width, int height, bool panel,
                             HeadlessGl gl)
    : width_(width),
      height_(height),
      with_panel_(panel),
      context_(createHeadlessContext(width, height, gl)),
      renderer_(std::make_unique<SceneRenderer>(scene)),
      camera_(defaultCamera(scene)),
      history_(scene.robot.dof()) {
  if (panel) {
    // small frames get a narrower panel with smaller text
    state_.width = std::clamp(0.32f * static_cast<float>(width), 230.0f, 380.0f);
    panel_ = std::make_unique<HeadlessPanel>(width, height, state_.width / 380.0f);
  }
  info_.scene_name = scene.name;
  info_.robot_name = scene.robot.name;
  info_.control_rate = scene.control_rate;
  info_.achieved_rate = scene.control_rate;  // headless: every tick runs, in simulated time
  info_.device = "headless";
}

FrameRecorder::~FrameRecorder() {
  // GL objects go while the context is current
  panel_.reset();
  renderer_.reset();
}

void FrameRecorder::observe(Simulation& sim) {
  if (!panel_ || sim.time() < last_observed_ + 0.02 - 1e-9) return;
  last_observed_ = sim.time();
  takePanelSnapshot(sim, &panel_snapshot_);
  history_.add(panel_snapshot_);
}

void FrameRecorder::draw(Simulation& sim) {
  takeSnapshot(sim, &view_);
  context_->beginFrame();
  const int view_x = with_panel_ ? static_cast<int>(state_.width) : 0;
  renderer_->draw(view_, camera_, width_, height_, view_x, state_.settings.view);
  if (panel_) {
    takePanelSnapshot(sim, &panel_snapshot_);
    history_.add(panel_snapshot_);
    state_.settings.mode = sim.controller().mode();
    panel_->draw(sim.scene().robot, panel_snapshot_, history_, info_, &state_);
  }
  context_->readPixels(&rgba_);
}

FrameTiming FrameRecorder::write(Simulation& sim, const std::string& path) {
  FrameTiming timing;
  const Clock::time_point t0 = Clock::now();
  draw(sim);
  timing.draw_ms = msSince(t0);
  const Clock::time_point t1 = Clock::now();
  writePng(path, width_, height_, rgba_);
  timing.encode_ms = msSince(t1);
  return timing;
}

}  // namespace glissade
