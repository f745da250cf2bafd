// The game controller as a teleoperation device: each tick, a pad (and a 6-axis joystick) state
// becomes a user twist, with the actions the buttons pressed since the last tick.
#pragma once

#include <array>

#include <Eigen/Core>

#include "input/gamepad_mapping.h"
#include "input/gamepad_state.h"

namespace glissade {

// The user's command of one tick.
struct PadCommand {
  // The part of the twist the command may move in.
  using Space = CommandSpace;

  // The commanded twist, world-aligned, [linear; angular] [m/s, rad/s].
  Eigen::Matrix<double, 6, 1> V_W_user = Eigen::Matrix<double, 6, 1>::Zero();
  bool halted = true;          // no device connected: hold still (V_W_user is zero)
  Space space = Space::kBoth;  // translation zeroes the angular part, rotation the linear part
  double speed_scale = 1.0;    // multiplies both maximum speeds [-]
  // Actions, true on the tick their button went down only.
  bool toggle_space_pressed = false;
  bool next_mode_pressed = false;
  bool reset_pressed = false;
  bool pause_pressed = false;
  long invalid_values = 0;  // NaN, infinite or out-of-range axis values seen so far
};

// The magnitude m in [0, 1] after a dead zone and expo: 0 up to `dead_zone`, then
// r = (m - dead_zone) / (1 - dead_zone) (at most 1) and (1 - expo) r + expo r^3 [-].
double shapeMagnitude(double m, double dead_zone, double expo);
// A stick's (x, y) after the radial dead zone and expo: same direction, norm
// shapeMagnitude(|xy|), so at most 1 even at a square gate's corner [-].
Eigen::Vector2d shapeStick(const Eigen::Vector2d& xy, double dead_zone, double expo);
// A single axis (a trigger in [0, 1], or a 6-axis joystick's axis in [-1, 1]) after a scalar
// dead zone and expo: sign(v) shapeMagnitude(|v|) [-].
double shapeAxis(double v, double dead_zone, double expo);

// Turns device states into user commands. Construct once from a mapping; call update() every
// control tick. Never throws and never allocates in update().
class PadTeleop {
 public:
  // A teleop in the mapping's initial space at speed scale 1.
  explicit PadTeleop(GamepadMapping mapping);

  // The command for this tick. With neither device connected: halted and a zero twist (the
  // arm halts in the tick of an unplug; a replug resumes). NaN and infinite axis values count
  // as invalid and read as 0; values out of range (sticks and the 6-axis joystick [-1, 1],
  // triggers [0, 1], with 1e-9 of slack) count as invalid and are clamped. Both devices'
  // twists are summed; then the linear part's norm is clamped to max_linear_speed times the
  // speed scale and the angular part's to max_angular_speed times it, keeping the direction.
  // A button held when the pad (re)connects fires only after a release and a new press.
  const PadCommand& update(const GamepadState& pad, const SixAxisState& six);

  // Back to the initial space and speed scale 1, as if no button had been seen; the count of
  // invalid values is kept.
  void reset();
  // Replaces the mapping (the panel's dead zone, expo and speeds), keeping the space, the
  // speed scale and the buttons' state.
  void setMapping(const GamepadMapping& mapping) { mapping_ = mapping; }

  // The command of the last update (halted before the first).
  const PadCommand& command() const { return command_; }
  // The mapping in use.
  const GamepadMapping& mapping() const { return mapping_; }

 private:
  void applyActions(const GamepadState& pad);

  GamepadMapping mapping_;
  PadCommand command_;
  std::array<bool, kPadButtonCount> held_{};  // buttons held at the previous update
  bool pad_seen_ = false;  // the pad was connected at the previous update
};

// The command of a tick at which the pad may have just been plugged in, or back in
// (`pad_arrived`): the teleop first sees one neutral state, so that what stood in for the pad
// (the keyboard) or a button held while plugging it in does not fire as a press; then `pad`.
const PadCommand& updateWithReplug(PadTeleop* teleop, const GamepadState& pad,
                                   const SixAxisState& six, bool pad_arrived);

}  // namespace glissade
