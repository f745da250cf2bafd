// The control loop in lock-step with a virtual-gamepad script (input/virtual_gamepad_script.h):
// the loop ticks only up to a horizon; once it stands there, the main thread applies the
// script's row for the next tick to the virtual controller, hands the loop the command that
// follows from it, and moves the horizon on to the script's next row (a frame's worth at most).
// So every row takes effect at its own tick, however slow the frames. The free-driving GUI and
// the study GUI both run their scripted pad through it.
#pragma once

#include "gui/control_loop.h"
#include "gui/gamepad_devices.h"
#include "input/gamepad_state.h"
#include "input/virtual_gamepad_script.h"
#include "render/view_snapshot.h"

namespace glissade {

// The horizon and whether the script's row is due, for one loop at a time. Each frame:
// reachHorizon(), then (if due) applyRow() and, once the command is set, advanceHorizon().
class PadLockStep {
 public:
  // Whether the row is still due once the loop has finished short of its horizon (its stop
  // time, or a trial's last target reached).
  enum class WhenFinished { kSkipRow, kApplyRow };

  // The furthest the horizon moves past the loop's time in one frame [s].
  static constexpr double kMaxAdvance = 1.0 / 60.0;

  // Lock-step with `script`; call restart() for each new loop.
  PadLockStep(VirtualGamepadScript script, WhenFinished when_finished);

  // A new loop: it stands at 0 until its first horizon, and no row is due.
  void restart();
  // Waits (50 ms at most) for `loop` to stand at its horizon, reads its view and statistics
  // into `view` and `stats`, and returns whether the script's row for the next tick is due:
  // the loop stands at its horizon (or has finished, with WhenFinished::kApplyRow).
  bool reachHorizon(ControlLoop* loop, ViewSnapshot* view, ControlStats* stats);
  // If a row is due: makes the virtual controller the script's state at the loop's next tick.
  // Throws std::runtime_error if SDL refuses to attach it.
  void applyRow(GamepadDevices* devices) const;
  // If a row is due: lets `loop` run on to the script's next row, or kMaxAdvance at most.
  void advanceHorizon(ControlLoop* loop);

  // The script's state at the loop's next tick (as of the last reachHorizon()).
  GamepadState row() const { return script_.at(next_tick_); }
  // Whether the row was due at the last reachHorizon().
  bool due() const { return due_; }
  // How far the loop may run [s].
  double horizon() const { return horizon_; }
  // The script it follows.
  const VirtualGamepadScript& script() const { return script_; }

 private:
  VirtualGamepadScript script_;
  WhenFinished when_finished_;
  double horizon_ = 0.0;    // the loop runs up to this simulated time [s]
  bool due_ = false;        // the row is due this frame
  double t_ = 0.0;          // the loop's time at the last reachHorizon() [s]
  double next_tick_ = 0.0;  // the time its next tick stands for: t_ plus half a period [s]
};

}  // namespace glissade
