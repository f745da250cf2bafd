#include "gui/panel.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <iterator>

#include <imgui.h>
#include <imgui_impl_opengl3.h>

namespace glissade {
namespace {

ImVec4 statusColour(FilterStatus status) {
  switch (status) {
    case FilterStatus::kFree: return {0.35f, 0.8f, 0.4f, 1.0f};
    case FilterStatus::kSliding: return {0.35f, 0.6f, 1.0f, 1.0f};
    case FilterStatus::kBlocked: return {1.0f, 0.7f, 0.2f, 1.0f};
    case FilterStatus::kStuck: return {1.0f, 0.4f, 0.2f, 1.0f};
    default: return {1.0f, 0.25f, 0.25f, 1.0f};
  }
}

// A bar of how far a value sits within [lo, hi], red as it nears either end.
void limitGauge(const char* label, double value, double lo, double hi, double to_limit,
                double warn, const char* unit, double unit_scale) {
  const float fraction = static_cast<float>(std::clamp((value - lo) / (hi - lo), 0.0, 1.0));
  const float danger = static_cast<float>(std::clamp(1.0 - to_limit / (4.0 * warn), 0.0, 1.0));
  ImGui::PushStyleColor(ImGuiCol_PlotHistogram,
                        ImVec4(0.3f + 0.7f * danger, 0.7f - 0.45f * danger, 0.35f, 1.0f));
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "%s %+.1f%s  (%.1f%s to limit)", label,
                value * unit_scale, unit, to_limit * unit_scale, unit);
  ImGui::ProgressBar(fraction, ImVec2(-1.0f, 0.0f), overlay);
  ImGui::PopStyleColor();
}

}  // namespace

FilterMode nextFilterMode(FilterMode mode) {
  constexpr int n = static_cast<int>(std::size(kPanelModes));
  for (int i = 0; i < n; ++i) {
    if (kPanelModes[i] == mode) return kPanelModes[(i + 1) % n];
  }
  return kPanelModes[0];
}

const char* modeLabel(FilterMode mode) {
  switch (mode) {
    case FilterMode::kTrTr: return "TR-TR (sliding)";
    case FilterMode::kTtRr: return "T-T/R-R (sliding)";
    case FilterMode::kQp: return "QP (sliding)";
    case FilterMode::kVsd: return "spring-damper";
    case FilterMode::kStop: return "stop";
    case FilterMode::kOff: return "off";
  }
  return "?";
}

void drawPanel(const RobotModel& robot, const PanelSnapshot& snapshot, const PanelHistory& history,
               const PanelInfo& info, PanelState* state) {
  PanelSettings& s = state->settings;
  PanelRequests& r = state->requests;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(state->width, io.DisplaySize.y), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.88f);
  ImGui::Begin("glissade", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);

  // where we are and how well the loop keeps time
  ImGui::Text("%s on %s", info.scene_name.c_str(), info.robot_name.c_str());
  ImGui::Text("t = %.2f s   control %.0f / %.0f Hz   overruns %ld", snapshot.t, info.achieved_rate,
              info.control_rate, info.overruns);
  ImGui::Text("frame %.1f ms   %s", info.frame_ms, info.paused ? "PAUSED" : "running");
  ImGui::TextColored(statusColour(snapshot.status), "filter: %s   %d active / %d limitations",
                     toString(snapshot.status), static_cast<int>(snapshot.active.size()),
                     snapshot.limitations);
  if (!info.banner.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.2f, 1.0f), "%s", info.banner.c_str());
  ImGui::Text("input: %s   space: %s   speed x%.2f", info.device.c_str(), toString(info.space),
              info.speed_scale);
  if (info.invalid_axis_values > 0) {
    ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.2f, 1.0f), "invalid axis values clamped: %ld",
                       info.invalid_axis_values);
  }

  // task
  if (ImGui::CollapsingHeader("Task", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Text("targets %d / %d   %s", snapshot.targets_reached, snapshot.targets_total,
                snapshot.completed ? "done" : "");
    if (snapshot.completed) {
      ImGui::Text("completed in %.2f s", snapshot.completion_time);
    } else {
      ImGui::Text("task timer %.2f s", snapshot.t);
    }
    ImGui::Text("contacts %d (unprotected %d)   max penetration %.1f mm", snapshot.contacts,
                snapshot.contacts_unprotected, 1000.0 * snapshot.max_penetration);
    if (ImGui::Button(info.paused ? "Resume" : "Pause")) r.toggle_pause = true;
    ImGui::SameLine();
    if (ImGui::Button("Step")) r.single_step = true;
    ImGui::SameLine();
    if (ImGui::Button("Reset")) r.reset = true;
  }

  // the filter
  if (ImGui::CollapsingHeader("Mode", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (int i = 0; i < 6; ++i) {
      if (i % 2 == 1) ImGui::SameLine(state->width * 0.5f);
      if (ImGui::RadioButton(modeLabel(kPanelModes[i]), s.mode == kPanelModes[i])) s.mode = kPanelModes[i];
    }
  }
  if (ImGui::CollapsingHeader("Parameters")) {
    ImGui::Checkbox("automatic activation distance", &s.automatic_activation);
    if (!s.automatic_activation) {
      ImGui::SliderFloat("activation [m]", &s.activation_distance, 0.005f, 0.2f, "%.3f");
      ImGui::SliderFloat("activation [rad]", &s.activation_angle, 0.005f, 0.5f, "%.3f");
    }
    ImGui::SliderFloat("max speed [m/s]", &s.max_linear_speed, 0.01f, 0.5f, "%.3f");
    ImGui::SliderFloat("max speed [rad/s]", &s.max_angular_speed, 0.05f, 2.0f, "%.2f");
    ImGui::SliderFloat("dead zone", &s.dead_zone, 0.0f, 0.5f, "%.2f");
    ImGui::SliderFloat("expo", &s.expo, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("VSD mass [kg]", &s.vsd_mass, 0.1f, 20.0f, "%.1f");
    ImGui::SliderFloat("VSD stiffness [N/m]", &s.vsd_stiffness, 10.0f, 4000.0f, "%.0f");
    ImGui::SliderFloat("VSD damping [N s/m]", &s.vsd_damping, 1.0f, 400.0f, "%.0f");
  }

  // plots
  if (ImGui::CollapsingHeader("Plots", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::PushItemWidth(-1.0f);  // plots span the panel
    const std::vector<float>& clearance = history.clearance();
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "min clearance %.1f mm",
                  clearance.empty() ? 0.0 : 1000.0 * clearance.back());
    ImGui::PlotLines("##clearance", clearance.data(), static_cast<int>(clearance.size()), 0,
                     overlay, 0.0f, 0.25f, ImVec2(0.0f, 50.0f));
    for (int i = 0; i < history.dof(); ++i) {
      const std::vector<float>& series = history.joint(i);
      const bool slides = i < robot.dof() && robot.joints[i].type == JointType::kPrismatic;
      std::snprintf(overlay, sizeof overlay, slides ? "q%d %.3f m" : "q%d %.2f rad", i + 1,
                    series.empty() ? 0.0 : static_cast<double>(series.back()));
      char id[16];
      std::snprintf(id, sizeof id, "##q%d", i);
      // autoscaled: the motion shows, whatever the joint's range
      ImGui::PlotLines(id, series.data(), static_cast<int>(series.size()), 0, overlay, FLT_MAX,
                       FLT_MAX, ImVec2(0.0f, 28.0f));
    }
    ImGui::PopItemWidth();
  }

  // the invisible limits made visible
  if (ImGui::CollapsingHeader("Limits", ImGuiTreeNodeFlags_DefaultOpen)) {
    const double warn = s.activation_angle;
    for (int i = 0; i < robot.dof() && i < snapshot.q.size(); ++i) {
      const JointModel& j = robot.joints[i];
      char label[32];
      std::snprintf(label, sizeof label, "q%d", i + 1);
      if (j.continuous) {
        limitGauge(label, std::remainder(snapshot.q[i], 2 * M_PI), -M_PI, M_PI, M_PI, warn, " deg",
                   180.0 / M_PI);
      } else {
        // a slide's limits are in metres, shown in millimetres, warned at the obstacles' distance
        const bool slides = j.type == JointType::kPrismatic;
        const double to_limit = std::min(snapshot.q[i] - j.q_min, j.q_max - snapshot.q[i]);
        limitGauge(label, snapshot.q[i], j.q_min, j.q_max, to_limit,
                   slides ? s.activation_distance : warn, slides ? " mm" : " deg",
                   slides ? 1000.0 : 180.0 / M_PI);
      }
    }
    for (std::size_t k = 0; k < robot.singularities.size() && k < snapshot.singularity_distance.size(); ++k) {
      const SingularityModel& sing = robot.singularities[k];
      const bool angular = sing.kind == SingularityModel::Kind::kJointValue;
      const double d = snapshot.singularity_distance[k];
      const double full = angular ? 0.5 : 0.2;
      const float danger = static_cast<float>(std::clamp(1.0 - d / (4.0 * warn), 0.0, 1.0));
      ImGui::PushStyleColor(ImGuiCol_PlotHistogram,
                            ImVec4(0.3f + 0.7f * danger, 0.7f - 0.45f * danger, 0.35f, 1.0f));
      char overlay[96];
      std::snprintf(overlay, sizeof overlay, "%s: %.1f %s", sing.name.c_str(),
                    angular ? d * 180.0 / M_PI : d * 1000.0, angular ? "deg" : "mm");
      ImGui::ProgressBar(static_cast<float>(std::clamp(d / full, 0.0, 1.0)), ImVec2(-1.0f, 0.0f),
                         overlay);
      ImGui::PopStyleColor();
    }
    ImGui::Text("Jacobian condition number %.1f", snapshot.condition_number);
  }

  if (ImGui::CollapsingHeader("Active limitations")) {
    for (const ActiveLimitationItem& a : snapshot.active) {
      if (a.source == LimitationSource::kObstacle) {
        ImGui::Text("%s point %d / obstacle %d: %.1f mm", toString(a.source), a.index, a.other,
                    1000.0 * a.distance);
      } else {
        ImGui::Text("%s %d: %.3f", toString(a.source), a.index, a.distance);
      }
    }
    if (snapshot.invalid_commands > 0 || snapshot.invalid_states > 0) {
      ImGui::Text("invalid commands %ld, invalid states %ld", snapshot.invalid_commands,
                  snapshot.invalid_states);
    }
  }

  // view and scene
  if (ImGui::CollapsingHeader("View")) {
    ImGui::Checkbox("shadows", &s.view.shadows);
    ImGui::Checkbox("distance lines", &s.view.distance_lines);
    ImGui::Checkbox("limitation normals", &s.view.limitation_normals);
    ImGui::Checkbox("command arrows", &s.view.command_arrows);
    ImGui::Checkbox("zones", &s.view.zones);
    ImGui::Checkbox("raw scan (scanned scenes)", &s.view.scan_mesh);
    ImGui::Checkbox("follow the tool", &s.follow_tool);
    if (ImGui::Button("Reset camera")) r.reset_camera = true;
  }
  if (ImGui::CollapsingHeader("Scene") && !info.scenes.empty()) {
    const int current = std::clamp(info.current_scene, 0, static_cast<int>(info.scenes.size()) - 1);
    const std::string robot =
        current < static_cast<int>(info.scene_robots.size()) ? info.scene_robots[current] : "";
    // a robot: its first scene
    if (ImGui::BeginCombo("robot", robot.c_str())) {
      for (int i = 0; i < static_cast<int>(info.scene_robots.size()); ++i) {
        const std::string& name = info.scene_robots[i];
        if (std::find(info.scene_robots.begin(), info.scene_robots.begin() + i, name) !=
            info.scene_robots.begin() + i) {
          continue;  // listed already
        }
        if (ImGui::Selectable(name.c_str(), name == robot) && name != robot) r.scene = i;
      }
      ImGui::EndCombo();
    }
    if (ImGui::BeginCombo("scene", info.scenes[current].c_str())) {
      for (int i = 0; i < static_cast<int>(info.scenes.size()); ++i) {
        char label[160];
        std::snprintf(label, sizeof label, "%s (%s)", info.scenes[i].c_str(),
                      i < static_cast<int>(info.scene_robots.size()) ? info.scene_robots[i].c_str() : "");
        if (ImGui::Selectable(label, i == current) && i != current) r.scene = i;
      }
      ImGui::EndCombo();
    }
  }
  ImGui::End();
}

struct HeadlessPanel::Context {
  ImGuiContext* imgui = nullptr;
};

HeadlessPanel::HeadlessPanel(int width, int height, float font_scale)
    : context_(std::make_unique<Context>()), width_(width), height_(height) {
  IMGUI_CHECKVERSION();
  context_->imgui = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_->imgui);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 60.0f;
  io.FontGlobalScale = font_scale;
  ImGui::StyleColorsDark();
  ImGui::GetStyle().ScaleAllSizes(font_scale);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

HeadlessPanel::~HeadlessPanel() {
  ImGui::SetCurrentContext(context_->imgui);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_->imgui);
}

void HeadlessPanel::draw(const RobotModel& robot, const PanelSnapshot& snapshot,
                         const PanelHistory& history, const PanelInfo& info, PanelState* state) {
  ImGui::SetCurrentContext(context_->imgui);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
  io.DeltaTime = 1.0f / 60.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  drawPanel(robot, snapshot, history, info, state);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace glissade
