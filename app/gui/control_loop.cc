#include "gui/control_loop.h"

#include <chrono>
#include <algorithm>
#include <deque>
#include <filesystem>

#include "run_summary.h"
#include "trace_writer.h"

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
                         std::string trace_path, double stop_at)
    : scene_(scene),
      options_(options),
      trace_path_(std::move(trace_path)),
      stop_at_(stop_at),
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

void ControlLoop::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { run(); });
}

void ControlLoop::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  if (trace_) trace_->flush();  // every row traced so far is on disk
}

void ControlLoop::setCommand(const Vector6d& V_W_user) {
  std::lock_guard<std::mutex> lock(mutex_);
  V_W_user_ = V_W_user;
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
  stats_.paused = paused;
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
      trace_.reset();
      std::error_code ec;
      std::filesystem::rename(trace_path_,
                              trace_path_ + ".attempt" + std::to_string(stats_.attempts), ec);
      trace_ = std::make_unique<TraceWriter>(trace_path_, scene_.robot);
    }
    sim_ = std::make_unique<Simulation>(scene_, options_);
    applied_ = ControlSettings{};
    applied_.mode = sim_->controller().mode();
    applied_.limitations.activation_distance = -1.0;  // forces the settings below through
    ++stats_.attempts;
    wall_s_ = 0.0;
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
  const SimulationStep& step = sim_->step(V_W_user_.head(task_dim));
  if (trace_) trace_->write(step, sim_->controller().mode());

  const int decimation = std::max(1, static_cast<int>(scene_.control_rate / 100.0));
  // the panel's rate, and every single step while paused
  if (sim_->ticks() % decimation == 0 || paused_) publish();
  ++stats_.ticks;
}

void ControlLoop::run() {
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(scene_.period()));
  Clock::time_point next = Clock::now();
  std::deque<Clock::time_point> recent;  // tick start times within the last second
  Clock::time_point previous_start{};     // of the last tick run in real time
  while (running_) {
    bool paused, step_once = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      paused = paused_;
      if (paused && steps_requested_ > 0) {
        --steps_requested_;
        step_once = true;
      }
      if (stop_at_ > 0 && sim_->time() >= stop_at_ - 0.5 * scene_.period()) {
        stats_.finished = true;
        publish();
        break;
      }
    }
    if (paused && !step_once) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      next = Clock::now();  // the schedule restarts on resume
      previous_start = Clock::time_point{};
      continue;
    }

    // count a tick as overrun when it starts more than one period late (it still runs: the
    // schedule catches up, so no tick is ever skipped)
    const Clock::time_point start = Clock::now();
    const bool late = start > next + period;
    tick();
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
