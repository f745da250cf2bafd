// The control loop of the GUI: the simulation stepped at the scene's fixed rate on a thread of
// its own, so that a slow frame never slows or skips a tick. The main thread hands it the
// user's command and settings and reads back snapshots. For scripted input (the virtual pad)
// it can run in lock-step instead: it ticks only up to a horizon the main thread moves on once
// it has applied the script up to there, so every row takes effect at its own tick.
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <vector>
#include <thread>

#include <nlohmann/json.hpp>

#include "glissade/sim/synthetic_operator.h"
#include "gui/panel_history.h"
#include "gui/panel_snapshot.h"
#include "render/view_snapshot.h"

namespace glissade {

class TraceWriter;

// Timing of the loop, measured on the control thread.
struct ControlStats {
  double achieved_rate = 0.0;  // ticks in the last second of wall time [Hz]
  long overruns = 0;           // ticks that started more than one period late
  double max_lateness_ms = 0;  // the latest a tick started after its time [ms]
  long ticks = 0;              // since the start (all attempts)
  long stale_ticks = 0;        // ticks held still because the command had not been renewed
  int attempts = 1;            // 1 + the number of resets
  bool paused = false;         // the loop has seen the pause and is holding
  long held_unrecorded = 0;    // ticks held because the kept steps were not taken in time
  bool finished = false;       // reached the stop time, or failed (see ControlLoop::stop)
};

// Tuning the panel may change while the loop runs.
struct ControlSettings {
  FilterMode mode = FilterMode::kTrTr;
  LimitationOptions limitations;
  VsdParameters vsd;

  bool operator==(const ControlSettings& o) const;
};

// Owns the simulation and its thread. Every public method is thread-safe.
class ControlLoop {
 public:
  // Builds the simulation of `scene`. `trace_path` (if not empty) receives one row per tick;
  // `stop_at` > 0 stops the loop once the simulated time reaches it [s]; `lock_step` makes it
  // wait for setHorizon() (starting at 0) instead of holding still on a stale command.
  ControlLoop(const Scene& scene, const SimulationOptions& options, std::string trace_path,
              double stop_at, bool lock_step = false);
  ~ControlLoop();
  ControlLoop(const ControlLoop&) = delete;
  ControlLoop& operator=(const ControlLoop&) = delete;

  // Lets the synthetic operator drive instead of setCommand() (a demo, or a benchmark of the
  // app under load); call before start().
  void driveWithOperator(unsigned seed);
  // Replays recorded commands instead of setCommand(): command k drives tick k of each attempt,
  // zero after the last (a study trial played back); call before start().
  void driveWithCommands(std::vector<VectorT> commands);

  // Keeps every tick's result for takeSteps() (a study trial recorded off this thread), up to
  // `capacity` not yet taken: when that many wait, the loop holds still rather than run a tick
  // that could not be recorded. Call before start().
  void keepSteps(std::size_t capacity);
  // Moves the ticks kept since the last call to the end of `steps`, oldest first.
  void takeSteps(std::vector<SimulationStep>* steps);
  // Stops the loop once the task's last target is reached (a trial); call before start().
  void stopWhenCompleted();

  // Starts ticking in real time.
  void start();
  // Stops the thread (idempotent) and flushes the trace; the simulation stays readable. If the
  // thread failed (a trace that cannot be written, say), rethrows its exception here.
  void stop();

  // The user's command for the next ticks, world-aligned [m/s, rad/s]. In real time, a command
  // not renewed within `kCommandTimeout` is replaced by zero (a stalled main thread must not
  // keep the arm moving).
  void setCommand(const Vector6d& V_W_user);
  // Lock-step: lets the loop tick while the simulated time is below t [s].
  void setHorizon(double t);
  // Lock-step: waits until the loop stands at its horizon, has finished, or `timeout` passes;
  // true unless it timed out.
  bool waitForHorizon(std::chrono::milliseconds timeout);

  // Settings applied at the start of the next tick.
  void setSettings(const ControlSettings& settings);
  // The settings last given (or the scene's).
  ControlSettings settings() const;
  // Holds the simulation still (true) or resumes real time (false).
  void setPaused(bool paused);
  // While paused: runs exactly one tick.
  void singleStep();
  // Starts the task again from the scene's start (a new attempt).
  void reset();

  // Copies the latest snapshots and statistics.
  void read(ViewSnapshot* view, PanelSnapshot* panel, PanelHistory* history,
            ControlStats* stats) const;
  // The summary of the current attempt so far.
  nlohmann::json summary() const;
  // The scene it runs (fixed for the loop's life).
  const Scene& scene() const { return scene_; }

  // How long a command stays valid in real time [s].
  static constexpr double kCommandTimeout = 0.05;

 private:
  bool atHorizon() const;
  void run();
  void loop();
  void tick();
  // Writes the row of the tick just run to the trace, outside the lock.
  void writeTrace();
  void publish();

  Scene scene_;
  SimulationOptions options_;
  std::string trace_path_;
  double stop_at_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<TraceWriter> trace_;  // the control thread's only, once started
  SimulationStep trace_step_;            // the tick to trace once the lock is released
  FilterMode trace_mode_ = FilterMode::kOff;
  bool trace_due_ = false;
  std::unique_ptr<SyntheticOperator> operator_;
  unsigned operator_seed_ = 0;
  std::vector<VectorT> commands_;  // recorded commands to replay (driveWithCommands)
  bool replaying_ = false;
  std::size_t command_index_ = 0;  // the next tick's command in `commands_`

  bool lock_step_;
  bool stop_when_completed_ = false;

  // the kept ticks (keepSteps): a ring, guarded by the mutex
  std::vector<SimulationStep> kept_;
  std::size_t kept_first_ = 0, kept_count_ = 0;

  mutable std::mutex mutex_;  // guards everything below
  std::condition_variable changed_;  // horizon moved, or reached
  Vector6d V_W_user_ = Vector6d::Zero();
  std::chrono::steady_clock::time_point command_time_;  // when V_W_user_ was set
  double horizon_ = 0.0;  // lock-step: simulated time up to which ticks may run [s]
  std::exception_ptr failure_;
  ControlSettings settings_, applied_;
  bool paused_ = false;
  int steps_requested_ = 0;
  bool reset_requested_ = false;
  ViewSnapshot view_;
  PanelSnapshot panel_;
  PanelHistory history_;
  ControlStats stats_;
  double wall_s_ = 0.0;  // wall time spent running the current attempt [s]

  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace glissade
