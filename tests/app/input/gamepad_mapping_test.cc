// Mapping files: the shipped default equals the built-in one; every mistake names file, line,
// field and value.
#include "input/gamepad_mapping.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "glissade/io/input_error.h"
#include "test_directory.h"

namespace glissade {
namespace {

using glissade::testing::testDirectory;

std::string writeYaml(const std::string& text) {
  const std::string path = testDirectory() + "/pad.yaml";
  std::ofstream(path) << text;
  return path;
}

// the error's text from the file name on ("" if none)
std::string mappingError(const std::string& text) {
  try {
    loadGamepadMapping(writeYaml(text));
  } catch (const InputError& e) {
    const std::string what = e.what();
    return what.substr(what.find("pad.yaml"));
  }
  return "";
}

TEST(GamepadMapping, ShippedDefaultFileEqualsTheBuiltInMapping) {
  const GamepadMapping loaded =
      loadGamepadMapping(std::string(GLISSADE_TEST_ASSET_DIR) + "/input/default.yaml");
  const GamepadMapping builtin = defaultGamepadMapping();
  // field by field first, for a readable failure
  for (int k = 0; k < kTwistComponentCount; ++k) {
    EXPECT_EQ(loaded.twist[k], builtin.twist[k]) << twistComponentName(k);
    EXPECT_EQ(loaded.six_axis.twist[k], builtin.six_axis.twist[k]) << twistComponentName(k);
  }
  EXPECT_EQ(loaded.actions, builtin.actions);
  EXPECT_TRUE(loaded == builtin);
}

TEST(GamepadMapping, DefaultDrivesEveryComponentAndEveryAction) {
  const GamepadMapping m = defaultGamepadMapping();
  for (int k = 0; k < kTwistComponentCount; ++k) {
    EXPECT_FALSE(m.twist[k].empty()) << twistComponentName(k);
    EXPECT_FALSE(m.six_axis.twist[k].empty()) << twistComponentName(k);
  }
  // SDL's y points down: pushing the left stick forward (lefty < 0) moves away (+vy)
  ASSERT_EQ(m.twist[1].size(), 1u);
  EXPECT_EQ(m.twist[1][0].axis, PadAxis::kLeftY);
  EXPECT_EQ(m.twist[1][0].scale, -1.0);
  EXPECT_DOUBLE_EQ(m.max_linear_speed, 0.15);
  EXPECT_DOUBLE_EQ(m.max_angular_speed, 0.6);
  EXPECT_EQ(m.actions.toggle_space, PadButton::kY);
  EXPECT_EQ(m.actions.next_mode, PadButton::kX);
  EXPECT_EQ(m.actions.reset, PadButton::kBack);
  EXPECT_EQ(m.actions.pause, PadButton::kStart);
  EXPECT_EQ(m.actions.slower, PadButton::kDpadDown);
  EXPECT_EQ(m.actions.faster, PadButton::kDpadUp);
  // no button both drives the twist and fires an action
  for (const auto& sources : m.twist) {
    for (const PadSource& s : sources) {
      if (s.kind != PadSource::Kind::kButton) continue;
      for (const auto& action : {m.actions.toggle_space, m.actions.next_mode, m.actions.reset,
                                 m.actions.pause, m.actions.slower, m.actions.faster}) {
        EXPECT_NE(action, s.button) << toString(s.button);
      }
    }
  }
}

TEST(GamepadMapping, FieldsGivenReplaceTheDefaultsAndOthersStay) {
  const GamepadMapping m = loadGamepadMapping(writeYaml(
      "max_linear_speed: 0.3\n"
      "expo: 0\n"
      "initial_space: translation\n"
      "twist:\n"
      "  vx: [{axis: rightx, scale: -0.5}, {button: b}]\n"
      "  vz: []\n"
      "actions: {pause: none, reset: guide}\n"
      "six_axis: {dead_zone: 0.05, twist: {wz: [{axis: 3, scale: 0.25}]}}\n"
      "speed_scale: {max: 3}\n"));
  const GamepadMapping d = defaultGamepadMapping();
  EXPECT_DOUBLE_EQ(m.max_linear_speed, 0.3);
  EXPECT_DOUBLE_EQ(m.max_angular_speed, d.max_angular_speed);
  EXPECT_DOUBLE_EQ(m.expo, 0.0);
  EXPECT_EQ(m.initial_space, CommandSpace::kTranslation);
  ASSERT_EQ(m.twist[0].size(), 2u);
  EXPECT_EQ(m.twist[0][0].kind, PadSource::Kind::kAxis);
  EXPECT_EQ(m.twist[0][0].axis, PadAxis::kRightX);
  EXPECT_DOUBLE_EQ(m.twist[0][0].scale, -0.5);
  EXPECT_EQ(m.twist[0][1].kind, PadSource::Kind::kButton);
  EXPECT_EQ(m.twist[0][1].button, PadButton::kB);
  EXPECT_DOUBLE_EQ(m.twist[0][1].scale, 1.0);
  EXPECT_EQ(m.twist[1], d.twist[1]);
  EXPECT_TRUE(m.twist[2].empty());
  EXPECT_FALSE(m.actions.pause.has_value());
  EXPECT_EQ(m.actions.reset, PadButton::kGuide);
  EXPECT_EQ(m.actions.toggle_space, d.actions.toggle_space);
  EXPECT_DOUBLE_EQ(m.six_axis.dead_zone, 0.05);
  EXPECT_DOUBLE_EQ(m.six_axis.expo, d.six_axis.expo);
  EXPECT_EQ(m.six_axis.twist[5], (std::vector<SixAxisSource>{{3, 0.25}}));
  EXPECT_EQ(m.six_axis.twist[0], d.six_axis.twist[0]);
  EXPECT_DOUBLE_EQ(m.max_speed_scale, 3.0);
  EXPECT_DOUBLE_EQ(m.min_speed_scale, d.min_speed_scale);
  // an empty file is the default
  EXPECT_TRUE(loadGamepadMapping(writeYaml("{}\n")) == d);
}

TEST(GamepadMapping, MistakesNameFileLineFieldAndValue) {
  EXPECT_EQ(mappingError("expo: 0.2\ndeadzone: 0.1\n"),
            "pad.yaml:2: deadzone: deadzone: expected one of the known fields (twist, dead_zone, "
            "trigger_dead_zone, expo, max_linear_speed, max_angular_speed, initial_space, "
            "speed_scale, actions, six_axis)");
  EXPECT_EQ(mappingError("twist:\n  vx: [{axis: leftz}]\n"),
            "pad.yaml:2: twist.vx[0].axis: leftz: expected an axis (leftx, lefty, rightx, righty, "
            "lefttrigger, righttrigger)");
  EXPECT_EQ(mappingError("twist:\n  vw: []\n"),
            "pad.yaml:2: twist.vw: vw: expected one of the known fields (vx, vy, vz, wx, wy, wz)");
  EXPECT_EQ(mappingError("twist:\n  wz:\n    - {button: rb, scale: 1}\n"),
            "pad.yaml:3: twist.wz[0].button: rb: expected a button (a, b, x, y, back, guide, start, "
            "leftstick, rightstick, leftshoulder, rightshoulder, dpup, dpdown, dpleft, dpright, "
            "misc1, paddle1, paddle2, paddle3, paddle4, touchpad)");
  EXPECT_EQ(mappingError("twist:\n  vx:\n    - {axis: leftx, button: a}\n"),
            "pad.yaml:3: twist.vx[0]: (a mapping): expected exactly one of axis or button");
  EXPECT_EQ(mappingError("twist:\n  vx: [{axis: leftx, scale: 2}]\n"),
            "pad.yaml:2: twist.vx[0].scale: 2: expected a scale in [-1, 1]");
  EXPECT_EQ(mappingError("twist:\n  vx: {axis: leftx}\n"),
            "pad.yaml:2: twist.vx: (a mapping): expected a list of sources ([] for none)");
  EXPECT_EQ(mappingError("twist:\n  vx: [{axis: leftx, sign: 1}]\n"),
            "pad.yaml:2: twist.vx[0].sign: sign: expected one of the known fields (axis, button, scale)");
  EXPECT_EQ(mappingError("dead_zone: 1\n"), "pad.yaml:1: dead_zone: 1: expected a dead zone in [0, 0.9]");
  EXPECT_EQ(mappingError("expo: -0.1\n"), "pad.yaml:1: expo: -0.1: expected an expo in [0, 1]");
  EXPECT_EQ(mappingError("expo: .nan\n"), "pad.yaml:1: expo: .nan: expected a number");
  EXPECT_EQ(mappingError("max_linear_speed: 0\n"),
            "pad.yaml:1: max_linear_speed: 0: expected a speed in (0, 2] m/s");
  EXPECT_EQ(mappingError("\nmax_angular_speed: 7\n"),
            "pad.yaml:2: max_angular_speed: 7: expected an angular speed in (0, 6] rad/s");
  EXPECT_EQ(mappingError("initial_space: all\n"),
            "pad.yaml:1: initial_space: all: expected translation, rotation or both");
  EXPECT_EQ(mappingError("speed_scale: {step: 1}\n"), "pad.yaml:1: speed_scale.step: 1: expected a factor in (1, 4]");
  EXPECT_EQ(mappingError("speed_scale: {min: 1.5}\n"), "pad.yaml:1: speed_scale.min: 1.5: expected a scale in (0, 1]");
  EXPECT_EQ(mappingError("actions:\n  pause: select\n"),
            "pad.yaml:2: actions.pause: select: expected a button (a, b, x, y, back, guide, start, "
            "leftstick, rightstick, leftshoulder, rightshoulder, dpup, dpdown, dpleft, dpright, "
            "misc1, paddle1, paddle2, paddle3, paddle4, touchpad) or none");
  EXPECT_EQ(mappingError("actions:\n  jump: a\n"),
            "pad.yaml:2: actions.jump: jump: expected one of the known fields (toggle_space, "
            "next_mode, reset, pause, slower, faster)");
  EXPECT_EQ(mappingError("six_axis:\n  twist:\n    vx: [{axis: 6}]\n"),
            "pad.yaml:3: six_axis.twist.vx[0].axis: 6: expected an axis index 0 to 5");
  EXPECT_EQ(mappingError("six_axis:\n  twist:\n    vx: [{axis: leftx}]\n"),
            "pad.yaml:3: six_axis.twist.vx[0].axis: leftx: expected an integer");
  EXPECT_EQ(mappingError("six_axis: {deadzone: 0.1}\n"),
            "pad.yaml:1: six_axis.deadzone: deadzone: expected one of the known fields (dead_zone, "
            "expo, twist)");
  // a key without a value is a mistake, not "keep the default"
  EXPECT_EQ(mappingError("dead_zone:\n"), "pad.yaml:1: dead_zone: (missing): expected a value");
  EXPECT_EQ(mappingError("actions:\n  pause:\n"), "pad.yaml:2: actions.pause: (missing): expected a value");
  EXPECT_EQ(mappingError("twist: [1, 2]\n"),
            "pad.yaml:1: twist: (a sequence): expected a mapping of twist components (vx, vy, vz, "
            "wx, wy, wz)");
}

TEST(GamepadMapping, MissingFileIsAnInputError) {
  const std::string path = testDirectory() + "/absent.yaml";
  try {
    loadGamepadMapping(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": file: " + path + ": expected a readable YAML file");
  }
}

TEST(GamepadMapping, SpaceNamesRoundTrip) {
  for (CommandSpace s : {CommandSpace::kTranslation, CommandSpace::kRotation, CommandSpace::kBoth}) {
    CommandSpace parsed = CommandSpace::kBoth;
    ASSERT_TRUE(parseCommandSpace(toString(s), &parsed));
    EXPECT_EQ(parsed, s);
  }
  CommandSpace untouched = CommandSpace::kRotation;
  EXPECT_FALSE(parseCommandSpace("Both", &untouched));
  EXPECT_EQ(untouched, CommandSpace::kRotation);
  EXPECT_STREQ(twistComponentName(0), "vx");
  EXPECT_STREQ(twistComponentName(5), "wz");
  EXPECT_STREQ(twistComponentName(6), "");
}

}  // namespace
}  // namespace glissade
