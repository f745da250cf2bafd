#include "study_gui/experimenter_window.h"

#include <algorithm>

#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include "gui/imgui_sdl_backend.h"

#include "gui/panel.h"
#include "study/participant_screen.h"
#include "study_gui/back_buffer_png.h"

namespace glissade {

ExperimenterRequests drawExperimenterWindow(const GlWindow& window, const ImGuiLayer& ui,
                                            const ExperimenterFrame& frame,
                                            ExperimenterWindowState* state) {
  ExperimenterRequests requests;
  window.makeCurrent();
  ui.makeCurrent();
  int width = 0, height = 0;
  SDL_GL_GetDrawableSize(window.window, &width, &height);
  if (width < 16 || height < 16) return requests;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  glClearColor(0.10f, 0.10f, 0.11f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  ImGui::NewFrame();
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(io.DisplaySize);
  ImGui::Begin("Experimenter", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  // who, where, and whether the record still works
  const study::StudySession& session = *frame.session;
  const bool recording = frame.recording_error.empty();
  ImGui::Text("Study %s, participant %s", frame.study.c_str(), frame.participant.c_str());
  ImGui::TextDisabled("session %lld in %s, order row %d%s", static_cast<long long>(session.sessionId()),
                      frame.database.c_str(), session.orderRow(), session.resumed() ? ", resumed" : "");
  if (!recording) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.35f, 0.3f, 1.0f));
    ImGui::TextWrapped("Recording failed: %s. The trial stays incomplete in the record and what was "
                       "committed is kept. Free the disk or fix the file, then run the same command "
                       "again to resume.", frame.recording_error.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::Separator();

  // progress: every step, the current one marked, with what the participant does not see
  const study::SessionStep& step = session.step();
  ImGui::Text("Step %d of %d: %s", session.stepIndex() + 1, session.stepCount(), study::toString(step.kind));
  if (const study::StudyCondition* c = session.condition()) {
    ImGui::Text("Part %s, condition %s: mode %s, shown as \"%s\"", session.part()->name.c_str(),
                c->name.c_str(), modeLabel(c->mode),
                study::participantConditionName(*session.part(), *c).c_str());
  }
  ImGui::ProgressBar(static_cast<float>(session.stepIndex()) / std::max(1, session.stepCount() - 1));

  // the trial's measures so far, and the Stroop task's
  if (const study::TrialRecorder* trial = frame.trial) {
    const study::TrialMeasures& m = trial->measures();
    ImGui::Text("Trial %lld%s: %s", static_cast<long long>(trial->id()), step.practice ? " (practice)" : "",
                m.started ? "clock running" : "waiting for the first command");
    ImGui::Text("time %.1f s, targets %zu of %zu, contacts %d, activations %d, stuck %.1f s",
                m.started ? trial->time() - m.t_start : 0.0, m.target_times.size(),
                trial->targets().size(), m.contacts + m.contacts_unprotected, m.activations,
                m.stuck_time);
    if (const auto& stroop = trial->stroop()) {
      const study::StroopTally& t = stroop->tally();
      ImGui::Text("Stroop: %d shown, %d correct, %d wrong, %d omitted; %d mistakes", t.shown, t.correct,
                  t.wrong, t.omitted, t.mistakes);
      if (stroop->current()) {
        const auto& colours = stroop->task().colours;
        ImGui::Text("on screen: %s in %s ink", colours[stroop->current()->word].c_str(),
                    colours[stroop->current()->ink].c_str());
      }
      std::string keys = "keys:";
      for (std::size_t k = 0; k < stroop->task().colours.size() && k < 9; ++k) {
        keys += "  " + std::to_string(k + 1) + " " + stroop->task().colours[k];
      }
      ImGui::TextUnformatted(keys.c_str());
    }
  }
  ImGui::Separator();

  // the experimenter's controls
  if (frame.running && recording) {
    requests.toggle_pause = ImGui::Button(frame.paused ? "Resume (P)" : "Pause (P)");
  }
  requests.next_step = step.kind == study::SessionStepKind::kInstructions && ImGui::Button("Continue");
  requests.end_practice = step.kind == study::SessionStepKind::kPractice && ImGui::Button("End practice");
  if (frame.trial != nullptr && recording) {
    ImGui::InputText("reason", state->reason, sizeof state->reason);
    const bool has_reason = state->reason[0] != '\0';
    ImGui::BeginDisabled(!has_reason);
    requests.reason = state->reason;
    requests.abort_trial = ImGui::Button("Abort trial");
    ImGui::SameLine();
    requests.repeat_trial = ImGui::Button("Repeat trial");
    ImGui::EndDisabled();
    if (!has_reason) ImGui::TextDisabled("type a reason to abort or repeat the trial");
  }
  if (step.kind == study::SessionStepKind::kQuestionnaire) {
    const std::vector<int>& answers = *frame.answers;
    const int done = static_cast<int>(std::count_if(answers.begin(), answers.end(), [](int v) { return v > 0; }));
    ImGui::Text("questionnaire: %d of %zu items answered", done, answers.size());
  }
  requests.abort_session = !session.finished() && frame.trial == nullptr && recording &&
                           ImGui::Button("Abort the session");
  ImGui::Separator();

  // the input, the loop's timing, the record so far and the log
  ImGui::Text("input: %s", frame.input.c_str());
  if (frame.running) {
    ImGui::TextDisabled("control %.0f Hz of %.0f, %ld overruns, %ld ticks held for the record",
                        frame.stats.achieved_rate, frame.control_rate, frame.stats.overruns,
                        frame.stats.held_unrecorded);
  }
  ImGui::Text("%d trials recorded this run", frame.trials_recorded);
  ImGui::Separator();
  for (const std::string& line : *frame.log) ImGui::TextUnformatted(line.c_str());
  ImGui::End();
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

  // the frame's pictures, before it is shown
  if (!frame.screenshot.empty()) writeBackBufferPng(frame.screenshot, width, height);
  if (!frame.screen_png.empty()) writeBackBufferPng(frame.screen_png, width, height);
  SDL_GL_SwapWindow(window.window);
  return requests;
}

}  // namespace glissade
