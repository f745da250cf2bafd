// The GUI's game controllers through SDL's virtual joystick driver (no display needed): hot-plug,
// axes and buttons as SDL reports them, and glissade's names for them being SDL's own.
#include "gui/gamepad_devices.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>

namespace glissade {
namespace {

class GamepadDevicesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // joystick events without a focused window (there is no window at all)
    SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
    ASSERT_EQ(SDL_Init(SDL_INIT_GAMECONTROLLER | SDL_INIT_JOYSTICK | SDL_INIT_EVENTS), 0)
        << SDL_GetError();
    devices_ = std::make_unique<GamepadDevices>();
  }

  void TearDown() override {
    devices_.reset();  // closes its devices before SDL goes
    SDL_Quit();
  }

  // Pumps SDL's queue a few times, handing every event to the devices; returns how many
  // handleEvent() calls reported a controller coming or going.
  int pump() {
    int changes = 0;
    for (int round = 0; round < 5; ++round) {
      SDL_Event event;
      while (SDL_PollEvent(&event) != 0) {
        if (devices_->handleEvent(event)) ++changes;
      }
      SDL_Delay(1);
    }
    return changes;
  }

  // Attaches the virtual controller and pumps its arrival: it must become the pad.
  void attach() {
    std::string error;
    ASSERT_TRUE(devices_->attachVirtual(&error)) << error;
    EXPECT_TRUE(devices_->virtualAttached());
    EXPECT_EQ(pump(), 1);
    ASSERT_TRUE(devices_->padConnected());
  }

  std::unique_ptr<GamepadDevices> devices_;
};

// A random controller state: sticks in [-1, 1], triggers in [0, 1], buttons up or down.
GamepadState randomState(std::mt19937* rng) {
  std::uniform_real_distribution<double> stick(-1.0, 1.0);
  std::uniform_real_distribution<double> trigger(0.0, 1.0);
  std::bernoulli_distribution pressed(0.5);
  GamepadState state;
  state.connected = true;
  for (int a = 0; a < kPadAxisCount; ++a) {
    state.axes[a] = isTrigger(static_cast<PadAxis>(a)) ? trigger(*rng) : stick(*rng);
  }
  for (int b = 0; b < kPadButtonCount; ++b) state.buttons[b] = pressed(*rng);
  return state;
}

// What expectSame() compares.
enum class Compare { kSticksAndButtons, kTriggers, kTouchpad, kAll };

// Expects `read` to be `set` as SDL's 16-bit axes can carry it: sticks within one step of
// 1/32767, triggers (remapped by SDL from the joystick's full range) within two.
void expectSame(const GamepadState& set, const GamepadState& read, Compare what,
                const std::string& label) {
  EXPECT_TRUE(read.connected) << label;
  const bool all = what == Compare::kAll;
  for (int a = 0; a < kPadAxisCount; ++a) {
    const PadAxis axis = static_cast<PadAxis>(a);
    if (isTrigger(axis)) {
      EXPECT_GE(read.axes[a], 0.0) << label << " " << toString(axis);
      EXPECT_LE(read.axes[a], 1.0) << label << " " << toString(axis);
      if (all || what == Compare::kTriggers) {
        EXPECT_NEAR(read.axes[a], set.axes[a], 2.0 / 32767.0) << label << " " << toString(axis);
      }
    } else if (all || what == Compare::kSticksAndButtons) {
      EXPECT_NEAR(read.axes[a], set.axes[a], 1.0 / 32767.0 + 1e-12)
          << label << " " << toString(axis);
    }
  }
  for (int b = 0; b < kPadButtonCount; ++b) {
    const PadButton button = static_cast<PadButton>(b);
    const bool touchpad = button == PadButton::kTouchpad;
    if (all || (touchpad ? what == Compare::kTouchpad : what == Compare::kSticksAndButtons)) {
      EXPECT_EQ(read.buttons[b], set.buttons[b]) << label << " " << toString(button);
    }
  }
}

TEST_F(GamepadDevicesTest, NoControllerReadsDisconnected) {
  devices_->openPresent();
  pump();
  EXPECT_FALSE(devices_->padConnected());
  EXPECT_EQ(devices_->padName(), "");
  const GamepadState state = devices_->padState();
  EXPECT_FALSE(state.connected);
  for (double a : state.axes) EXPECT_EQ(a, 0.0);
  for (bool b : state.buttons) EXPECT_FALSE(b);
  EXPECT_FALSE(devices_->sixAxisState().connected);
}

TEST_F(GamepadDevicesTest, AttachedVirtualControllerBecomesThePad) {
  ASSERT_NO_FATAL_FAILURE(attach());
  EXPECT_NE(devices_->padName().find("virtual"), std::string::npos) << devices_->padName();
  EXPECT_TRUE(devices_->padState().connected);
  // a game controller is not taken for a 6-axis joystick
  EXPECT_FALSE(devices_->sixAxisState().connected);
  // attaching twice keeps the one controller
  std::string error;
  EXPECT_TRUE(devices_->attachVirtual(&error)) << error;
  EXPECT_EQ(SDL_NumJoysticks(), 1);
}

TEST_F(GamepadDevicesTest, VirtualControllerAtRestReadsZero) {
  ASSERT_NO_FATAL_FAILURE(attach());
  pump();
  expectSame(GamepadState{}, devices_->padState(), Compare::kAll, "at rest");
}

TEST_F(GamepadDevicesTest, SticksAndButtonsSetOnTheVirtualControllerReadBack) {
  ASSERT_NO_FATAL_FAILURE(attach());
  std::mt19937 rng(42);
  for (int i = 0; i < 8; ++i) {
    const GamepadState state = randomState(&rng);
    devices_->setVirtual(state);
    pump();
    expectSame(state, devices_->padState(), Compare::kSticksAndButtons,
               "state " + std::to_string(i));
  }
  // the extremes
  GamepadState full;
  full.axes.fill(1.0);
  full.buttons.fill(true);
  devices_->setVirtual(full);
  pump();
  expectSame(full, devices_->padState(), Compare::kSticksAndButtons, "full");
  GamepadState low;
  low.axes.fill(-1.0);
  devices_->setVirtual(low);  // triggers clamp to released
  pump();
  expectSame(low, devices_->padState(), Compare::kSticksAndButtons, "low");
}

TEST_F(GamepadDevicesTest, TriggersSetOnTheVirtualControllerReadBack) {
  // the virtual gamepad script drives vz with the triggers (assets/input/default.yaml): a
  // released trigger must read 0 and a full one 1, as on a real controller
  ASSERT_NO_FATAL_FAILURE(attach());
  std::mt19937 rng(42);
  for (int i = 0; i < 8; ++i) {
    const GamepadState state = randomState(&rng);
    devices_->setVirtual(state);
    pump();
    expectSame(state, devices_->padState(), Compare::kTriggers, "state " + std::to_string(i));
  }
  for (double t : {0.0, 0.25, 0.5, 1.0, 0.0}) {
    GamepadState state;
    state.axes[static_cast<int>(PadAxis::kLeftTrigger)] = t;
    state.axes[static_cast<int>(PadAxis::kRightTrigger)] = 1.0 - t;
    devices_->setVirtual(state);
    pump();
    expectSame(state, devices_->padState(), Compare::kTriggers, "t = " + std::to_string(t));
  }
}

TEST_F(GamepadDevicesTest, TouchpadButtonSetOnTheVirtualControllerReadsBack) {
  // "touchpad" is a button name scripts and mappings accept (assets/input/README.md)
  ASSERT_NO_FATAL_FAILURE(attach());
  for (bool pressed : {true, false, true}) {
    GamepadState state;
    state.buttons[static_cast<int>(PadButton::kTouchpad)] = pressed;
    devices_->setVirtual(state);
    pump();
    expectSame(state, devices_->padState(), Compare::kTouchpad,
               pressed ? "pressed" : "released");
  }
}

TEST_F(GamepadDevicesTest, DetachAndReattach) {
  ASSERT_NO_FATAL_FAILURE(attach());
  devices_->detachVirtual();
  EXPECT_FALSE(devices_->virtualAttached());
  EXPECT_EQ(pump(), 1);
  EXPECT_FALSE(devices_->padConnected());
  EXPECT_FALSE(devices_->padState().connected);
  EXPECT_EQ(devices_->padName(), "");
  EXPECT_EQ(SDL_NumJoysticks(), 0);
  // detaching again does nothing
  devices_->detachVirtual();
  EXPECT_EQ(pump(), 0);

  // a second controller arrives as the first did, and works
  ASSERT_NO_FATAL_FAILURE(attach());
  EXPECT_NE(devices_->padName().find("virtual"), std::string::npos) << devices_->padName();
  std::mt19937 rng(7);
  const GamepadState state = randomState(&rng);
  devices_->setVirtual(state);
  pump();
  expectSame(state, devices_->padState(), Compare::kSticksAndButtons, "after reattach");
  devices_->detachVirtual();
  pump();
  EXPECT_FALSE(devices_->padConnected());
}

TEST_F(GamepadDevicesTest, SetVirtualWithoutAControllerIsHarmless) {
  GamepadState state;
  state.axes.fill(0.5);
  devices_->setVirtual(state);
  pump();
  EXPECT_FALSE(devices_->padConnected());
}

TEST(GamepadNames, AreSdlsStringsForEveryIndex) {
  ASSERT_EQ(kPadAxisCount, SDL_CONTROLLER_AXIS_MAX);
  ASSERT_EQ(kPadButtonCount, SDL_CONTROLLER_BUTTON_MAX);
  for (int a = 0; a < SDL_CONTROLLER_AXIS_MAX; ++a) {
    const char* sdl = SDL_GameControllerGetStringForAxis(static_cast<SDL_GameControllerAxis>(a));
    ASSERT_NE(sdl, nullptr) << a;
    EXPECT_STREQ(toString(static_cast<PadAxis>(a)), sdl) << a;
    EXPECT_EQ(SDL_GameControllerGetAxisFromString(toString(static_cast<PadAxis>(a))), a) << a;
  }
  for (int b = 0; b < SDL_CONTROLLER_BUTTON_MAX; ++b) {
    const char* sdl =
        SDL_GameControllerGetStringForButton(static_cast<SDL_GameControllerButton>(b));
    ASSERT_NE(sdl, nullptr) << b;
    EXPECT_STREQ(toString(static_cast<PadButton>(b)), sdl) << b;
    EXPECT_EQ(SDL_GameControllerGetButtonFromString(toString(static_cast<PadButton>(b))), b) << b;
  }
  // the triggers are SDL's triggers
  EXPECT_TRUE(isTrigger(static_cast<PadAxis>(SDL_CONTROLLER_AXIS_TRIGGERLEFT)));
  EXPECT_TRUE(isTrigger(static_cast<PadAxis>(SDL_CONTROLLER_AXIS_TRIGGERRIGHT)));
  EXPECT_FALSE(isTrigger(static_cast<PadAxis>(SDL_CONTROLLER_AXIS_LEFTX)));
  EXPECT_FALSE(isTrigger(static_cast<PadAxis>(SDL_CONTROLLER_AXIS_RIGHTY)));
}

TEST(ScaleAxis, MapsSdlsRangeOntoTheUnitRange) {
  EXPECT_EQ(scaleAxis(-32768, false), -1.0);
  EXPECT_EQ(scaleAxis(-32767, false), -1.0);
  EXPECT_EQ(scaleAxis(32767, false), 1.0);
  EXPECT_EQ(scaleAxis(0, false), 0.0);
  EXPECT_NEAR(scaleAxis(16384, false), 0.5, 1.0 / 32767.0);
  EXPECT_EQ(scaleAxis(32767, true), 1.0);
  EXPECT_EQ(scaleAxis(0, true), 0.0);
  // every value: sticks within [-1, 1] and monotonic, triggers never negative
  double previous = -2.0;
  for (int v = -32768; v <= 32767; ++v) {
    const double stick = scaleAxis(static_cast<Sint16>(v), false);
    const double trigger = scaleAxis(static_cast<Sint16>(v), true);
    ASSERT_GE(stick, -1.0) << v;
    ASSERT_LE(stick, 1.0) << v;
    ASSERT_GE(stick, previous) << v;
    ASSERT_GE(trigger, 0.0) << v;
    ASSERT_LE(trigger, 1.0) << v;
    if (v >= 0) {
      ASSERT_EQ(trigger, stick) << v;
    }
    previous = stick;
  }
}

}  // namespace
}  // namespace glissade
