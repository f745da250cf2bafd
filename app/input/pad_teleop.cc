#include "input/pad_teleop.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace glissade {
namespace {

// values this close outside their range are rounding, not faults
constexpr double kRangeSlack = 1e-9;

// v within [lo, hi]; a non-finite value reads as 0 and, like an out-of-range one, is counted
double sanitize(double v, double lo, double hi, long* invalid) {
  if (!std::isfinite(v)) {
    ++*invalid;
    return 0.0;
  }
  if (v < lo - kRangeSlack || v > hi + kRangeSlack) ++*invalid;
  return std::clamp(v, lo, hi);
}

// scales v so that its norm is at most `limit`, keeping its direction
void clampNorm(Eigen::Ref<Eigen::Vector3d> v, double limit) {
  const double norm = v.norm();
  if (norm > limit) v *= limit / norm;
}

bool pressed(const std::optional<PadButton>& button, const GamepadState& pad,
             const std::array<bool, kPadButtonCount>& held) {
  if (!button) return false;
  const int i = static_cast<int>(*button);
  return pad.buttons[i] && !held[i];
}

CommandSpace nextSpace(CommandSpace space) {
  switch (space) {
    case CommandSpace::kTranslation:
      return CommandSpace::kRotation;
    case CommandSpace::kRotation:
      return CommandSpace::kBoth;
    case CommandSpace::kBoth:
      return CommandSpace::kTranslation;
  }
  return CommandSpace::kBoth;
}

}  // namespace

double shapeMagnitude(double m, double dead_zone, double expo) {
  if (!(m > dead_zone)) return 0.0;
  const double r = std::min(1.0, (m - dead_zone) / (1.0 - dead_zone));
  return (1.0 - expo) * r + expo * r * r * r;
}

Eigen::Vector2d shapeStick(const Eigen::Vector2d& xy, double dead_zone, double expo) {
  const double norm = xy.norm();
  const double shaped = shapeMagnitude(norm, dead_zone, expo);
  if (shaped == 0.0) return Eigen::Vector2d::Zero();
  return xy * (shaped / norm);
}

double shapeAxis(double v, double dead_zone, double expo) {
  const double shaped = shapeMagnitude(std::abs(v), dead_zone, expo);
  return v < 0.0 ? -shaped : shaped;
}

PadTeleop::PadTeleop(GamepadMapping mapping) : mapping_(std::move(mapping)) { reset(); }

void PadTeleop::reset() {
  command_.space = mapping_.initial_space;
  command_.speed_scale = 1.0;
  held_.fill(false);
  pad_seen_ = false;
}

void PadTeleop::applyActions(const GamepadState& pad) {
  const PadActions& a = mapping_.actions;
  // a pad that has just (re)connected reports what is held, not what was pressed
  if (pad_seen_) {
    command_.toggle_space_pressed = pressed(a.toggle_space, pad, held_);
    command_.next_mode_pressed = pressed(a.next_mode, pad, held_);
    command_.reset_pressed = pressed(a.reset, pad, held_);
    command_.pause_pressed = pressed(a.pause, pad, held_);
    if (command_.toggle_space_pressed) command_.space = nextSpace(command_.space);
    if (pressed(a.slower, pad, held_)) command_.speed_scale /= mapping_.speed_step;
    if (pressed(a.faster, pad, held_)) command_.speed_scale *= mapping_.speed_step;
    command_.speed_scale =
        std::clamp(command_.speed_scale, mapping_.min_speed_scale, mapping_.max_speed_scale);
  }
  held_ = pad.buttons;
  pad_seen_ = true;
}

const PadCommand& PadTeleop::update(const GamepadState& pad, const SixAxisState& six) {
  PadCommand& c = command_;
  c.toggle_space_pressed = c.next_mode_pressed = c.reset_pressed = c.pause_pressed = false;
  c.V_W_user.setZero();

  // no device: hold still
  c.halted = !pad.connected && !six.connected;
  if (!pad.connected) {
    held_.fill(false);
    pad_seen_ = false;
  }
  if (c.halted) return c;

  // the fraction of the maximum speed each component asks for
  Eigen::Matrix<double, 6, 1> u = Eigen::Matrix<double, 6, 1>::Zero();
  if (pad.connected) {
    applyActions(pad);
    // valid, shaped axes: sticks radially, triggers one by one
    std::array<double, kPadAxisCount> a{};
    for (int i = 0; i < kPadAxisCount; ++i) {
      const double lo = isTrigger(static_cast<PadAxis>(i)) ? 0.0 : -1.0;
      a[i] = sanitize(pad.axes[i], lo, 1.0, &c.invalid_values);
    }
    for (const auto& [x, y] : {std::pair{PadAxis::kLeftX, PadAxis::kLeftY},
                              std::pair{PadAxis::kRightX, PadAxis::kRightY}}) {
      const Eigen::Vector2d s = shapeStick(
          {a[static_cast<int>(x)], a[static_cast<int>(y)]}, mapping_.dead_zone, mapping_.expo);
      a[static_cast<int>(x)] = s.x();
      a[static_cast<int>(y)] = s.y();
    }
    for (const PadAxis t : {PadAxis::kLeftTrigger, PadAxis::kRightTrigger}) {
      double& v = a[static_cast<int>(t)];
      v = shapeAxis(v, mapping_.trigger_dead_zone, mapping_.expo);
    }
    // sum the sources of each component
    for (int k = 0; k < kTwistComponentCount; ++k) {
      for (const PadSource& s : mapping_.twist[k]) {
        const double input = s.kind == PadSource::Kind::kAxis
                                 ? a[static_cast<int>(s.axis)]
                                 : (pad.buttons[static_cast<int>(s.button)] ? 1.0 : 0.0);
        u[k] += s.scale * input;
      }
    }
  }
  if (six.connected) {
    // the 6-axis joystick adds its own shaped axes
    const SixAxisMapping& m = mapping_.six_axis;
    std::array<double, kSixAxisCount> a{};
    for (int i = 0; i < kSixAxisCount; ++i) {
      a[i] = shapeAxis(sanitize(six.axes[i], -1.0, 1.0, &c.invalid_values), m.dead_zone, m.expo);
    }
    for (int k = 0; k < kTwistComponentCount; ++k) {
      for (const SixAxisSource& s : m.twist[k]) u[k] += s.scale * a[s.axis];
    }
  }

  // to speeds, within the space and the speed limits
  const double max_linear = mapping_.max_linear_speed * c.speed_scale;
  const double max_angular = mapping_.max_angular_speed * c.speed_scale;
  c.V_W_user.head<3>() = u.head<3>() * max_linear;
  c.V_W_user.tail<3>() = u.tail<3>() * max_angular;
  if (c.space == CommandSpace::kTranslation) c.V_W_user.tail<3>().setZero();
  if (c.space == CommandSpace::kRotation) c.V_W_user.head<3>().setZero();
  clampNorm(c.V_W_user.head<3>(), max_linear);
  clampNorm(c.V_W_user.tail<3>(), max_angular);
  return c;
}

const PadCommand& updateWithReplug(PadTeleop* teleop, const GamepadState& pad,
                                   const SixAxisState& six, bool pad_arrived) {
  if (pad_arrived) teleop->update(GamepadState{}, six);
  return teleop->update(pad, six);
}

}  // namespace glissade
