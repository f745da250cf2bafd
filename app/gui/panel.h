// The control panel (Dear ImGui): mode, parameters, gauges of the invisible limits (thesis
// future work 2), live plots, task and scene controls. The app owns one PanelState; drawPanel
// reads the snapshot and writes the user's changes and requests into it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gui/panel_history.h"
#include "gui/panel_snapshot.h"
#include "input/gamepad_mapping.h"
#include "render/scene_renderer.h"

namespace glissade {

// What the user tunes from the panel; the session applies any change at the next tick.
struct PanelSettings {
  FilterMode mode = FilterMode::kTrTr;
  bool automatic_activation = false;
  float activation_distance = 0.05f;  // obstacles, fixed activation [m]
  float activation_angle = 0.05f;     // joint limits and singularity bands [rad]
  float max_linear_speed = 0.15f;     // the pad at full deflection [m/s]
  float max_angular_speed = 0.6f;     // [rad/s]
  float dead_zone = 0.2f;             // radial, sticks [-]
  float expo = 0.3f;                  // [-]
  float vsd_mass = 2.0f;              // [kg]
  float vsd_stiffness = 400.0f;       // [N/m]
  float vsd_damping = 40.0f;          // [N s/m]
  RenderOptions view;
  bool follow_tool = false;           // the camera's target follows the tool

  bool operator==(const PanelSettings&) const = default;
};

// One-shot requests from the panel's buttons, cleared by the session once handled.
struct PanelRequests {
  bool reset = false;
  bool toggle_pause = false;
  bool single_step = false;
  bool reset_camera = false;
  int scene = -1;  // index into PanelInfo::scenes to load, -1: none
};

// Figures the session measures, for display.
struct PanelInfo {
  std::string scene_name, robot_name;
  std::vector<std::string> scenes;   // names under assets/scenes/
  std::vector<std::string> scene_robots;  // the robot of each
  int current_scene = -1;
  double control_rate = 500.0;       // the scene's [Hz]
  double achieved_rate = 0.0;        // measured over the last second [Hz]
  long overruns = 0;                 // ticks started more than one period late
  double frame_ms = 0.0;             // render time of the last frame [ms]
  bool paused = false;
  std::string device = "keyboard";   // what drives the arm
  bool pad_connected = false;
  std::string banner;                // a message that matters now (unplugged, ...)
  CommandSpace space = CommandSpace::kBoth;
  double speed_scale = 1.0;
  long invalid_axis_values = 0;
};

// The app's one struct of UI state.
struct PanelState {
  PanelSettings settings;
  PanelRequests requests;
  float width = 380.0f;  // [px]
};

// Draws the panel into the current ImGui frame (between ImGui::NewFrame and ImGui::Render).
void drawPanel(const RobotModel& robot, const PanelSnapshot& snapshot, const PanelHistory& history,
               const PanelInfo& info, PanelState* state);

// The name shown for a filter mode ("TR-TR", "T-T/R-R", ...).
const char* modeLabel(FilterMode mode);

// The modes in the order the panel lists them and the pad's mode button cycles through them.
inline constexpr FilterMode kPanelModes[] = {FilterMode::kTrTr, FilterMode::kTtRr,
                                             FilterMode::kQp,   FilterMode::kVsd,
                                             FilterMode::kStop, FilterMode::kOff};

// The mode after `mode` in that order (after the last, the first).
FilterMode nextFilterMode(FilterMode mode);

// ImGui drawing into a headless context (no window, no SDL): for `render` and
// `run --render-every`. Needs the headless GL context current for its whole life.
class HeadlessPanel {
 public:
  // A panel in a width x height frame [px], its text scaled by `font_scale` [-].
  HeadlessPanel(int width, int height, float font_scale = 1.0f);
  ~HeadlessPanel();
  HeadlessPanel(const HeadlessPanel&) = delete;
  HeadlessPanel& operator=(const HeadlessPanel&) = delete;

  // Draws one panel frame over what the framebuffer holds.
  void draw(const RobotModel& robot, const PanelSnapshot& snapshot, const PanelHistory& history,
            const PanelInfo& info, PanelState* state);

 private:
  struct Context;
  std::unique_ptr<Context> context_;
  int width_, height_;
};

}  // namespace glissade
