// Pad axis and button names: SDL's strings, in SDL's order, and nothing else parses.
#include "input/gamepad_state.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace glissade {
namespace {

TEST(GamepadState, EnumeratorsHaveSdlValues) {
  // SDL_GameControllerAxis and SDL_GameControllerButton (SDL 2.26), written out by value
  EXPECT_EQ(static_cast<int>(PadAxis::kLeftX), 0);
  EXPECT_EQ(static_cast<int>(PadAxis::kRightY), 3);
  EXPECT_EQ(static_cast<int>(PadAxis::kLeftTrigger), 4);
  EXPECT_EQ(static_cast<int>(PadAxis::kRightTrigger), 5);
  EXPECT_EQ(kPadAxisCount, 6);
  EXPECT_EQ(static_cast<int>(PadButton::kStart), 6);
  EXPECT_EQ(static_cast<int>(PadButton::kLeftShoulder), 9);
  EXPECT_EQ(static_cast<int>(PadButton::kDpadUp), 11);
  EXPECT_EQ(static_cast<int>(PadButton::kMisc1), 15);
  EXPECT_EQ(static_cast<int>(PadButton::kPaddle4), 19);
  EXPECT_EQ(static_cast<int>(PadButton::kTouchpad), 20);
  EXPECT_EQ(kPadButtonCount, 21);
  EXPECT_EQ(GamepadState{}.axes.size(), 6u);
  EXPECT_EQ(GamepadState{}.buttons.size(), 21u);
}

TEST(GamepadState, NamesAreSdlsStrings) {
  EXPECT_STREQ(toString(PadAxis::kLeftX), "leftx");
  EXPECT_STREQ(toString(PadAxis::kLeftTrigger), "lefttrigger");
  EXPECT_STREQ(toString(PadAxis::kRightTrigger), "righttrigger");
  EXPECT_STREQ(toString(PadButton::kA), "a");
  EXPECT_STREQ(toString(PadButton::kLeftStick), "leftstick");
  EXPECT_STREQ(toString(PadButton::kRightShoulder), "rightshoulder");
  EXPECT_STREQ(toString(PadButton::kDpadUp), "dpup");
  EXPECT_STREQ(toString(PadButton::kDpadRight), "dpright");
  EXPECT_STREQ(toString(PadButton::kMisc1), "misc1");
  EXPECT_STREQ(toString(PadButton::kPaddle3), "paddle3");
  EXPECT_STREQ(toString(PadButton::kTouchpad), "touchpad");
  EXPECT_STREQ(toString(PadAxis::kCount), "");
  EXPECT_STREQ(toString(PadButton::kCount), "");
}

TEST(GamepadState, EveryNameRoundTripsAndIsUnique) {
  std::set<std::string> names;
  for (int i = 0; i < kPadAxisCount; ++i) {
    PadAxis parsed = PadAxis::kCount;
    ASSERT_TRUE(parsePadAxis(toString(static_cast<PadAxis>(i)), &parsed)) << i;
    EXPECT_EQ(static_cast<int>(parsed), i);
    names.insert(toString(parsed));
  }
  for (int i = 0; i < kPadButtonCount; ++i) {
    PadButton parsed = PadButton::kCount;
    ASSERT_TRUE(parsePadButton(toString(static_cast<PadButton>(i)), &parsed)) << i;
    EXPECT_EQ(static_cast<int>(parsed), i);
    names.insert(toString(parsed));
  }
  // no axis shares a name with a button (the CSV header mixes them)
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kPadAxisCount + kPadButtonCount));
}

TEST(GamepadState, OtherNamesAreRejectedAndLeaveTheOutput) {
  PadAxis axis = PadAxis::kRightY;
  for (const char* bad : {"", "LeftX", "left_x", "triggerleft", "a", "leftx "}) {
    EXPECT_FALSE(parsePadAxis(bad, &axis)) << bad;
  }
  EXPECT_EQ(axis, PadAxis::kRightY);
  PadButton button = PadButton::kGuide;
  for (const char* bad : {"", "A", "dpad_up", "leftx", "paddle5", "select"}) {
    EXPECT_FALSE(parsePadButton(bad, &button)) << bad;
  }
  EXPECT_EQ(button, PadButton::kGuide);
}

TEST(GamepadState, TriggersAreTheOnlyOneSidedAxes) {
  for (int i = 0; i < kPadAxisCount; ++i) {
    const PadAxis a = static_cast<PadAxis>(i);
    EXPECT_EQ(isTrigger(a), a == PadAxis::kLeftTrigger || a == PadAxis::kRightTrigger);
  }
}

TEST(GamepadState, NameListsListEveryName) {
  EXPECT_EQ(padAxisNameList(), "leftx, lefty, rightx, righty, lefttrigger, righttrigger");
  EXPECT_EQ(padButtonNameList(),
            "a, b, x, y, back, guide, start, leftstick, rightstick, leftshoulder, rightshoulder, "
            "dpup, dpdown, dpleft, dpright, misc1, paddle1, paddle2, paddle3, paddle4, touchpad");
}

}  // namespace
}  // namespace glissade
