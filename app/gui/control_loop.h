// The control loop of the GUI: the simulation stepped at the scene's fixed rate on a thread of
// its own, so that a slow frame never slows or skips a tick. The main thread hands it the
// user's command and settings and reads back snapshots.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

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
  int attempts = 1;            // 1 + the number of resets
  bool paused = false;
  bool finished = false;       // reached the stop time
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
  // `stop_at` > 0 stops the loop once the simulated time reaches it [s].
  ControlLoop(const Scene& scene, const SimulationOptions& options, std::string trace_path,
              double stop_at);
  ~ControlLoop();
  ControlLoop(const ControlLoop&) = delete;
  ControlLoop& operator=(const ControlLoop&) = delete;

  // Starts ticking in real time.
  void start();
  // Stops the thread (idempotent); the simulation stays readable.
  void stop();

  // The user's command for the next ticks, world-aligned [m/s, rad/s].
  void setCommand(const Vector6d& V_W_user);
  // Settings applied at the start of the next tick.
  void setSettings(const ControlSettings& settings);
  ControlSettings settings() const;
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
  const Scene& scene() const { return scene_; }

 private:
  void run();
  void tick();
  void publish();

  Scene scene_;
  SimulationOptions options_;
  std::string trace_path_;
  double stop_at_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<TraceWriter> trace_;

  mutable std::mutex mutex_;  // guards everything below
  Vector6d V_W_user_ = Vector6d::Zero();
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
