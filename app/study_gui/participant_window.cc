#include "study_gui/participant_window.h"

#include <algorithm>

#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include "gui/imgui_sdl_backend.h"

#include "study_gui/back_buffer_png.h"

namespace glissade {

ParticipantInput drawParticipantWindow(const GlWindow& window, const ImGuiLayer& ui,
                                       const ParticipantFrame& frame, std::vector<int>* answers) {
  ParticipantInput input;
  window.makeCurrent();
  ui.makeCurrent();
  int width = 0, height = 0;
  SDL_GL_GetDrawableSize(window.window, &width, &height);
  if (width < 16 || height < 16) return input;
  input.drawn = true;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const study::ParticipantScreen& screen = *frame.screen;
  if (screen.scene && frame.renderer != nullptr) {
    // what the participant sees of the arm: no algorithm's cues (limitation normals,
    // command arrows, distance lines)
    RenderOptions view;
    view.distance_lines = false;
    view.limitation_normals = false;
    view.command_arrows = false;
    frame.renderer->draw(*frame.view, *frame.camera, width, height, 0, view);
  } else {
    glViewport(0, 0, width, height);
    glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  ImGui::NewFrame();
  const ImGuiIO& io = ImGui::GetIO();
  const ImGuiWindowFlags bare = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize;
  // the heading, the status, the text and the prompt
  const bool full = !screen.scene;  // a screen of text: centred, larger
  ImGui::SetNextWindowPos(full ? ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.3f)
                               : ImVec2(io.DisplaySize.x * 0.5f, 12.0f),
                          ImGuiCond_Always, ImVec2(0.5f, full ? 0.5f : 0.0f));
  ImGui::SetNextWindowBgAlpha(0.75f);
  ImGui::Begin("##participant", nullptr, bare);
  ImGui::SetWindowFontScale(2.0f);
  ImGui::TextUnformatted(screen.heading.c_str());
  ImGui::SetWindowFontScale(1.5f);
  if (!screen.status.empty()) ImGui::TextUnformatted(screen.status.c_str());
  if (!screen.text.empty()) {
    ImGui::PushTextWrapPos(std::min(io.DisplaySize.x * 0.8f, 900.0f));
    ImGui::TextUnformatted(screen.text.c_str());
    ImGui::PopTextWrapPos();
  }
  if (!screen.prompt.empty()) {
    ImGui::Spacing();
    ImGui::TextDisabled("%s", screen.prompt.c_str());
  }
  ImGui::End();

  if (screen.stroop) {
    // the word in its ink, on a ground it shows against
    const study::StroopInk& ink = screen.stroop->ink;
    const bool light_ink = ink.r + ink.g + ink.b > 1.7f;  // yellow, pink, white
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.22f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, light_ink ? ImVec4(0.15f, 0.15f, 0.15f, 1.0f)
                                                       : ImVec4(0.88f, 0.88f, 0.88f, 1.0f));
    ImGui::Begin("##stroop", nullptr, bare);
    ImGui::SetWindowFontScale(5.0f);
    ImGui::TextColored(ImVec4(ink.r, ink.g, ink.b, 1.0f), "%s", screen.stroop->word.c_str());
    ImGui::End();
    ImGui::PopStyleColor();
  }

  if (frame.questionnaire != nullptr) {
    // every item on the scale, between its anchors, then Submit
    const study::Questionnaire& q = *frame.questionnaire;
    std::vector<int>& a = *answers;
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.55f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::Begin("##questionnaire", nullptr, bare);
    ImGui::SetWindowFontScale(1.4f);
    for (std::size_t i = 0; i < q.items.size(); ++i) {
      ImGui::PushID(static_cast<int>(i));
      ImGui::PushTextWrapPos(std::min(io.DisplaySize.x * 0.8f, 900.0f));
      ImGui::Text("%zu. %s", i + 1, q.items[i].text.c_str());
      ImGui::PopTextWrapPos();
      if (!q.anchors.empty()) ImGui::TextDisabled("%s", q.anchors.front().c_str());
      for (int v = 1; v <= q.scale_points; ++v) {
        ImGui::SameLine();
        ImGui::RadioButton(std::to_string(v).c_str(), &a[i], v);
      }
      if (q.anchors.size() >= 2) {
        ImGui::SameLine();
        ImGui::TextDisabled("%s", q.anchors.back().c_str());
      }
      ImGui::Separator();
      ImGui::PopID();
    }
    const bool complete = std::all_of(a.begin(), a.end(), [](int v) { return v > 0; });
    ImGui::BeginDisabled(!complete);
    const bool submit = ImGui::Button("Submit");
    ImGui::EndDisabled();
    ImGui::End();
    if (submit) input.submitted = a;
  }
  ImGui::Render();
  glViewport(0, 0, width, height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

  // the frame's pictures, before it is shown
  if (!frame.screenshot.empty()) writeBackBufferPng(frame.screenshot, width, height);
  if (!frame.screen_png.empty()) writeBackBufferPng(frame.screen_png, width, height);
  SDL_GL_SwapWindow(window.window);
  return input;
}

}  // namespace glissade
