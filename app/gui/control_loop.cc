#include "gui/control_loop.h"

#include <chrono>
#include <algorithm>
#include <deque>
#include <filesystem>
#include <stdexcept>

#include "glissade/io/input_error.h"
#include "output/run_summary.h"
#include "output/trace_writer.h"

namespace glissade {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

bool ControlSettings::operator==(const ControlSettings& o) const {
  const LimitationOptions& a = limitations;
  const LimitationOptions& b = o.limitations;
  return mode == o.mode && a.activation == b.activation &&
         a.activation_distance == b.activation_distance &&
         a.activation_angle == b.activation_angle && vsd.mass == o.vsd.mass &&
         vsd.stiffness == o.vsd.stiffness && vsd.damping == o.vsd.damping;
}

ControlLoop::ControlLoop(const Scene& scene, const SimulationOptions& options,
                         std::string trace_path, double stop_at, bool lock_step)
    : scene_(scene),
      options_(options),
      trace_path_(std::move(trace_path)),
      stop_at_(stop_at),
      lock_step_(lock_step),
      history_(scene.robot.dof()) {
  sim_ = std::make_unique<Simulation>(scene_, options_);
  if (!trace_path_.empty()) trace_ = std::make_unique<TraceWriter>(trace_path_, scene_.robot);
  settings_.mode = options.mode;
  settings_.limitations = sim_->controller().builder().options();
  settings_.vsd = sim_->controller().filter().vsd().parameters();
  applied_ = settings_;
  publish();
}

ControlLoop::~ControlLoop() { stop(); }

void ControlLoop::driveWithOperator(unsigned seed) {
  std::lock_guard<std::mutex> lock(mutex_);
  operator_seed_ = seed;
  operator_ = std::make_unique<SyntheticOperator>(scene_, OperatorParameters{}, seed);
}

void ControlLoop::driveWithCommands(std::vector<VectorT> commands) {
  std::lock_guard<std::mutex> lock(mutex_);
  commands_ = std::move(commands);
  replaying_ = true;
  command_index_ = 0;
}

void ControlLoop::keepSteps(std::size_t capacity) {
  std::lock_guard<std::mutex> lock(mutex_);
  kept_.assign(std::max<std::size_t>(capacity, 1), SimulationStep{});
  kept_first_ = kept_count_ = 0;
}

void ControlLoop::takeSteps(std::vector<SimulationStep>* steps) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t k = 0; k < kept_count_; ++k) {
    steps->push_back(kept_[(kept_first_ + k) % kept_.size()]);
  }
  kept_first_ = (kept_first_ + kept_count_) % std::max<std::size_t>(kept_.size(), 1);
  kept_count_ = 0;
}

void ControlLoop::stopWhenCompleted() {
  std::lock_guard<std::mutex> lock(mutex_);
  stop_when_completed_ = true;
}

void ControlLoop::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { run(); });
}

void ControlLoop::stop() {
  running_ = false;
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  // every row traced so far is on disk, or the failure to write it is reported (a full disk);
  // a failure of the loop itself comes first
  if (trace_) {
    try {
      trace_->close();
    } catch (const std::runtime_error&) {
      if (!failure_) failure_ = std::current_exception();
    }
  }
  if (failure_) {
    std::exception_ptr failure = failure_;
    failure_ = nullptr;
    std::rethrow_exception(failure);
  }
}

void ControlLoop::setCommand(const Vector6d& V_W_user) {
  std::lock_guard<std::mutex> lock(mutex_);
  V_W_user_ = V_W_user;
  command_time_ = Clock::now();
}

bool ControlLoop::atHorizon() const {
  return sim_->time() + 0.5 * scene_.period() >= horizon_;
}

void ControlLoop::setHorizon(double t) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    horizon_ = t;
  }
  changed_.notify_all();
}

bool ControlLoop::waitForHorizon(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, timeout,
                           [this] { return atHorizon() || stats_.finished || !running_; });
}

void ControlLoop::setSettings(const ControlSettings& settings) {
  std::lock_guard<std::mutex> lock(mutex_);
  settings_ = settings;
}

ControlSettings ControlLoop::settings() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return settings_;
}

void ControlLoop::setPaused(bool paused) {
  std::lock_guard<std::mutex> lock(mutex_);
  paused_ = paused;
  if (!paused) stats_.paused = false;  // a pause is reported once the loop holds
}

void ControlLoop::singleStep() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++steps_requested_;
}

void ControlLoop::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  reset_requested_ = true;
}

void ControlLoop::read(ViewSnapshot* view, PanelSnapshot* panel, PanelHistory* history,
                       ControlStats* stats) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (view != nullptr) *view = view_;
  if (panel != nullptr) *panel = panel_;
  if (history != nullptr) *history = history_;
  if (stats != nullptr) *stats = stats_;
}

nlohmann::json ControlLoop::summary() const {
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::json j = summarize(*sim_, wall_s_);
  j["attempts"] = stats_.attempts;
  j["overruns"] = stats_.overruns;
  return j;
}

void ControlLoop::publish() {
  // called with the mutex held, or before the thread starts
  takeSnapshot(*sim_, &view_);
  takePanelSnapshot(*sim_, &panel_);
  history_.add(panel_);
}

void ControlLoop::tick() {
  std::unique_lock<std::mutex> lock(mutex_);
  // a reset starts a new attempt; the finished one's trace is kept beside the new
  if (reset_requested_) {
    reset_requested_ = false;
    if (trace_) {
      trace_->close();  // a trace that could not be written ends the loop, and stop() says so
      trace_.reset();
      const std::string kept = trace_path_ + ".attempt" + std::to_string(stats_.attempts);
      std::error_code ec;
      std::filesystem::rename(trace_path_, kept, ec);
      if (ec) {
        // never overwrite what was recorded: the loop stops and stop() reports it
        throw InputError(trace_path_, 0, "--out", trace_path_,
                         "a trace that can be renamed to " + kept + " (" + ec.message() + ")");
      }
      trace_ = std::make_unique<TraceWriter>(trace_path_, scene_.robot);
    }
    sim_ = std::make_unique<Simulation>(scene_, options_);
    if (operator_) {
      operator_ = std::make_unique<SyntheticOperator>(scene_, OperatorParameters{}, operator_seed_);
    }
    command_index_ = 0;  // a replay starts again with the attempt
    applied_ = ControlSettings{};
    applied_.mode = sim_->controller().mode();
    applied_.limitations.activation_distance = -1.0;  // forces the settings below through
    ++stats_.attempts;
    wall_s_ = 0.0;
    if (lock_step_) horizon_ = 0.0;  // the script starts again with the attempt
    history_.clear();
  }
  // settings changed on the panel take effect now
  if (!(settings_ == applied_)) {
    TeleopController& controller = sim_->controller();
    controller.setMode(settings_.mode);
    LimitationOptions limitations = controller.builder().options();
    limitations.activation = settings_.limitations.activation;
    limitations.activation_distance = settings_.limitations.activation_distance;
    limitations.activation_angle = settings_.limitations.activation_angle;
    controller.builder().setOptions(limitations);
    controller.filter().vsd().setParameters(settings_.vsd);
    applied_ = settings_;
  }
  // the tick itself, under the lock: it takes microseconds, and the main thread only copies
  // snapshots, so neither waits long and the simulation is never read mid-step
  const int task_dim = scene_.robot.task_dim();
  Vector6d V_W_user = V_W_user_;
  if (operator_) {
    const SimulationStep& last = sim_->last();
    V_W_user.setZero();
    V_W_user.head(task_dim) = operator_->command(last.t, last.X_W_E, last.target);
  } else if (replaying_) {
    V_W_user.setZero();
    if (command_index_ < commands_.size()) V_W_user.head(task_dim) = commands_[command_index_];
    ++command_index_;
  } else if (!lock_step_ &&
             std::chrono::duration<double>(Clock::now() - command_time_).count() >
                 kCommandTimeout) {
    V_W_user.setZero();
    ++stats_.stale_ticks;
  }
  if (!kept_.empty() && kept_count_ == kept_.size()) {
    // the kept ticks were not taken: hold rather than run a tick nobody records
    ++stats_.held_unrecorded;
    if (replaying_) --command_index_;
    return;
  }
  const SimulationStep& step = sim_->step(V_W_user.head(task_dim));
  if (trace_) {
    // formatted and written by writeTrace(), once the main thread may take the lock again
    trace_step_ = step;
    trace_mode_ = sim_->controller().mode();
    trace_due_ = true;
  }
  if (!kept_.empty()) {
    kept_[(kept_first_ + kept_count_) % kept_.size()] = step;
    ++kept_count_;
  }

  const int decimation = std::max(1, static_cast<int>(scene_.control_rate / 100.0));
  // the panel's rate, and every single step while paused
  if (sim_->ticks() % decimation == 0 || paused_) publish();
  ++stats_.ticks;
}

void ControlLoop::writeTrace() {
  if (!trace_due_) return;
  trace_due_ = false;
  trace_->write(trace_step_, trace_mode_);
}

void ControlLoop::run() {
  try {
    loop();
  } catch (...) {
    // handed to the main thread by stop(); the loop ends as if finished
    std::lock_guard<std::mutex> lock(mutex_);
    failure_ = std::current_exception();
    stats_.finished = true;
    changed_.notify_all();
  }
}

void ControlLoop::loop() {
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(scene_.period()));
  Clock::time_point next = Clock::now();
  std::deque<Clock::time_point> recent;  // tick start times within the last second
  Clock::time_point previous_start{};     // of the last tick run in real time
  {
    std::lock_guard<std::mutex> lock(mutex_);
    command_time_ = Clock::now();
  }
  while (running_) {
    bool hold = false, step_once = false, paused = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if ((stop_at_ > 0 && sim_->time() >= stop_at_ - 0.5 * scene_.period()) ||
          (stop_when_completed_ && sim_->completed())) {
        stats_.finished = true;
        publish();
        changed_.notify_all();
        break;
      }
      if (paused_ && steps_requested_ > 0) {
        --steps_requested_;
        step_once = true;
      }
      paused = paused_;
      stats_.paused = paused;
      hold = paused && !step_once;
      if (!hold && !step_once && lock_step_ && atHorizon()) {
        // lock-step: show where we stand and wait for the main thread
        publish();
        changed_.notify_all();
        changed_.wait_for(lock, std::chrono::milliseconds(20),
                          [this] { return !atHorizon() || !running_ || paused_; });
        hold = true;
      }
    }
    if (hold) {
      if (paused) std::this_thread::sleep_for(std::chrono::milliseconds(2));
      next = Clock::now();  // the schedule restarts on resume
      previous_start = Clock::time_point{};
      continue;
    }

    // count a tick as overrun when it starts more than one period late (it still runs: the
    // schedule catches up, so no tick is ever skipped)
    const Clock::time_point start = Clock::now();
    const bool late = start > next + period;
    tick();
    writeTrace();
    recent.push_back(start);
    while (!recent.empty() && start - recent.front() > std::chrono::seconds(1)) recent.pop_front();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (late) ++stats_.overruns;
      stats_.max_lateness_ms = std::max(
          stats_.max_lateness_ms, std::chrono::duration<double, std::milli>(start - next).count());
      stats_.achieved_rate = static_cast<double>(recent.size());
      // wall time of the attempt: between consecutive real-time ticks (pauses excluded)
      if (!step_once && previous_start != Clock::time_point{}) {
        wall_s_ += std::chrono::duration<double>(start - previous_start).count();
      }
    }
    previous_start = step_once ? Clock::time_point{} : start;
    next += period;
    if (!step_once) std::this_thread::sleep_until(next);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  publish();
}

}  // namespace glissade
