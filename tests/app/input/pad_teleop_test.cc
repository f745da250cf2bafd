// The pad as a teleoperation device: shaping in closed form, speed limits as a property over
// random (and broken) device states, halting on unplug, press edges, no allocation per tick.
#include "input/pad_teleop.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>

#include "allocation_counter.h"  // every allocation of this program is counted

namespace glissade {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

GamepadState connectedPad() {
  GamepadState pad;
  pad.connected = true;
  return pad;
}

void setAxis(GamepadState* pad, PadAxis axis, double v) { pad->axes[static_cast<int>(axis)] = v; }
void setButton(GamepadState* pad, PadButton b, bool held) {
  pad->buttons[static_cast<int>(b)] = held;
}

// the default mapping without expo, so that outputs are linear past the dead zone
GamepadMapping linearMapping() {
  GamepadMapping m = defaultGamepadMapping();
  m.expo = 0.0;
  m.six_axis.expo = 0.0;
  return m;
}

TEST(PadTeleop, DeadZoneIsRadial) {
  PadTeleop teleop(linearMapping());  // dead zone 0.2
  const SixAxisState none;
  GamepadState pad = connectedPad();
  // a diagonal just inside the dead zone: still
  setAxis(&pad, PadAxis::kLeftX, 0.14);
  setAxis(&pad, PadAxis::kLeftY, -0.14);  // norm 0.198
  EXPECT_EQ(teleop.update(pad, none).V_W_user.norm(), 0.0);
  // a diagonal just outside moves, though each component alone lies inside the dead zone
  setAxis(&pad, PadAxis::kLeftX, 0.15);
  setAxis(&pad, PadAxis::kLeftY, -0.15);  // norm 0.212
  const PadCommand& c = teleop.update(pad, none);
  EXPECT_GT(c.V_W_user[0], 0.0);
  EXPECT_GT(c.V_W_user[1], 0.0);  // forward: +vy
  EXPECT_NEAR(c.V_W_user[0], c.V_W_user[1], 1e-15);
  const double m = std::hypot(0.15, 0.15);
  EXPECT_NEAR(c.V_W_user.head<3>().norm(), 0.15 * (m - 0.2) / 0.8, 1e-15);
  // a push near an axis keeps its direction (a per-axis dead zone would snap it to the axis)
  setAxis(&pad, PadAxis::kLeftX, 0.6);
  setAxis(&pad, PadAxis::kLeftY, 0.1);
  const PadCommand& near_axis = teleop.update(pad, none);
  EXPECT_NEAR(near_axis.V_W_user[1] / near_axis.V_W_user[0], -0.1 / 0.6, 1e-12);
}

TEST(PadTeleop, ShapingIsContinuousAtTheDeadZoneAndOneAtFullDeflection) {
  for (const double dz : {0.0, 0.1, 0.2, 0.5, 0.9}) {
    for (const double expo : {0.0, 0.3, 1.0}) {
      EXPECT_EQ(shapeMagnitude(dz, dz, expo), 0.0);
      EXPECT_LT(shapeMagnitude(dz + 1e-9, dz, expo), 1e-7);
      EXPECT_DOUBLE_EQ(shapeMagnitude(1.0, dz, expo), 1.0);
      // monotonic, within [0, 1]
      double previous = 0.0;
      for (int i = 0; i <= 1000; ++i) {
        const double y = shapeMagnitude(i / 1000.0, dz, expo);
        EXPECT_GE(y, previous);
        EXPECT_LE(y, 1.0);
        previous = y;
      }
    }
  }
  // full deflection in any direction, a square gate's corner included, has norm 1
  for (int i = 0; i < 16; ++i) {
    const double a = i * M_PI / 8;
    EXPECT_NEAR(shapeStick({std::cos(a), std::sin(a)}, 0.2, 0.3).norm(), 1.0, 1e-15);
  }
  EXPECT_NEAR(shapeStick({1.0, 1.0}, 0.2, 0.3).norm(), 1.0, 1e-15);
  EXPECT_NEAR(shapeStick({1.0, 1.0}, 0.2, 0.3).x(), std::sqrt(0.5), 1e-15);
  // triggers and single axes: scalar, sign kept
  EXPECT_EQ(shapeAxis(0.09, 0.1, 0.0), 0.0);
  EXPECT_NEAR(shapeAxis(-0.55, 0.1, 0.0), -0.5, 1e-15);
  EXPECT_DOUBLE_EQ(shapeAxis(1.0, 0.1, 0.3), 1.0);
  // through the teleop: full deflection is the maximum speed
  PadTeleop teleop(defaultGamepadMapping());
  GamepadState pad = connectedPad();
  setAxis(&pad, PadAxis::kLeftX, 1.0);
  EXPECT_DOUBLE_EQ(teleop.update(pad, SixAxisState{}).V_W_user[0], 0.15);
}

TEST(PadTeleop, ExpoFollowsItsClosedForm) {
  // r = (m - dz) / (1 - dz); out = (1 - e) r + e r^3
  EXPECT_NEAR(shapeMagnitude(0.6, 0.2, 0.0), 0.5, 1e-15);
  EXPECT_NEAR(shapeMagnitude(0.6, 0.2, 1.0), 0.125, 1e-15);
  EXPECT_NEAR(shapeMagnitude(0.6, 0.2, 0.5), 0.3125, 1e-15);
  EXPECT_NEAR(shapeMagnitude(0.5, 0.0, 0.3), 0.7 * 0.5 + 0.3 * 0.125, 1e-15);
  EXPECT_NEAR(shapeMagnitude(0.28, 0.2, 0.3), 0.7 * 0.1 + 0.3 * 0.001, 1e-15);
  // the stick's radial magnitude is what expo bends, not its components
  const Eigen::Vector2d s = shapeStick({0.36, 0.48}, 0.2, 0.5);  // norm 0.6
  EXPECT_NEAR(s.norm(), 0.3125, 1e-15);
  EXPECT_NEAR(s.y() / s.x(), 0.48 / 0.36, 1e-12);
}

// a random axis value: mostly valid, sometimes NaN, infinite or out of range
double randomValue(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u = unit(rng);
  if (u < 0.05) return kNaN;
  if (u < 0.08) return kInf;
  if (u < 0.11) return -kInf;
  if (u < 0.2) return std::uniform_real_distribution<double>(-5.0, 5.0)(rng);
  if (u < 0.3) return unit(rng) < 0.5 ? lo : hi;  // full deflection
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// what the teleop should read: NaN and infinities as 0, the rest clamped; counts the invalid
double expectedClean(double v, double lo, double hi, long* invalid) {
  if (!std::isfinite(v)) {
    ++*invalid;
    return 0.0;
  }
  if (v < lo || v > hi) ++*invalid;
  return std::min(hi, std::max(lo, v));
}

TEST(PadTeleop, SpeedLimitsHoldOverRandomAndBrokenStates) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const GamepadMapping mapping = defaultGamepadMapping();
  PadTeleop raw(mapping);    // sees the states as drawn
  PadTeleop clean(mapping);  // sees them cleaned by the test
  long expected_invalid = 0;
  int at_linear_limit = 0;
  for (int i = 0; i < 10000; ++i) {
    GamepadState pad;
    SixAxisState six;
    pad.connected = unit(rng) < 0.8;
    six.connected = unit(rng) < 0.5;
    for (int a = 0; a < kPadAxisCount; ++a) {
      pad.axes[a] = randomValue(rng, isTrigger(static_cast<PadAxis>(a)) ? 0.0 : -1.0, 1.0);
    }
    for (int b = 0; b < kPadButtonCount; ++b) pad.buttons[b] = unit(rng) < 0.15;
    for (int a = 0; a < kSixAxisCount; ++a) six.axes[a] = randomValue(rng, -1.0, 1.0);
    // the cleaned copy, and the count the teleop must report
    GamepadState pad_clean = pad;
    SixAxisState six_clean = six;
    long invalid = 0;
    for (int a = 0; a < kPadAxisCount; ++a) {
      pad_clean.axes[a] = expectedClean(pad.axes[a], isTrigger(static_cast<PadAxis>(a)) ? 0.0 : -1.0,
                                        1.0, &invalid);
    }
    if (!pad.connected) invalid = 0;
    long six_invalid = 0;
    for (int a = 0; a < kSixAxisCount; ++a) {
      six_clean.axes[a] = expectedClean(six.axes[a], -1.0, 1.0, &six_invalid);
    }
    if (six.connected) invalid += six_invalid;
    expected_invalid += invalid;

    const PadCommand& c = raw.update(pad, six);
    const PadCommand& reference = clean.update(pad_clean, six_clean);
    ASSERT_TRUE(c.V_W_user.allFinite()) << i;
    EXPECT_EQ(c.halted, !pad.connected && !six.connected) << i;
    if (c.halted) {
      EXPECT_EQ(c.V_W_user.norm(), 0.0) << i;
    }
    ASSERT_GE(c.speed_scale, 0.1) << i;
    ASSERT_LE(c.speed_scale, 2.0) << i;
    ASSERT_LE(c.V_W_user.head<3>().norm(), mapping.max_linear_speed * c.speed_scale * (1 + 1e-12)) << i;
    ASSERT_LE(c.V_W_user.tail<3>().norm(), mapping.max_angular_speed * c.speed_scale * (1 + 1e-12)) << i;
    if (c.space == CommandSpace::kTranslation) {
      EXPECT_EQ(c.V_W_user.tail<3>().norm(), 0.0) << i;
    }
    if (c.space == CommandSpace::kRotation) {
      EXPECT_EQ(c.V_W_user.head<3>().norm(), 0.0) << i;
    }
    // a broken value is read exactly as its cleaned version, and counted
    ASSERT_EQ(c.V_W_user, reference.V_W_user) << i;
    ASSERT_EQ(c.invalid_values, expected_invalid) << i;
    EXPECT_EQ(reference.invalid_values, 0) << i;
    if (std::abs(c.V_W_user.head<3>().norm() - mapping.max_linear_speed * c.speed_scale) < 1e-12) {
      ++at_linear_limit;
    }
  }
  // the sweep reached the clamp, so the bound above was tested, not vacuous
  EXPECT_GT(at_linear_limit, 100);
  EXPECT_GT(expected_invalid, 1000);
}

TEST(PadTeleop, BrokenValuesAreClampedAndCountedAndSlackIsNot) {
  PadTeleop teleop(linearMapping());
  GamepadState pad = connectedPad();
  setAxis(&pad, PadAxis::kLeftX, 1.0 + 1e-10);      // rounding: not counted
  setAxis(&pad, PadAxis::kLeftTrigger, -1e-10);
  const PadCommand& ok = teleop.update(pad, SixAxisState{});
  EXPECT_EQ(ok.invalid_values, 0);
  EXPECT_DOUBLE_EQ(ok.V_W_user[0], 0.15);
  setAxis(&pad, PadAxis::kLeftX, 3.0);               // clamped to 1
  setAxis(&pad, PadAxis::kRightX, kNaN);             // read as 0
  setAxis(&pad, PadAxis::kRightTrigger, -0.5);       // a trigger below 0: clamped to 0
  setAxis(&pad, PadAxis::kLeftTrigger, kInf);        // read as 0, not as full down
  const PadCommand& c = teleop.update(pad, SixAxisState{});
  EXPECT_EQ(c.invalid_values, 4);
  EXPECT_DOUBLE_EQ(c.V_W_user[0], 0.15);
  EXPECT_EQ(c.V_W_user[2], 0.0);
  EXPECT_EQ(c.V_W_user[3], 0.0);
  // counted so far, tick after tick
  EXPECT_EQ(teleop.update(pad, SixAxisState{}).invalid_values, 8);
}

TEST(PadTeleop, UnplugHaltsInTheSameUpdateAndReplugResumes) {
  PadTeleop teleop(defaultGamepadMapping());
  const SixAxisState none;
  GamepadState pad = connectedPad();
  setAxis(&pad, PadAxis::kLeftX, 1.0);
  setAxis(&pad, PadAxis::kRightY, -1.0);
  EXPECT_FALSE(teleop.update(pad, none).halted);
  EXPECT_GT(teleop.command().V_W_user.norm(), 0.1);
  // SDL may keep reporting the last values of a removed pad: they must not move the arm
  pad.connected = false;
  const PadCommand& c = teleop.update(pad, none);
  EXPECT_TRUE(c.halted);
  EXPECT_EQ(c.V_W_user.norm(), 0.0);
  pad.connected = true;
  EXPECT_FALSE(teleop.update(pad, none).halted);
  EXPECT_DOUBLE_EQ(teleop.command().V_W_user[0], 0.15);
  // a 6-axis joystick alone drives the arm too
  SixAxisState six;
  six.connected = true;
  six.axes[2] = -1.0;  // cap pulled up
  pad.connected = false;
  const PadCommand& lifted = teleop.update(pad, six);
  EXPECT_FALSE(lifted.halted);
  EXPECT_DOUBLE_EQ(lifted.V_W_user[2], 0.15);
  EXPECT_EQ(lifted.V_W_user[0], 0.0);
}

TEST(PadTeleop, ActionsFireOnceOnThePressEdge) {
  PadTeleop teleop(defaultGamepadMapping());
  const SixAxisState none;
  GamepadState pad = connectedPad();
  EXPECT_FALSE(teleop.update(pad, none).pause_pressed);
  int pauses = 0, resets = 0, modes = 0;
  // held for 5 ticks, released for 2, held again for 3
  for (int tick = 0; tick < 10; ++tick) {
    const bool held = tick < 5 || tick >= 7;
    setButton(&pad, PadButton::kStart, held);
    setButton(&pad, PadButton::kBack, held);
    setButton(&pad, PadButton::kX, held);
    const PadCommand& c = teleop.update(pad, none);
    pauses += c.pause_pressed;
    resets += c.reset_pressed;
    modes += c.next_mode_pressed;
    EXPECT_EQ(c.pause_pressed, tick == 0 || tick == 7) << tick;
    EXPECT_FALSE(c.toggle_space_pressed);
  }
  EXPECT_EQ(pauses, 2);
  EXPECT_EQ(resets, 2);
  EXPECT_EQ(modes, 2);
}

TEST(PadTeleop, AButtonHeldWhileThePadConnectsDoesNotFire) {
  PadTeleop teleop(defaultGamepadMapping());
  const SixAxisState none;
  GamepadState pad = connectedPad();
  setButton(&pad, PadButton::kStart, true);
  EXPECT_FALSE(teleop.update(pad, none).pause_pressed);  // first update: already held
  EXPECT_FALSE(teleop.update(pad, none).pause_pressed);
  pad.connected = false;
  teleop.update(pad, none);
  pad.connected = true;
  EXPECT_FALSE(teleop.update(pad, none).pause_pressed);  // replugged while held
  setButton(&pad, PadButton::kStart, false);
  EXPECT_FALSE(teleop.update(pad, none).pause_pressed);
  setButton(&pad, PadButton::kStart, true);
  EXPECT_TRUE(teleop.update(pad, none).pause_pressed);
}

TEST(PadTeleop, ToggleCyclesThreeSpacesAndEachMasksTheTwist) {
  PadTeleop teleop(defaultGamepadMapping());
  const SixAxisState none;
  GamepadState pad = connectedPad();
  setAxis(&pad, PadAxis::kLeftX, 1.0);
  setAxis(&pad, PadAxis::kRightX, 1.0);
  EXPECT_EQ(teleop.update(pad, none).space, CommandSpace::kBoth);
  const CommandSpace expected[] = {CommandSpace::kTranslation, CommandSpace::kRotation,
                                   CommandSpace::kBoth, CommandSpace::kTranslation};
  for (const CommandSpace space : expected) {
    setButton(&pad, PadButton::kY, true);
    const PadCommand& c = teleop.update(pad, none);
    EXPECT_TRUE(c.toggle_space_pressed);
    EXPECT_EQ(c.space, space);
    EXPECT_EQ(c.V_W_user[0], space == CommandSpace::kRotation ? 0.0 : 0.15);
    EXPECT_EQ(c.V_W_user[3], space == CommandSpace::kTranslation ? 0.0 : 0.6);
    setButton(&pad, PadButton::kY, false);
    EXPECT_EQ(teleop.update(pad, none).space, space);  // held state, no new toggle
  }
  // reset: back to the initial space
  teleop.reset();
  EXPECT_EQ(teleop.update(pad, none).space, CommandSpace::kBoth);
}

TEST(PadTeleop, SpeedScaleStepsWithinItsBounds) {
  PadTeleop teleop(defaultGamepadMapping());
  const SixAxisState none;
  GamepadState pad = connectedPad();
  setAxis(&pad, PadAxis::kLeftY, -1.0);
  EXPECT_DOUBLE_EQ(teleop.update(pad, none).speed_scale, 1.0);
  auto press = [&](PadButton b) {
    setButton(&pad, b, true);
    teleop.update(pad, none);
    setButton(&pad, b, false);
    return teleop.update(pad, none);
  };
  EXPECT_DOUBLE_EQ(press(PadButton::kDpadUp).speed_scale, 1.25);
  EXPECT_DOUBLE_EQ(teleop.command().V_W_user[1], 0.15 * 1.25);
  EXPECT_DOUBLE_EQ(press(PadButton::kDpadUp).speed_scale, 1.5625);
  for (int i = 0; i < 10; ++i) press(PadButton::kDpadUp);
  EXPECT_DOUBLE_EQ(teleop.command().speed_scale, 2.0);
  EXPECT_DOUBLE_EQ(teleop.command().V_W_user[1], 0.3);
  EXPECT_DOUBLE_EQ(press(PadButton::kDpadDown).speed_scale, 1.6);
  for (int i = 0; i < 30; ++i) press(PadButton::kDpadDown);
  EXPECT_DOUBLE_EQ(teleop.command().speed_scale, 0.1);
  EXPECT_NEAR(teleop.command().V_W_user[1], 0.015, 1e-15);
}

TEST(PadTeleop, BothDevicesAreSummedThenClampedKeepingDirection) {
  PadTeleop teleop(linearMapping());
  GamepadState pad = connectedPad();
  SixAxisState six;
  six.connected = true;
  // each device alone at 60 % along x: summed to 120 %, clamped to the limit
  setAxis(&pad, PadAxis::kLeftX, 0.2 + 0.8 * 0.6);
  six.axes[0] = 0.1 + 0.9 * 0.6;
  EXPECT_NEAR(teleop.update(pad, SixAxisState{}).V_W_user[0], 0.15 * 0.6, 1e-15);
  EXPECT_NEAR(teleop.update(GamepadState{}, six).V_W_user[0], 0.15 * 0.6, 1e-15);
  EXPECT_NEAR(teleop.update(pad, six).V_W_user[0], 0.15, 1e-15);
  // the pad along x, the joystick along y: the sum's direction is kept by the clamp
  six.axes[0] = 0.0;
  six.axes[1] = -1.0;  // cap pushed forward: +vy
  const PadCommand& c = teleop.update(pad, six);
  EXPECT_NEAR(c.V_W_user.head<3>().norm(), 0.15, 1e-15);
  EXPECT_NEAR(c.V_W_user[1] / c.V_W_user[0], 1.0 / 0.6, 1e-12);
  // a rotation and a translation are limited separately
  six.axes[3] = 1.0;
  setAxis(&pad, PadAxis::kRightX, 1.0);
  const PadCommand& both = teleop.update(pad, six);
  EXPECT_NEAR(both.V_W_user.head<3>().norm(), 0.15, 1e-15);
  EXPECT_NEAR(both.V_W_user[3], 0.6, 1e-15);
}

TEST(PadTeleop, ButtonSourcesGiveTheirScaleWhileHeld) {
  PadTeleop teleop(defaultGamepadMapping());
  GamepadState pad = connectedPad();
  setButton(&pad, PadButton::kRightShoulder, true);
  EXPECT_DOUBLE_EQ(teleop.update(pad, SixAxisState{}).V_W_user[5], 0.6);
  setButton(&pad, PadButton::kLeftShoulder, true);
  EXPECT_EQ(teleop.update(pad, SixAxisState{}).V_W_user[5], 0.0);
  setButton(&pad, PadButton::kRightShoulder, false);
  EXPECT_DOUBLE_EQ(teleop.update(pad, SixAxisState{}).V_W_user[5], -0.6);
}

TEST(PadTeleop, UpdateDoesNotAllocate) {
  PadTeleop teleop(defaultGamepadMapping());
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> value(-1.2, 1.2);
  GamepadState pad = connectedPad();
  SixAxisState six;
  six.connected = true;
  const long before = glissade::testing::allocations();
  for (int i = 0; i < 1000; ++i) {
    for (double& a : pad.axes) a = value(rng);
    for (double& a : six.axes) a = value(rng);
    pad.buttons[i % kPadButtonCount] = !pad.buttons[i % kPadButtonCount];
    pad.connected = i % 7 != 0;
    teleop.update(pad, six);
  }
  EXPECT_EQ(glissade::testing::allocations() - before, 0);
}

}  // namespace
}  // namespace glissade
