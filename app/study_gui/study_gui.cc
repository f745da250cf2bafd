#include "study_gui/study_gui.h"

#include <SDL.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include <imgui.h>
#include "gui/imgui_sdl_backend.h"

#include "glissade/io/input_error.h"
#include "glissade/scene/robot_file.h"
#include "gui/camera_input.h"
#include "gui/control_loop.h"
#include "gui/gamepad_devices.h"
#include "gui/gl_window.h"
#include "gui/pad_lock_step.h"
#include "input/pad_teleop.h"
#include "input/virtual_gamepad_script.h"
#include "output/run_summary.h"
#include "record/record_error.h"
#include "record/study_database.h"
#include "render/scene_renderer.h"
#include "study/experimenter_script.h"
#include "study/participant_screen.h"
#include "study/protocol.h"
#include "study/study_session.h"
#include "study/trial_recorder.h"
#include "study_gui/automatic_experimenter.h"
#include "study_gui/experimenter_window.h"
#include "study_gui/participant_window.h"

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

// --virtual-gamepad's script, the loop in lock-step with it; the pad follows the script to a
// trial's end (its last rows recorded at their ticks).
std::optional<PadLockStep> padLockStep(const StudyGuiOptions& options) {
  if (options.virtual_gamepad.empty()) return std::nullopt;
  return PadLockStep(VirtualGamepadScript::load(options.virtual_gamepad), PadLockStep::WhenFinished::kApplyRow);
}

// The session's driver: its steps, each practice's and trial's control loop, the record of the
// trials, both windows each frame and what is asked in them.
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
  bool automatic() const { return options_.synthetic_operator || lock_step_.has_value(); }
  void playScript();
  // Both windows' frames; what was asked in them is carried out after both are drawn.
  void drawWindows();
  // --screens: whether the step's screens are due with `screen` (once it shows what it is for).
  bool screensDue(const study::ParticipantScreen& screen) const;
  void carryOut(const ParticipantInput& participant, const ExperimenterRequests& experimenter);
  void leave();
  void log(const std::string& line);
  std::string screenPath(const char* view) const;
  // Runs `work`; a failing record is reported in the experimenter's window and stops the loop.
  void guarded(const std::function<void()>& work);
  double wallNow() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double inStep() const { return std::chrono::duration<double>(Clock::now() - step_started_).count(); }
  const study::StroopTask* stroopTask() const;

  StudyGuiOptions options_;
  study::StudyProtocol protocol_;
  record::StudyDatabase db_;
  std::unique_ptr<study::StudySession> session_;  // before any window opens: a bad id fails fast
  ExperimenterScriptPlayer script_;               // --experimenter-script, checked as early
  std::optional<PadLockStep> lock_step_;          // --virtual-gamepad, checked as early
  GamepadMapping mapping_;

  SdlLibrary sdl_;
  std::unique_ptr<GlWindow> participant_window_;
  std::unique_ptr<GlWindow> experimenter_window_;
  ImGuiLayer participant_ui_;
  ImGuiLayer experimenter_ui_;
  GamepadDevices devices_;
  std::unique_ptr<PadTeleop> teleop_;
  AutomaticExperimenter automatic_;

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
  ExperimenterWindowState experimenter_state_;

  bool quit_ = false;
  bool paused_ = false;
  bool pad_was_connected_ = false;
  bool a_was_held_ = true;  // A must be released before it continues
  std::string recording_error_;  // the record failed: shown until the app quits
  std::deque<std::string> log_;
  int trials_recorded_ = 0;
  Clock::time_point start_ = Clock::now();
  Clock::time_point step_started_ = Clock::now();
  Clock::time_point next_frame_ = Clock::now();
  Clock::time_point failed_at_{};  // when the record failed
  int screens_step_ = -1;  // the last step whose screens were saved (--screens)
};

StudyGui::StudyGui(const StudyGuiOptions& options)
    : options_(options),
      protocol_(study::loadProtocol(options.protocol)),
      db_(options.db, databaseOptions(options)),
      session_(startSession(options, protocol_, db_)),
      script_(options.experimenter_script.empty()
                  ? ExperimenterScriptPlayer({})
                  : ExperimenterScriptPlayer::load(options.experimenter_script, *session_)),
      lock_step_(padLockStep(options)),
      mapping_(options.mapping.empty() ? loadGamepadMapping(assetDirectory() + "/input/default.yaml")
                                       : loadGamepadMapping(options.mapping)),
      participant_window_(openWindow(options.width, options.height, options.vsync, options.msaa)),
      experimenter_window_(std::make_unique<GlWindow>("glissade: experimenter", 560, 720,
                                                      *participant_window_)),
      participant_ui_(*participant_window_),
      experimenter_ui_(*experimenter_window_),
      automatic_(script_.empty()) {
  SDL_SetWindowTitle(participant_window_->window, "glissade");
  if (!options.controller_db.empty() &&
      SDL_GameControllerAddMappingsFromFile(options.controller_db.c_str()) < 0) {
    throw InputError(options.controller_db, 0, "--controller-db", options.controller_db,
                     std::string("an SDL game controller database (") + SDL_GetError() + ")");
  }
  log(std::string(session_->resumed() ? "resumed" : "started") + " session " +
      std::to_string(session_->sessionId()) + " of " + options.participant + " (order row " +
      std::to_string(session_->orderRow()) + ")");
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
  experimenter_state_ = ExperimenterWindowState{};
  automatic_.restart();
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
  if (lock_step_) lock_step_->restart();
  return std::make_unique<ControlLoop>(setup_.scene, setup_.options, "", stop_at, lock_step_.has_value());
}

void StudyGui::applyPadScript() {
  if (!lock_step_ || !loop_ || !lock_step_->reachHorizon(loop_.get(), &view_, &stats_)) return;
  // what ran up to here is recorded first, so that an unplug is stamped at its own tick
  if (trial_ && !trial_->done()) recordKeptTicks();
  lock_step_->applyRow(&devices_);
}

void StudyGui::advanceHorizon() {
  if (lock_step_ && loop_) lock_step_->advanceHorizon(loop_.get());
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
  const PadCommand& command = updateWithReplug(teleop_.get(), state, six, pad && !pad_was_connected_);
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

void StudyGui::playScript() {
  const ExperimenterScriptPlayer::Due due = script_.play(trial_.get(), session_->step().ordinal);
  if (due.resume) setPaused(false);
  for (const study::ExperimenterAction& a : due.actions) {
    switch (a.kind) {
      case study::ExperimenterActionKind::kPause:
        setPaused(true);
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
        break;
      case study::ExperimenterActionKind::kRepeat:
        repeatTrial(a.reason);
        break;
    }
  }
}

bool StudyGui::screensDue(const study::ParticipantScreen& screen) const {
  if (options_.screens.empty() || screens_step_ == session_->stepIndex()) return false;
  return trial_ ? trial_->time() > 0.3 && (!trial_->stroop() || screen.stroop)
                : inStep() > 0.3 || session_->finished();
}

void StudyGui::drawWindows() {
  // the participant's: the step's screen, the arm while a loop runs
  if (loop_) loop_->read(&view_, nullptr, nullptr, nullptr);
  study::ParticipantContext context;
  context.trial = trial_.get();
  context.paused = paused_;
  context.pad_connected = devices_.padConnected() || options_.synthetic_operator;
  if (loop_ && !trial_) context.practice_left = session_->step().duration - view_.t;
  const study::ParticipantScreen screen = study::participantScreen(*session_, context);
  const bool screens = screensDue(screen);
  ParticipantFrame p;
  p.screen = &screen;
  p.renderer = renderer_.get();
  p.view = &view_;
  p.camera = &camera_;
  if (session_->step().kind == SessionStepKind::kQuestionnaire) p.questionnaire = &*protocol_.questionnaire;
  if (quit_) p.screenshot = options_.screenshot;
  if (screens) p.screen_png = screenPath("participant");
  const ParticipantInput participant = drawParticipantWindow(*participant_window_, participant_ui_, p, &answers_);
  // each step's screens, once it shows what it is for
  const bool screens_taken = screens && participant.drawn;
  if (screens_taken) screens_step_ = session_->stepIndex();

  // the experimenter's
  ExperimenterFrame e;
  e.session = session_.get();
  e.trial = trial_.get();
  e.study = protocol_.name;
  e.participant = options_.participant;
  e.database = db_.path();
  e.recording_error = recording_error_;
  e.running = loop_ != nullptr;
  e.paused = paused_;
  if (loop_) e.control_rate = loop_->scene().control_rate;
  e.stats = stats_;
  e.answers = &answers_;
  e.input = options_.synthetic_operator ? "synthetic operator"
            : devices_.padConnected()   ? devices_.padName()
                                        : "no gamepad (the arm is halted)";
  e.trials_recorded = trials_recorded_;
  e.log = &log_;
  if (quit_) e.screenshot = options_.experimenter_screenshot;
  if (screens_taken) e.screen_png = screenPath("experimenter");
  const ExperimenterRequests experimenter =
      drawExperimenterWindow(*experimenter_window_, experimenter_ui_, e, &experimenter_state_);
  carryOut(participant, experimenter);
}

void StudyGui::carryOut(const ParticipantInput& participant, const ExperimenterRequests& experimenter) {
  // after the frame, each on its own (so that an error never leaves a frame half built)
  if (participant.submitted) {
    guarded([&] {
      session_->submitAnswers(*participant.submitted);
      log("questionnaire answered");
    });
  }
  if (experimenter.toggle_pause) guarded([&] { setPaused(!paused_); });
  if (experimenter.next_step) guarded([&] { session_->next(); });
  if (experimenter.end_practice) {
    guarded([&] {
      loop_->stop();
      session_->next();
    });
  }
  if (experimenter.abort_trial) {
    guarded([&] { finishTrial("aborted by the experimenter: " + experimenter.reason); });
  }
  if (experimenter.repeat_trial) guarded([&] { repeatTrial(experimenter.reason); });
  if (experimenter.abort_session) {
    guarded([&] {
      session_->abort();
      log("session aborted");
    });
  }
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
      if (automatic()) automatic_.act(session_.get(), trial_.get(), answers_.size(), inStep());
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
    drawWindows();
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
