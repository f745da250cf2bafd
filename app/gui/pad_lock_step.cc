#include "gui/pad_lock_step.h"

#include <algorithm>
#include <chrono>
#include <utility>

namespace glissade {

PadLockStep::PadLockStep(VirtualGamepadScript script, WhenFinished when_finished)
    : script_(std::move(script)), when_finished_(when_finished) {}

void PadLockStep::restart() {
  horizon_ = 0.0;
  due_ = false;
}

bool PadLockStep::reachHorizon(ControlLoop* loop, ViewSnapshot* view, ControlStats* stats) {
  due_ = false;
  loop->waitForHorizon(std::chrono::milliseconds(50));
  loop->read(view, nullptr, nullptr, stats);
  // the row for the next tick is taken half a period on, clear of rounding at a row's time
  t_ = view->t;
  next_tick_ = t_ + 0.5 * loop->scene().period();
  due_ = next_tick_ >= horizon_ || (when_finished_ == WhenFinished::kApplyRow && stats->finished);
  return due_;
}

void PadLockStep::applyRow(GamepadDevices* devices) const {
  if (due_) devices->followVirtual(row());
}

void PadLockStep::advanceHorizon(ControlLoop* loop) {
  if (!due_) return;
  horizon_ = std::min(t_ + kMaxAdvance, script_.nextRowAfter(next_tick_));
  loop->setHorizon(horizon_);
}

}  // namespace glissade
