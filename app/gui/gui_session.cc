#include "gui/gui_session.h"

#include <SDL.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include "gui/imgui_sdl_backend.h"
#include <yaml-cpp/yaml.h>

#include "glissade/io/input_error.h"
#include "glissade/scene/robot_file.h"
#include "glissade/scene/scene_scans.h"
#include "gui/camera_input.h"
#include "gui/control_loop.h"
#include "gui/gamepad_devices.h"
#include "gui/gl_window.h"
#include "gui/keyboard_teleop.h"
#include "gui/pad_lock_step.h"
#include "gui/panel.h"
#include "input/pad_teleop.h"
#include "input/virtual_gamepad_script.h"
#include "output/run_summary.h"
#include "render/offscreen_framebuffer.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"

namespace glissade {
namespace {

using Clock = std::chrono::steady_clock;

// The scenes under assets/scenes/, sorted by name, with their robots (fragments, which only
// scenes include, are left out; a broken file is listed with robot "?").
void listScenes(std::vector<std::string>* names, std::vector<std::string>* robots) {
  const std::filesystem::path dir = std::filesystem::path(assetDirectory()) / "scenes";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() != ".yaml") continue;
    try {
      if (YAML::LoadFile(entry.path().string())["fragment"]) continue;
    } catch (const std::exception&) {
    }
    names->push_back(entry.path().stem().string());
  }
  std::sort(names->begin(), names->end());
  for (const std::string& name : *names) {
    try {
      robots->push_back(loadSceneWithScans(resolveScenePath(name)).robot.name);
    } catch (const std::exception&) {
      robots->push_back("?");
    }
  }
}

// The panel's settings as the control loop and the pad teleop take them.
ControlSettings controlSettings(const PanelSettings& s, const ControlSettings& base) {
  ControlSettings c = base;
  c.mode = s.mode;
  c.limitations.activation = s.automatic_activation ? ActivationMode::kAutomatic
                                                    : ActivationMode::kFixed;
  c.limitations.activation_distance = s.activation_distance;
  c.limitations.activation_angle = s.activation_angle;
  c.vsd.mass = s.vsd_mass;
  c.vsd.stiffness = s.vsd_stiffness;
  c.vsd.damping = s.vsd_damping;
  return c;
}

GamepadMapping shapedMapping(GamepadMapping m, const PanelSettings& s) {
  m.dead_zone = s.dead_zone;
  m.expo = s.expo;
  m.max_linear_speed = s.max_linear_speed;
  m.max_angular_speed = s.max_angular_speed;
  return m;
}

// Renames a finished run's file out of the way of the next; never silently overwrites it.
void keepAside(const std::string& from, const std::string& to) {
  std::error_code ec;
  std::filesystem::rename(from, to, ec);
  if (ec && std::filesystem::exists(from)) {
    throw InputError(from, 0, "--out", from, "a file that can be renamed to " + to + " (" +
                                                 ec.message() + ")");
  }
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  return v[i];
}

// What the arguments name, read and validated before any window opens.
struct GuiInputs {
  Scene scene;
  FilterMode mode = FilterMode::kTrTr;
  std::optional<GuiReplay> replay;  // a recorded run to play back
  GamepadMapping mapping;
  std::optional<PadLockStep> lock_step;  // --virtual-gamepad's script, the loop in lock-step
};

GuiInputs loadGuiInputs(const GuiOptions& options, std::optional<GuiReplay> replay) {
  GuiInputs in;
  if (!parseFilterMode(options.mode.c_str(), &in.mode)) {
    throw InputError("--mode: " + options.mode + ": expected off, stop, vsd, tr-tr, tt-rr or qp");
  }
  if (replay) {
    // the run's own scene, mode and dynamics
    in.scene = replay->scene;
    in.mode = replay->options.mode;
    in.replay = std::move(replay);
  } else {
    in.scene = loadSceneWithScans(resolveScenePath(options.scene));
  }
  in.mapping = options.mapping.empty()
                   ? loadGamepadMapping(assetDirectory() + "/input/default.yaml")
                   : loadGamepadMapping(options.mapping);
  if (!options.virtual_gamepad.empty()) {
    if (options.synthetic_operator) {
      throw InputError("--operator: expected either --operator or --virtual-gamepad, not both");
    }
    // the app ends with the loop: no row is applied after it
    in.lock_step.emplace(VirtualGamepadScript::load(options.virtual_gamepad),
                         PadLockStep::WhenFinished::kSkipRow);
  }
  if (!options.controller_db.empty() && !isFile(options.controller_db)) {
    throw InputError(options.controller_db, 0, "--controller-db", options.controller_db,
                     "an SDL game controller database file (gamecontrollerdb.txt)");
  }
  if (!options.out.empty()) makeDirectory(options.out);
  return in;
}

// Everything one GUI run holds: the window and its layers, the loop, input and view state.
class GuiSession {
 public:
  GuiSession(const GuiOptions& options, GuiInputs inputs);
  int run();

 private:
  void startScene(const Scene& scene, FilterMode mode);
  void handleEvents();
  void updateInput();
  void applyPanel();
  void advanceHorizon();
  void drawFrame();
  void writeOutputs();
  // Stops the loop and returns its failure (a trace that could not be written), for the caller
  // to rethrow once the summary, which does not come from the trace, is written.
  std::exception_ptr stopLoop();

  GuiOptions options_;
  SdlLibrary sdl_;
  std::unique_ptr<GlWindow> window_;
  ImGuiLayer imgui_;
  GamepadDevices devices_;
  std::optional<PadLockStep> lock_step_;  // --virtual-gamepad: the loop in lock-step with it
  std::optional<GuiReplay> replay_;
  GamepadMapping mapping_;
  std::unique_ptr<PadTeleop> teleop_;
  std::unique_ptr<ControlLoop> loop_;
  std::unique_ptr<SceneRenderer> renderer_;
  OrbitCamera camera_;
  PanelState panel_;
  PanelSettings applied_panel_;
  PanelInfo info_;
  ViewSnapshot view_;
  PanelSnapshot panel_snapshot_;
  PanelHistory history_{1};
  ControlStats stats_;
  bool quit_ = false;
  bool paused_ = false;
  bool pad_was_connected_ = false;
  long mode_switches_ = 0;
  std::vector<double> frame_ms_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point first_frame_, last_frame_;  // starts of the first and last frames
  Clock::time_point next_frame_ = Clock::now();  // the 60 fps cap's schedule
};

GuiSession::GuiSession(const GuiOptions& options, GuiInputs inputs)
    : options_(options),
      window_(openWindow(options.width, options.height, options.vsync, options.msaa)),
      imgui_(*window_),
      lock_step_(std::move(inputs.lock_step)),
      replay_(std::move(inputs.replay)),
      mapping_(inputs.mapping) {
  if (!options.controller_db.empty() &&
      SDL_GameControllerAddMappingsFromFile(options.controller_db.c_str()) < 0) {
    throw InputError(options.controller_db, 0, "--controller-db", options.controller_db,
                     std::string("an SDL game controller database (") + SDL_GetError() + ")");
  }
  listScenes(&info_.scenes, &info_.scene_robots);
  startScene(inputs.scene, inputs.mode);
  devices_.openPresent();
}

void GuiSession::startScene(const Scene& scene, FilterMode mode) {
  renderer_.reset();  // it refers to the loop's scene
  // the outputs of a scene left behind are kept under its name
  if (loop_ && !options_.out.empty()) {
    const std::exception_ptr failure = stopLoop();
    const std::string old = loop_->scene().name;
    writeJson(options_.out + "/summary." + old + ".json", loop_->summary());
    if (failure) std::rethrow_exception(failure);
    loop_.reset();
    keepAside(options_.out + "/trace.csv", options_.out + "/trace." + old + ".csv");
  }
  loop_.reset();
  SimulationOptions sim_options;
  if (replay_) sim_options = replay_->options;  // the recorded run's, exactly
  sim_options.mode = mode;
  if (!replay_) sim_options.dynamics = options_.kinematic ? Dynamics::kKinematic : Dynamics::kMultiBody;
  const std::string trace = options_.out.empty() ? "" : options_.out + "/trace.csv";
  // a scripted pad runs in lock-step with the loop: each row takes effect at its own tick
  loop_ = std::make_unique<ControlLoop>(scene, sim_options, trace, options_.exit_after,
                                        lock_step_.has_value());
  if (lock_step_) lock_step_->restart();
  if (options_.synthetic_operator) loop_->driveWithOperator(options_.seed);
  if (replay_) loop_->driveWithCommands(replay_->commands);
  renderer_ = std::make_unique<SceneRenderer>(loop_->scene());
  camera_ = defaultCamera(loop_->scene());
  history_ = PanelHistory(scene.robot.dof());

  // the panel starts from what the loop runs
  const ControlSettings c = loop_->settings();
  panel_.settings.mode = c.mode;
  panel_.settings.automatic_activation = c.limitations.activation == ActivationMode::kAutomatic;
  panel_.settings.activation_distance = static_cast<float>(c.limitations.activation_distance);
  panel_.settings.activation_angle = static_cast<float>(c.limitations.activation_angle);
  panel_.settings.vsd_mass = static_cast<float>(c.vsd.mass);
  panel_.settings.vsd_stiffness = static_cast<float>(c.vsd.stiffness);
  panel_.settings.vsd_damping = static_cast<float>(c.vsd.damping);
  panel_.settings.dead_zone = static_cast<float>(mapping_.dead_zone);
  panel_.settings.expo = static_cast<float>(mapping_.expo);
  panel_.settings.max_linear_speed = static_cast<float>(mapping_.max_linear_speed);
  panel_.settings.max_angular_speed = static_cast<float>(mapping_.max_angular_speed);
  applied_panel_ = panel_.settings;
  teleop_ = std::make_unique<PadTeleop>(mapping_);
  info_.scene_name = scene.name;
  info_.robot_name = scene.robot.name;
  info_.control_rate = scene.control_rate;
  info_.current_scene = static_cast<int>(
      std::find(info_.scenes.begin(), info_.scenes.end(), scene.name) - info_.scenes.begin());
  paused_ = false;
  loop_->start();
}

void GuiSession::handleEvents() {
  // the virtual pad first, once the loop stands at its horizon: its new values arrive through
  // this frame's event pump and drive the ticks from there on
  if (lock_step_ && lock_step_->reachHorizon(loop_.get(), &view_, &stats_)) {
    lock_step_->applyRow(&devices_);
  }

  const ImGuiIO& io = ImGui::GetIO();
  SDL_Event event;
  while (SDL_PollEvent(&event)) {
    ImGui_ImplSDL2_ProcessEvent(&event);
    devices_.handleEvent(event);
    switch (event.type) {
      case SDL_QUIT:
        quit_ = true;
        break;
      case SDL_MOUSEMOTION:
      case SDL_MOUSEWHEEL:
        if (!io.WantCaptureMouse) applyCameraInput(event, io.DisplaySize.y, &camera_);
        break;
      case SDL_KEYDOWN:
        if (io.WantCaptureKeyboard) break;
        if (event.key.keysym.scancode == SDL_SCANCODE_ESCAPE) quit_ = true;
        if (event.key.keysym.scancode == SDL_SCANCODE_C) camera_ = defaultCamera(loop_->scene());
        if (event.key.keysym.scancode == SDL_SCANCODE_F) {
          panel_.settings.follow_tool = !panel_.settings.follow_tool;
        }
        if (event.key.keysym.scancode == SDL_SCANCODE_N && paused_) loop_->singleStep();
        break;
      default:
        break;
    }
  }
}

void GuiSession::updateInput() {
  // the pad if there is one, else the keyboard (unless the panel has the keyboard)
  const bool pad = devices_.padConnected();
  GamepadState state;
  if (pad) {
    state = devices_.padState();
  } else if (!ImGui::GetIO().WantCaptureKeyboard && !lock_step_) {
    state = keyboardPadState(SDL_GetKeyboardState(nullptr));
  }
  const SixAxisState six = devices_.sixAxisState();
  // the keyboard stood in while the pad was away: let the teleop see the pad arrive, so that a
  // button held while plugging it in does not fire
  const PadCommand& command = updateWithReplug(teleop_.get(), state, six, pad && !pad_was_connected_);
  loop_->setCommand(command.V_W_user);  // zero when halted: the next tick holds still

  // the buttons' actions
  if (command.next_mode_pressed) {
    panel_.settings.mode = nextFilterMode(panel_.settings.mode);
    ++mode_switches_;
  }
  if (command.reset_pressed) panel_.requests.reset = true;
  if (command.pause_pressed) panel_.requests.toggle_pause = true;

  // what the panel says about the input
  info_.pad_connected = pad;
  info_.device = options_.synthetic_operator ? "synthetic operator"
                 : pad                         ? devices_.padName()
                 : six.connected               ? "6-axis joystick"
                                               : "keyboard";
  if (pad_was_connected_ && !pad) {
    info_.banner = "Gamepad unplugged: the arm is halted. Plug it back in to resume.";
  } else if (pad) {
    info_.banner.clear();
  }
  pad_was_connected_ = pad;
  info_.space = command.space;
  info_.speed_scale = command.speed_scale;
  info_.invalid_axis_values = command.invalid_values;
}

void GuiSession::advanceHorizon() {
  // lock-step: with the command and settings in place, the loop may run on to the script's
  // next row, or a frame's worth
  if (lock_step_) lock_step_->advanceHorizon(loop_.get());
}

void GuiSession::applyPanel() {
  PanelRequests& r = panel_.requests;
  if (r.scene >= 0 && r.scene < static_cast<int>(info_.scenes.size())) {
    // a scene that does not load is reported, and the current one stays
    try {
      const Scene next = glissade::loadSceneWithScans(resolveScenePath(info_.scenes[r.scene]));
      startScene(next, panel_.settings.mode);
    } catch (const InputError& e) {
      info_.banner = e.what();
    }
  }
  if (r.reset) {
    loop_->reset();
    if (lock_step_) lock_step_->restart();  // the script starts again with the attempt
    teleop_->reset();
    history_.clear();
  }
  if (r.toggle_pause) {
    paused_ = !paused_;
    loop_->setPaused(paused_);
  }
  if (r.single_step) {
    if (!paused_) {
      paused_ = true;
      loop_->setPaused(true);
    }
    loop_->singleStep();
  }
  if (r.reset_camera) camera_ = defaultCamera(loop_->scene());
  r = PanelRequests{};

  if (!(panel_.settings == applied_panel_)) {
    loop_->setSettings(controlSettings(panel_.settings, loop_->settings()));
    if (panel_.settings.dead_zone != applied_panel_.dead_zone ||
        panel_.settings.expo != applied_panel_.expo ||
        panel_.settings.max_linear_speed != applied_panel_.max_linear_speed ||
        panel_.settings.max_angular_speed != applied_panel_.max_angular_speed) {
      teleop_->setMapping(shapedMapping(mapping_, panel_.settings));
    }
    applied_panel_ = panel_.settings;
  }
}

void GuiSession::drawFrame() {
  const Clock::time_point frame_start = Clock::now();
  if (frame_ms_.empty()) first_frame_ = frame_start;
  last_frame_ = frame_start;
  loop_->read(&view_, &panel_snapshot_, &history_, &stats_);
  info_.achieved_rate = stats_.achieved_rate;
  info_.overruns = stats_.overruns;
  info_.paused = stats_.paused;
  if (panel_.settings.follow_tool) camera_.p_W_target = view_.X_W_E.translation();

  int width = 0, height = 0;
  SDL_GL_GetDrawableSize(window_->window, &width, &height);
  if (width < 16 || height < 16) {  // minimised: nothing to draw
    SDL_Delay(16);
    return;
  }
  int window_width = 0, window_height = 0;
  SDL_GetWindowSize(window_->window, &window_width, &window_height);
  const double pixel_ratio = window_width > 0 ? static_cast<double>(width) / window_width : 1.0;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  renderer_->draw(view_, camera_, width, height,
                  static_cast<int>(panel_.width * pixel_ratio), panel_.settings.view);

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  ImGui::NewFrame();
  drawPanel(loop_->scene().robot, panel_snapshot_, history_, info_, &panel_);
  ImGui::Render();
  glViewport(0, 0, width, height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

  // the last frame, on request, before it is shown
  if (!options_.screenshot.empty() && (quit_ || stats_.finished)) {
    glFinish();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    std::vector<std::uint8_t> rgba;
    readFramebuffer(width, height, &rgba);
    writePng(options_.screenshot, width, height, rgba);
  }
  SDL_GL_SwapWindow(window_->window);
  const double ms =
      std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count();
  frame_ms_.push_back(ms);
  info_.frame_ms = ms;
  // with vsync, never faster than 60 fps even where the display does not block (Xvfb): the
  // control thread keeps a core
  if (options_.vsync) {
    next_frame_ += std::chrono::microseconds(16667);
    const Clock::time_point now = Clock::now();
    if (next_frame_ < now) next_frame_ = now;  // behind: no burst of frames to catch up
    std::this_thread::sleep_until(next_frame_);
  }
}

std::exception_ptr GuiSession::stopLoop() {
  try {
    loop_->stop();
  } catch (const std::runtime_error&) {
    return std::current_exception();
  }
  return nullptr;
}

void GuiSession::writeOutputs() {
  if (options_.out.empty()) return;
  nlohmann::json summary = loop_->summary();
  summary["input"] = options_.synthetic_operator ? "operator"
                     : lock_step_ ? "virtual-gamepad " + options_.virtual_gamepad
                                  : (pad_was_connected_ ? "gamepad" : "keyboard");
  summary["dynamics"] = options_.kinematic ? "kinematic" : "multibody";
  summary["mode_switches"] = mode_switches_;
  summary["invalid_axis_values"] = info_.invalid_axis_values;
  const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
  nlohmann::json gui;
  gui["frames"] = frame_ms_.size();
  gui["wall_s"] = wall;
  const double drawing =
      std::chrono::duration<double>(last_frame_ - first_frame_).count();
  gui["fps"] = drawing > 0 && frame_ms_.size() > 1 ? (frame_ms_.size() - 1) / drawing : 0.0;
  gui["frame_ms_p50"] = percentile(frame_ms_, 0.5);
  gui["frame_ms_p95"] = percentile(frame_ms_, 0.95);
  gui["control_rate_hz"] = loop_->scene().control_rate;
  gui["control_rate_achieved_hz"] = stats_.achieved_rate;
  gui["overruns"] = stats_.overruns;
  gui["max_tick_lateness_ms"] = stats_.max_lateness_ms;
  summary["gui"] = gui;
  writeJson(options_.out + "/summary.json", summary);
}

int GuiSession::run() {
  while (!quit_) {
    handleEvents();
    updateInput();
    applyPanel();
    advanceHorizon();
    drawFrame();
    if (stats_.finished) break;
  }
  const std::exception_ptr failure = stopLoop();
  writeOutputs();
  if (failure) std::rethrow_exception(failure);
  return 0;
}

}  // namespace

int runGui(const GuiOptions& options, std::optional<GuiReplay> replay) {
  if (options.exit_after < 0 || !std::isfinite(options.exit_after)) {
    throw InputError("--exit-after: " + std::to_string(options.exit_after) +
                     ": expected a time >= 0 s");
  }
  if (options.width < 320 || options.height < 240 || options.width > 8192 ||
      options.height > 8192) {
    throw InputError("--width/--height: " + std::to_string(options.width) + "x" +
                     std::to_string(options.height) + ": expected 320x240 to 8192x8192 px");
  }
  GuiInputs inputs = loadGuiInputs(options, std::move(replay));
  GuiSession session(options, std::move(inputs));
  return session.run();
}

}  // namespace glissade
