// The participant's window of the study app: the arm (without any algorithm's cues), the
// condition's label but never its mode, the instructions, the Stroop word in its ink and the
// questionnaire. Drawn from what the frame shows; what the participant does in it comes back as
// data for the session's driver to act on.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gui/gl_window.h"
#include "render/camera.h"
#include "render/scene_renderer.h"
#include "render/view_snapshot.h"
#include "study/participant_screen.h"
#include "study/protocol.h"

namespace glissade {

// What the participant's window shows in one frame.
struct ParticipantFrame {
  const study::ParticipantScreen* screen = nullptr;  // the step's screen (study::participantScreen)
  SceneRenderer* renderer = nullptr;                 // the arm's view, while a loop runs
  const ViewSnapshot* view = nullptr;                // the loop's latest snapshot
  const OrbitCamera* camera = nullptr;
  const study::Questionnaire* questionnaire = nullptr;  // while it is being answered
  std::string screenshot;  // a PNG of this frame to write (the last one), if not empty
  std::string screen_png;  // the step's screen to write (--screens), if not empty
};

// What came of the participant's frame.
struct ParticipantInput {
  bool drawn = false;  // the window was drawn (false while it is minimised)
  std::optional<std::vector<int>> submitted;  // the questionnaire's answers, submitted
};

// Draws `frame` into `window` with its ImGui layer `ui` and shows it. The questionnaire's radio
// buttons write into `answers` (one per item, 0: not yet answered); Submit, enabled once every
// item has an answer, hands them back.
ParticipantInput drawParticipantWindow(const GlWindow& window, const ImGuiLayer& ui,
                                       const ParticipantFrame& frame, std::vector<int>* answers);

}  // namespace glissade
