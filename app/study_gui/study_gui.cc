#include "study_gui/study_gui.h"

#include <SDL.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include "gui/imgui_sdl_backend.h"

#include "glissade/io/input_error.h"
#include "glissade/scene/robot_file.h"
#include "gui/camera_input.h"
#include "gui/control_loop.h"
#include "gui/gamepad_devices.h"
#include "gui/gl_window.h"
#include "gui/panel.h"
#include "input/pad_teleop.h"
#include "input/virtual_gamepad_script.h"
#include "output/run_summary.h"
#include "record/record_error.h"
#include "record/study_database.h"
#include "render/offscreen_framebuffer.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"
#include "study/experimenter_script.h"
#include "study/participant_screen.h"
#include "study/protocol.h"
#include "study/study_session.h"
#include "study/trial_recorder.h"

namespace glissade {
namespace {

using Clock = std::chrono::steady_clock;
using study::SessionStep;
using study::SessionStepKind;

// How many ticks the control thread keeps for the main thread to record: 16 s at 1 kHz.
constexpr std::size_t kKeptSteps = 16384;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The window an input event is for (0: none in particular).
Uint32 eventWindow(const SDL_Event& e) {
  switch (e.type) {
    case SDL_WINDOWEVENT: return e.window.windowID;
    case SDL_KEYDOWN:
    case SDL_KEYUP: return e.key.windowID;
    case SDL_TEXTINPUT: return e.text.windowID;
    case SDL_MOUSEMOTION: return e.motion.windowID;
    case SDL_MOUSEBUTTONDOWN:
    case SDL_MOUSEBUTTONUP: return e.button.windowID;
    case SDL_MOUSEWHEEL: return e.wheel.windowID;
    default: return 0;
  }
}

// The Stroop colour a key names: 1..9 on the main row or the keypad, in the protocol's order.
int stroopKey(SDL_Scancode code) {
  if (code >= SDL_SCANCODE_1 && code <= SDL_SCANCODE_9) return code - SDL_SCANCODE_1;
  if (code >= SDL_SCANCODE_KP_1 && code <= SDL_SCANCODE_KP_9) return code - SDL_SCANCODE_KP_1;
  return -1;
}

void savePng(const std::string& path, int width, int height) {
  glFinish();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  std::vector<std::uint8_t> rgba;
  readFramebuffer(width, height, &rgba);
  writePng(path, width, height, rgba);
}


record::StudyDatabaseOptions databaseOptions(const StudyGuiOptions& options) {
  record::StudyDatabaseOptions o;
  o.max_pages = options.db_max_pages;
  return o;
}

std::unique_ptr<study::StudySession> startSession(const StudyGuiOptions& options,
                                                 const study::StudyProtocol& protocol,
                                                 record::StudyDatabase& db) {
  study::StudySessionOptions s;
  s.participant = options.participant;
  s.order_row = options.order_row;
  s.seed = options.seed;
  s.sample_decimation = options.decimation;
  s.dynamics = options.kinematic ? Dynamics::kKinematic : Dynamics::kMultiBody;
  s.trial_timeout = options.timeout;
  return std::make_unique<study::StudySession>(db, protocol, readText(options.protocol), s);
}

// The script's actions, checked against the session's plan: a key names a colour of the
// Stroop task its trial has.
std::vector<study::ExperimenterAction> loadScript(const std::string& path,
                                                  const study::StudySession& session) {
  std::vector<study::ExperimenterAction> actions = study::loadExperimenterScript(path);
  for (const study::ExperimenterAction& a : actions) {
    if (a.kind != study::ExperimenterActionKind::kKey) continue;
    const study::StudyPart* part = nullptr;
    for (const SessionStep& s : session.steps()) {
      if (s.kind == SessionStepKind::kTrial && s.ordinal == a.trial) part = &session.protocol().parts[s.part];
    }
    const auto& stroop = part != nullptr ? part->stroop : std::nullopt;
    if (!stroop || std::find(stroop->colours.begin(), stroop->colours.end(), a.colour) == stroop->colours.end()) {
      throw InputError(a.file, a.line, "colour", a.colour,
                       "a colour of the Stroop task of trial " + std::to_string(a.trial) + "'s part");
    }
  }
  return actions;
}

class StudyGui {
 public:
  explicit StudyGui(const StudyGuiOptions& options);
  nlohmann::json run();

 private:
  void prepareStep();
  void handleEvents();
  void updateInput();
  void recordTicks();
  void finishTrial(const std::string& reason);
  void repeatTrial(const std::string& reason);
  void setPaused(bool paused);
  // The ticks the loop kept since the last call, into the trial's record.
  void recordKeptTicks();
  // --virtual-gamepad: with the loop at its horizon, the script's row for the next tick.
  void applyPadScript();
  // --virtual-gamepad: once the command is set, the loop may run to the script's next row.
  void advanceHorizon();
  std::unique_ptr<ControlLoop> makeLoop(double stop_at);
  bool automatic() const { return options_.synthetic_operator || pad_script_.has_value(); }
  void automaticExperimenter();
  void playScript();
  void drawParticipant();
  void drawExperimenter();
  void leave();
  void log(const std::string& line);
  std::string screenPath(const char* view) const;
  // A button's action, run after the frame is drawn (so that an error never leaves a frame
  // half built).
  void later(std::function<void()> action) { actions_.push_back(std::move(action)); }
  // Runs `work`; a failing record is reported in the experimenter's window and stops the loop.
  void guarded(const std::function<void()>& work);
  double wallNow() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  const study::StroopTask* stroopTask() const;

  StudyGuiOptions options_;
  study::StudyProtocol protocol_;
  record::StudyDatabase db_;
  std::unique_ptr<study::StudySession> session_;  // before any window opens: a bad id fails fast
  std::vector<study::ExperimenterAction> script_;  // --experimenter-script, checked as early
  std::optional<VirtualGamepadScript> pad_script_;  // --virtual-gamepad, checked as early
  GamepadMapping mapping_;

  SdlLibrary sdl_;
  std::unique_ptr<GlWindow> participant_window_;
  std::unique_ptr<GlWindow> experimenter_window_;
  ImGuiLayer participant_ui_;
  ImGuiLayer experimenter_ui_;
  GamepadDevices devices_;
  std::unique_ptr<PadTeleop> teleop_;

  int prepared_step_ = -1;  // the session's step the loop was set up for
  study::TrialSetup setup_;
  std::unique_ptr<ControlLoop> loop_;
  std::unique_ptr<study::TrialRecorder> trial_;
  std::unique_ptr<SceneRenderer> renderer_;
  OrbitCamera camera_;
  ViewSnapshot view_;
  ControlStats stats_;
  std::vector<SimulationStep> ticks_;
  std::vector<int> answers_;  // the questionnaire being answered, 0: not yet

  bool quit_ = false;
  bool paused_ = false;
  bool pad_was_connected_ = false;
  double horizon_ = 0.0;   // --virtual-gamepad: the loop runs up to this simulated time [s]
  bool pad_due_ = false;   // the script's row was applied this frame
  bool a_was_held_ = true;  // A must be released before it continues
  std::string recording_error_;  // the record failed: shown until the app quits
  char reason_[256] = "";
  std::deque<std::string> log_;
  int trials_recorded_ = 0;
  Clock::time_point start_ = Clock::now();
  Clock::time_point step_started_ = Clock::now();
  Clock::time_point next_frame_ = Clock::now();
  Clock::time_point failed_at_{};  // when the record failed
  double auto_answer_at_ = -1.0;  // the automatic experimenter's next Stroop answer [s]
  int auto_word_ = -1;
  std::vector<bool> fired_;                         // the script's actions done
  Clock::time_point resume_at_{};                   // a scripted pause ends
  bool script_paused_ = false;
  std::vector<std::function<void()>> actions_;  // the buttons' actions of this frame
  int screens_step_ = -1;     // the last step whose screens were saved (--screens)
  bool screens_due_ = false;  // this frame's
};

StudyGui::StudyGui(const StudyGuiOptions& options)
    : options_(options),
      protocol_(study::loadProtocol(options.protocol)),
      db_(options.db, databaseOptions(options)),
      session_(startSession(options, protocol_, db_)),
      script_(options.experimenter_script.empty()
                  ? std::vector<study::ExperimenterAction>{}
                  : loadScript(options.experimenter_script, *session_)),
      pad_script_(options.virtual_gamepad.empty()
                      ? std::nullopt
                      : std::optional<VirtualGamepadScript>(VirtualGamepadScript::load(options.virtual_gamepad))),
      mapping_(options.mapping.empty() ? loadGamepadMapping(assetDirectory() + "/input/default.yaml")
                                       : loadGamepadMapping(options.mapping)),
      participant_window_(openWindow(options.width, options.height, options.vsync, options.msaa)),
      experimenter_window_(std::make_unique<GlWindow>("glissade: experimenter", 560, 720,
                                                      *participant_window_)),
      participant_ui_(*participant_window_),
      experimenter_ui_(*experimenter_window_) {
  SDL_SetWindowTitle(participant_window_->window, "glissade");
  if (!options.controller_db.empty() &&
      SDL_GameControllerAddMappingsFromFile(options.controller_db.c_str()) < 0) {
    throw InputError(options.controller_db, 0, "--controller-db", options.controller_db,
                     std::string("an SDL game controller database (") + SDL_GetError() + ")");
  }
  log(std::string(session_->resumed() ? "resumed" : "started") + " session " +
      std::to_string(session_->sessionId()) + " of " + options.participant + " (order row " +
      std::to_string(session_->orderRow()) + ")");
  fired_.assign(script_.size(), false);
  teleop_ = std::make_unique<PadTeleop>(mapping_);
  devices_.openPresent();
}

void StudyGui::log(const std::string& line) {
  log_.push_back(line);
  while (log_.size() > 12) log_.pop_front();
}

std::string StudyGui::screenPath(const char* view) const {
  char name[96];
  std::snprintf(name, sizeof name, "/step%02d-%s-%s.png", session_->stepIndex() + 1,
                study::toString(session_->step().kind), view);
  return options_.screens + name;
}

const study::StroopTask* StudyGui::stroopTask() const {
  return trial_ && trial_->stroop() ? &trial_->stroop()->task() : nullptr;
}

void StudyGui::prepareStep() {
  if (prepared_step_ == session_->stepIndex()) return;
  // trials recorded before an interruption are kept as they are
  while (!session_->finished() && session_->step().kind == SessionStepKind::kTrial &&
         session_->step().kept) {
    session_->next();
  }
  prepared_step_ = session_->stepIndex();
  step_started_ = Clock::now();
  renderer_.reset();
  loop_.reset();
  trial_.reset();
  paused_ = false;
  reason_[0] = '\0';
  auto_word_ = -1;
  auto_answer_at_ = -1.0;
  const SessionStep& step = session_->step();
  if (step.kind == SessionStepKind::kPractice || step.kind == SessionStepKind::kTrial) {
    const nlohmann::json setup_json = session_->setupJson();
    setup_ = study::setupFromJson(setup_json);
    double stop_at = step.duration;
    if (step.kind == SessionStepKind::kTrial) {
      const study::StudyTrialPlan plan = session_->trialPlan();
      trial_ = std::make_unique<study::TrialRecorder>(db_, setup_json, setup_, plan);
      stop_at = plan.timeout;
    }
    loop_ = makeLoop(stop_at);
    if (trial_) {
      loop_->keepSteps(kKeptSteps);
      loop_->stopWhenCompleted();
    }
    if (options_.synthetic_operator) {
      loop_->driveWithOperator(options_.seed * 104729u + static_cast<unsigned>(session_->stepIndex()));
    }
    teleop_->reset();
    participant_window_->makeCurrent();
    renderer_ = std::make_unique<SceneRenderer>(loop_->scene());
    camera_ = defaultCamera(loop_->scene());
    loop_->start();
    const study::StudyCondition& c = *session_->condition();
    log(std::string(step.kind == SessionStepKind::kTrial ? (step.practice ? "practice trial " : "trial ")
                                                          : "free practice ") +
        (trial_ ? std::to_string(trial_->id()) + " " : "") + c.name + " (" + toString(c.mode) + ")");
  } else if (step.kind == SessionStepKind::kQuestionnaire) {
    answers_.assign(protocol_.questionnaire->items.size(), 0);
  }
}

std::unique_ptr<ControlLoop> StudyGui::makeLoop(double stop_at) {
  horizon_ = 0.0;
  return std::make_unique<ControlLoop>(setup_.scene, setup_.options, "", stop_at, pad_script_.has_value());
}

void StudyGui::applyPadScript() {
  pad_due_ = false;
  if (!pad_script_ || !loop_) return;
  loop_->waitForHorizon(std::chrono::milliseconds(50));
  loop_->read(&view_, nullptr, nullptr, &stats_);
  const double half_tick = 0.5 * loop_->scene().period();
  if (view_.t + half_tick < horizon_ && !stats_.finished) return;
  pad_due_ = true;
  // what ran up to here is recorded first, so that an unplug is stamped at its own tick
  if (trial_ && !trial_->done()) recordKeptTicks();
  devices_.followVirtual(pad_script_->at(view_.t + half_tick));
}

void StudyGui::advanceHorizon() {
  if (!pad_due_ || !loop_) return;
  const double t = view_.t + 0.5 * loop_->scene().period();
  horizon_ = std::min(view_.t + 1.0 / 60.0, pad_script_->nextRowAfter(t));
  loop_->setHorizon(horizon_);
}

void StudyGui::recordKeptTicks() {
  ticks_.clear();
  loop_->takeSteps(&ticks_);
  const double wall = wallNow();
  for (const SimulationStep& s : ticks_) {
    if (trial_->done()) break;
    trial_->record(s, wall);
  }
}

void StudyGui::setPaused(bool paused) {
  if (!loop_ || paused == paused_) return;
  paused_ = paused;
  loop_->setPaused(paused);
  if (trial_) trial_->addEvent(paused ? "pause" : "resume");
  log(paused ? "paused" : "resumed");
}

void StudyGui::handleEvents() {
  const Uint32 participant_id = SDL_GetWindowID(participant_window_->window);
  const Uint32 experimenter_id = SDL_GetWindowID(experimenter_window_->window);
  SDL_Event event;
  while (SDL_PollEvent(&event)) {
    const Uint32 window = eventWindow(event);
    // each window's input goes to its own ImGui context
    if (window == 0 || window == participant_id) {
      participant_ui_.makeCurrent();
      ImGui_ImplSDL2_ProcessEvent(&event);
    }
    if (window == 0 || window == experimenter_id) {
      experimenter_ui_.makeCurrent();
      ImGui_ImplSDL2_ProcessEvent(&event);
    }
    const bool typing = ImGui::GetIO().WantTextInput;  // the experimenter types a reason
    if (devices_.handleEvent(event) && trial_) {
      const bool pad = devices_.padConnected();
      if (pad != pad_was_connected_) trial_->addEvent(pad ? "gamepad_attached" : "gamepad_detached");
    }
    switch (event.type) {
      case SDL_QUIT:
        quit_ = true;
        break;
      case SDL_WINDOWEVENT:
        if (event.window.event == SDL_WINDOWEVENT_CLOSE) quit_ = true;
        break;
      case SDL_MOUSEMOTION:
      case SDL_MOUSEWHEEL:
        if (window == participant_id) {
          participant_ui_.makeCurrent();
          if (!ImGui::GetIO().WantCaptureMouse) {
            applyCameraInput(event, ImGui::GetIO().DisplaySize.y, &camera_);
          }
        }
        break;
      case SDL_KEYDOWN: {
        if (typing || event.key.repeat != 0) break;
        const SDL_Scancode code = event.key.keysym.scancode;
        const int colour = stroopKey(code);
        if (colour >= 0 && stroopTask() != nullptr &&
            colour < static_cast<int>(stroopTask()->colours.size())) {
          const study::StroopAnswer a = trial_->stroopAnswer(colour);
          if (a != study::StroopAnswer::kIgnored) {
            log("Stroop: " + stroopTask()->colours[colour] +
                (a == study::StroopAnswer::kCorrect ? " (correct)" : " (wrong)"));
          }
        }
        if (code == SDL_SCANCODE_P) setPaused(!paused_);
        break;
      }
      default:
        break;
    }
  }
}

void StudyGui::updateInput() {
  // the pad, or the 6-axis joystick; never the keyboard, which is the experimenter's
  const bool pad = devices_.padConnected();
  const GamepadState state = pad ? devices_.padState() : GamepadState{};
  const SixAxisState six = devices_.sixAxisState();
  if (pad && !pad_was_connected_) teleop_->update(GamepadState{}, six);
  const PadCommand& command = teleop_->update(state, six);
  // the pad's own actions (mode, reset, pause) are not the participant's to use in a study
  if (loop_) loop_->setCommand(command.V_W_user);
  if (pad_was_connected_ && !pad) log("gamepad unplugged: the arm is halted");
  if (!pad_was_connected_ && pad) log("gamepad: " + devices_.padName());
  pad_was_connected_ = pad;

  // A goes on from the instructions
  const bool a = state.button(PadButton::kA);
  if (a && !a_was_held_ && session_->step().kind == SessionStepKind::kInstructions) {
    session_->next();
  }
  a_was_held_ = a;
}

void StudyGui::recordTicks() {
  if (!loop_) return;
  if (!trial_) {
    // free practice: over when its time is
    loop_->read(&view_, nullptr, nullptr, &stats_);
    if (stats_.finished) {
      loop_->stop();
      session_->next();
    }
    return;
  }
  if (!recording_error_.empty()) return;
  recordKeptTicks();
  trial_->flushIfDue(wallNow());
  loop_->read(&view_, nullptr, nullptr, &stats_);
  if (trial_->done()) finishTrial("");
}

void StudyGui::guarded(const std::function<void()>& work) {
  try {
    work();
  } catch (const record::RecordError& e) {
    // nothing more can be written: the arm holds, the trial stays incomplete in the record
    // (running, to be found interrupted and repeated) and what was committed stays
    if (loop_) loop_->stop();
    if (recording_error_.empty()) {
      recording_error_ = e.what();
      failed_at_ = Clock::now();
      log("RECORDING FAILED: " + recording_error_);
      std::fprintf(stderr, "glissade study: recording failed: %s\n", e.what());
    }
  }
}

void StudyGui::finishTrial(const std::string& reason) {
  loop_->stop();
  recordKeptTicks();  // the ticks run before the loop stopped
  const std::int64_t id = trial_->finish(reason);
  const study::TrialMeasures& m = trial_->measures();
  char line[160];
  if (m.completed) {
    std::snprintf(line, sizeof line, "trial %lld completed in %.2f s, %d contacts",
                  static_cast<long long>(id), m.completion_time, m.contacts + m.contacts_unprotected);
  } else {
    std::snprintf(line, sizeof line, "trial %lld aborted: %s", static_cast<long long>(id),
                  reason.empty() ? "timeout" : reason.c_str());
  }
  log(line);
  ++trials_recorded_;
  trial_.reset();
  session_->next();
}

void StudyGui::repeatTrial(const std::string& reason) {
  // the trial so far stays in the record, marked repeated; the new one takes its place
  loop_->stop();
  const std::int64_t old = trial_->stopForRepeat();
  study::StudyTrialPlan plan = session_->trialPlan();
  plan.repeats = old;
  plan.repeat_reason = reason;
  trial_.reset();
  renderer_.reset();
  loop_.reset();
  trial_ = std::make_unique<study::TrialRecorder>(db_, session_->setupJson(), setup_, plan);
  loop_ = makeLoop(plan.timeout);
  loop_->keepSteps(kKeptSteps);
  loop_->stopWhenCompleted();
  if (options_.synthetic_operator) loop_->driveWithOperator(options_.seed + 7u);
  teleop_->reset();
  renderer_ = std::make_unique<SceneRenderer>(loop_->scene());
  paused_ = false;
  loop_->start();
  log("trial " + std::to_string(old) + " repeated as " + std::to_string(trial_->id()) + ": " + reason);
}

void StudyGui::automaticExperimenter() {
  // with the synthetic operator: read, answer and rate as a stated model would
  if (!automatic()) return;
  const double in_step = std::chrono::duration<double>(Clock::now() - step_started_).count();
  const SessionStep& step = session_->step();
  if (step.kind == SessionStepKind::kInstructions && in_step > 0.5) session_->next();
  if (step.kind == SessionStepKind::kQuestionnaire && in_step > 0.5) {
    // the scale's middle for every item
    session_->submitAnswers(std::vector<int>(answers_.size(), (protocol_.questionnaire->scale_points + 1) / 2));
  }
  if (script_.empty() && trial_ && trial_->stroop() && trial_->stroop()->current()) {
    // the ink, 0.6 s after the word is shown (or half its time on the screen)
    const study::StroopWord& w = *trial_->stroop()->current();
    if (w.number != auto_word_) {
      auto_word_ = w.number;
      auto_answer_at_ = trial_->time() + std::min(0.6, 0.5 * trial_->stroop()->task().interval_s);
    }
    if (auto_answer_at_ >= 0.0 && trial_->time() >= auto_answer_at_) {
      trial_->stroopAnswer(w.ink);
      auto_answer_at_ = -1.0;
    }
  }
}

void StudyGui::playScript() {
  if (script_paused_ && Clock::now() >= resume_at_) {
    script_paused_ = false;
    setPaused(false);
  }
  for (std::size_t i = 0; i < script_.size(); ++i) {
    if (!trial_ || script_paused_) return;
    const study::ExperimenterAction& a = script_[i];
    if (fired_[i] || a.trial != session_->step().ordinal || trial_->time() < a.t - 1e-9) continue;
    fired_[i] = true;
    switch (a.kind) {
      case study::ExperimenterActionKind::kPause:
        setPaused(true);
        script_paused_ = true;
        resume_at_ = Clock::now() + std::chrono::microseconds(static_cast<long>(a.for_s * 1e6));
        break;
      case study::ExperimenterActionKind::kKey: {
        const auto& colours = stroopTask()->colours;
        const int colour = static_cast<int>(std::find(colours.begin(), colours.end(), a.colour) - colours.begin());
        trial_->stroopAnswer(colour);
        log("Stroop (script): " + a.colour);
        break;
      }
      case study::ExperimenterActionKind::kAbort:
        finishTrial("aborted by the experimenter: " + a.reason);
        return;
      case study::ExperimenterActionKind::kRepeat:
        repeatTrial(a.reason);
        return;
    }
  }
}

void StudyGui::drawParticipant() {
  participant_window_->makeCurrent();
  participant_ui_.makeCurrent();
  int width = 0, height = 0;
  SDL_GL_GetDrawableSize(participant_window_->window, &width, &height);
  if (width < 16 || height < 16) return;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (loop_) loop_->read(&view_, nullptr, nullptr, nullptr);
  study::ParticipantContext context;
  context.trial = trial_.get();
  context.paused = paused_;
  context.pad_connected = devices_.padConnected() || options_.synthetic_operator;
  if (loop_ && !trial_) context.practice_left = session_->step().duration - view_.t;
  const study::ParticipantScreen screen = study::participantScreen(*session_, context);
  if (screen.scene && renderer_) {
    // what the participant sees of the arm: no algorithm's cues (limitation normals,
    // command arrows, distance lines)
    RenderOptions view;
    view.distance_lines = false;
    view.limitation_normals = false;
    view.command_arrows = false;
    renderer_->draw(view_, camera_, width, height, 0, view);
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

  if (session_->step().kind == SessionStepKind::kQuestionnaire) {
    const study::Questionnaire& q = *protocol_.questionnaire;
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
        ImGui::RadioButton(std::to_string(v).c_str(), &answers_[i], v);
      }
      if (q.anchors.size() >= 2) {
        ImGui::SameLine();
        ImGui::TextDisabled("%s", q.anchors.back().c_str());
      }
      ImGui::Separator();
      ImGui::PopID();
    }
    const bool complete = std::all_of(answers_.begin(), answers_.end(), [](int v) { return v > 0; });
    ImGui::BeginDisabled(!complete);
    const bool submit = ImGui::Button("Submit");
    ImGui::EndDisabled();
    ImGui::End();
    if (submit) {
      later([this] {
        session_->submitAnswers(answers_);
        log("questionnaire answered");
      });
    }
  }
  ImGui::Render();
  glViewport(0, 0, width, height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (quit_ && !options_.screenshot.empty()) savePng(options_.screenshot, width, height);
  // each step's screens, once it shows what it is for
  screens_due_ = false;
  if (!options_.screens.empty() && screens_step_ != session_->stepIndex()) {
    const double in_step = std::chrono::duration<double>(Clock::now() - step_started_).count();
    const bool shown = trial_ ? trial_->time() > 0.3 && (!trial_->stroop() || screen.stroop)
                              : in_step > 0.3 || session_->finished();
    if (shown) {
      screens_due_ = true;
      screens_step_ = session_->stepIndex();
      savePng(screenPath("participant"), width, height);
    }
  }
  SDL_GL_SwapWindow(participant_window_->window);
}

void StudyGui::drawExperimenter() {
  experimenter_window_->makeCurrent();
  experimenter_ui_.makeCurrent();
  int width = 0, height = 0;
  SDL_GL_GetDrawableSize(experimenter_window_->window, &width, &height);
  if (width < 16 || height < 16) return;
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
  ImGui::Text("Study %s, participant %s", protocol_.name.c_str(), options_.participant.c_str());
  ImGui::TextDisabled("session %lld in %s, order row %d%s", static_cast<long long>(session_->sessionId()),
                      db_.path().c_str(), session_->orderRow(), session_->resumed() ? ", resumed" : "");
  if (!recording_error_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.35f, 0.3f, 1.0f));
    ImGui::TextWrapped("Recording failed: %s. The trial stays incomplete in the record and what was "
                       "committed is kept. Free the disk or fix the file, then run the same command "
                       "again to resume.", recording_error_.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::Separator();

  // progress: every step, the current one marked, with what the participant does not see
  const SessionStep& step = session_->step();
  ImGui::Text("Step %d of %d: %s", session_->stepIndex() + 1, session_->stepCount(), study::toString(step.kind));
  if (const study::StudyCondition* c = session_->condition()) {
    ImGui::Text("Part %s, condition %s: mode %s, shown as \"%s\"", session_->part()->name.c_str(),
                c->name.c_str(), modeLabel(c->mode),
                study::participantConditionName(*session_->part(), *c).c_str());
  }
  ImGui::ProgressBar(static_cast<float>(session_->stepIndex()) / std::max(1, session_->stepCount() - 1));

  if (trial_) {
    const study::TrialMeasures& m = trial_->measures();
    ImGui::Text("Trial %lld%s: %s", static_cast<long long>(trial_->id()), step.practice ? " (practice)" : "",
                m.started ? "clock running" : "waiting for the first command");
    ImGui::Text("time %.1f s, targets %zu of %zu, contacts %d, activations %d, stuck %.1f s",
                m.started ? trial_->time() - m.t_start : 0.0, m.target_times.size(),
                trial_->targets().size(), m.contacts + m.contacts_unprotected, m.activations,
                m.stuck_time);
    if (const auto& stroop = trial_->stroop()) {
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
  if (loop_ && recording_error_.empty()) {
    if (ImGui::Button(paused_ ? "Resume (P)" : "Pause (P)")) later([this] { setPaused(!paused_); });
  }
  if (step.kind == SessionStepKind::kInstructions && ImGui::Button("Continue")) {
    later([this] { session_->next(); });
  }
  if (step.kind == SessionStepKind::kPractice && ImGui::Button("End practice")) {
    later([this] {
      loop_->stop();
      session_->next();
    });
  }
  if (trial_ && recording_error_.empty()) {
    ImGui::InputText("reason", reason_, sizeof reason_);
    const bool has_reason = reason_[0] != '\0';
    ImGui::BeginDisabled(!has_reason);
    const std::string reason = reason_;
    if (ImGui::Button("Abort trial")) {
      later([this, reason] { finishTrial("aborted by the experimenter: " + reason); });
    }
    ImGui::SameLine();
    if (ImGui::Button("Repeat trial")) later([this, reason] { repeatTrial(reason); });
    ImGui::EndDisabled();
    if (!has_reason) ImGui::TextDisabled("type a reason to abort or repeat the trial");
  }
  if (step.kind == SessionStepKind::kQuestionnaire) {
    const int done = static_cast<int>(std::count_if(answers_.begin(), answers_.end(), [](int v) { return v > 0; }));
    ImGui::Text("questionnaire: %d of %zu items answered", done, answers_.size());
  }
  if (!session_->finished() && !trial_ && recording_error_.empty() && ImGui::Button("Abort the session")) {
    later([this] {
      session_->abort();
      log("session aborted");
    });
  }
  ImGui::Separator();
  ImGui::Text("input: %s", options_.synthetic_operator ? "synthetic operator"
                           : devices_.padConnected()   ? devices_.padName().c_str()
                                                       : "no gamepad (the arm is halted)");
  if (loop_) {
    ImGui::TextDisabled("control %.0f Hz of %.0f, %ld overruns, %ld ticks held for the record",
                        stats_.achieved_rate, loop_->scene().control_rate, stats_.overruns,
                        stats_.held_unrecorded);
  }
  ImGui::Text("%d trials recorded this run", trials_recorded_);
  ImGui::Separator();
  for (const std::string& line : log_) ImGui::TextUnformatted(line.c_str());
  ImGui::End();
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (quit_ && !options_.experimenter_screenshot.empty()) {
    savePng(options_.experimenter_screenshot, width, height);
  }
  if (screens_due_) savePng(screenPath("experimenter"), width, height);
  SDL_GL_SwapWindow(experimenter_window_->window);
}

void StudyGui::leave() {
  // a trial cut short by quitting stays running, to be repeated when the session resumes
  if (loop_) loop_->stop();
  if (trial_ && !trial_->finished() && recording_error_.empty()) {
    try {
      recordKeptTicks();
      trial_->stopForRepeat();
    } catch (const record::RecordError&) {
      // already reported; what was committed stays
    }
  }
}

nlohmann::json StudyGui::run() {
  bool last_frame = false;
  while (true) {
    guarded([this] {
      if (!recording_error_.empty()) return;
      prepareStep();
      applyPadScript();
      handleEvents();
      updateInput();
      advanceHorizon();
      automaticExperimenter();
      playScript();
      recordTicks();
      prepareStep();
    });
    if (!recording_error_.empty()) handleEvents();  // the windows still close
    // with the synthetic operator the app ends with the session, or a record that fails
    if (automatic() && session_->finished()) quit_ = true;
    if (automatic() && !recording_error_.empty() &&
        Clock::now() - failed_at_ > std::chrono::seconds(1)) {
      quit_ = true;
    }
    if (quit_) last_frame = true;
    drawParticipant();
    drawExperimenter();
    std::vector<std::function<void()>> actions;
    actions.swap(actions_);
    for (const auto& action : actions) guarded(action);
    if (last_frame) break;
    if (options_.vsync) {
      next_frame_ += std::chrono::microseconds(16667);
      const Clock::time_point now = Clock::now();
      if (next_frame_ < now) next_frame_ = now;
      std::this_thread::sleep_until(next_frame_);
    }
  }
  leave();
  const std::string state = session_->finished()
                                ? record::toString(db_.session(session_->sessionId()).state)
                                : "open";
  if (state == "open") {
    std::fprintf(stderr,
                 "glissade study: session %lld of %s left open at step %d of %d: run the same "
                 "command to resume it\n",
                 static_cast<long long>(session_->sessionId()), options_.participant.c_str(),
                 session_->stepIndex() + 1, session_->stepCount());
  }
  return {{"db", options_.db},
          {"participant", options_.participant},
          {"session", session_->sessionId()},
          {"resumed", session_->resumed()},
          {"state", state},
          {"trials_recorded", trials_recorded_},
          {"recording_error", recording_error_}};
}

}  // namespace

nlohmann::json runStudyGui(const StudyGuiOptions& options) {
  if (options.width < 320 || options.height < 240 || options.width > 8192 || options.height > 8192) {
    throw InputError("--width/--height: " + std::to_string(options.width) + "x" +
                     std::to_string(options.height) + ": expected 320x240 to 8192x8192 px");
  }
  if (options.decimation < 1) {
    throw InputError("--decimation: " + std::to_string(options.decimation) + ": expected >= 1");
  }
  if (!(options.timeout > 0.0 && options.timeout <= 3600.0)) {
    throw InputError("--timeout: " + std::to_string(options.timeout) + ": expected (0, 3600] s");
  }
  if (!options.controller_db.empty() && !isFile(options.controller_db)) {
    throw InputError(options.controller_db, 0, "--controller-db", options.controller_db,
                     "an SDL game controller database file (gamecontrollerdb.txt)");
  }
  if (options.synthetic_operator && !options.virtual_gamepad.empty()) {
    throw InputError("--operator: expected either --operator or --virtual-gamepad, not both");
  }
  if (!options.screens.empty()) makeDirectory(options.screens);
  StudyGui gui(options);
  return gui.run();
}

}  // namespace glissade
