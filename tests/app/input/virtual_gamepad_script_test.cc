// Virtual gamepad CSV scripts: rows held until the next, rest before the first, and every
// mistake named by file, line, column and value.
#include "input/virtual_gamepad_script.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "glissade/io/input_error.h"
#include "test_directory.h"

namespace glissade {
namespace {

using glissade::testing::testDirectory;

std::string writeCsv(const std::string& text) {
  const std::string path = testDirectory() + "/pad.csv";
  std::ofstream(path) << text;
  return path;
}

// the error's text from the file name on ("" if none)
std::string scriptError(const std::string& text) {
  try {
    VirtualGamepadScript::load(writeCsv(text));
  } catch (const InputError& e) {
    const std::string what = e.what();
    return what.substr(what.find("pad.csv"));
  }
  return "";
}

const std::string kColumns =
    "t first, then any of leftx, lefty, rightx, righty, lefttrigger, righttrigger, a, b, x, y, "
    "back, guide, start, leftstick, rightstick, leftshoulder, rightshoulder, dpup, dpdown, "
    "dpleft, dpright, misc1, paddle1, paddle2, paddle3, paddle4, touchpad, connected, each at "
    "most once";

TEST(VirtualGamepadScript, RowsHoldUntilTheNextAndRestComesFirst) {
  const VirtualGamepadScript s = VirtualGamepadScript::load(writeCsv(
      "# a test script\n"
      "\n"
      "t, righttrigger, a, lefty, connected\n"
      "0.5, 0.25, 1, -1, 1\n"
      "   # indented comment\n"
      "1.0, 1, 0, 0.5, 0\n"
      "2.0, 0, 0, 0, 1\n"));
  // before the first row: connected, at rest
  const GamepadState before = s.at(0.0);
  EXPECT_TRUE(before.connected);
  for (double a : before.axes) EXPECT_EQ(a, 0.0);
  for (bool b : before.buttons) EXPECT_FALSE(b);
  // the first row from its time on
  const GamepadState first = s.at(0.5);
  EXPECT_TRUE(first.connected);
  EXPECT_EQ(first.axis(PadAxis::kRightTrigger), 0.25);
  EXPECT_EQ(first.axis(PadAxis::kLeftY), -1.0);
  EXPECT_TRUE(first.button(PadButton::kA));
  EXPECT_EQ(first.axis(PadAxis::kLeftX), 0.0);  // no column: at rest
  EXPECT_FALSE(first.button(PadButton::kB));
  EXPECT_EQ(s.at(0.99).axis(PadAxis::kRightTrigger), 0.25);
  // unplugged at 1.0, back at 2.0, held after the end
  EXPECT_FALSE(s.at(1.0).connected);
  EXPECT_EQ(s.at(1.5).axis(PadAxis::kLeftY), 0.5);
  EXPECT_TRUE(s.at(2.0).connected);
  EXPECT_TRUE(s.at(100.0).connected);
  EXPECT_EQ(s.at(100.0).axis(PadAxis::kLeftY), 0.0);
  EXPECT_DOUBLE_EQ(s.endTime(), 2.0);
  EXPECT_EQ(s.axisColumns(), (std::vector<PadAxis>{PadAxis::kRightTrigger, PadAxis::kLeftY}));
  EXPECT_EQ(s.buttonColumns(), (std::vector<PadButton>{PadButton::kA}));
  EXPECT_TRUE(s.hasConnectedColumn());
}

TEST(VirtualGamepadScript, WithoutAConnectedColumnThePadIsAlwaysConnected) {
  const VirtualGamepadScript s =
      VirtualGamepadScript::load(writeCsv("t,dpup,leftx\n0,1,-0.5\n0.1,0,1\n"));
  EXPECT_FALSE(s.hasConnectedColumn());
  for (double t : {-1.0, 0.0, 0.05, 0.1, 5.0}) EXPECT_TRUE(s.at(t).connected) << t;
  EXPECT_TRUE(s.at(0.0).button(PadButton::kDpadUp));
  EXPECT_EQ(s.at(0.0).axis(PadAxis::kLeftX), -0.5);
  EXPECT_FALSE(s.at(0.1).button(PadButton::kDpadUp));
  // a header alone with t is allowed: every row is then a rest state at its time
  const VirtualGamepadScript rest = VirtualGamepadScript::load(writeCsv("t\n0\n3\n"));
  EXPECT_DOUBLE_EQ(rest.endTime(), 3.0);
  EXPECT_TRUE(rest.at(1.0).connected);
}

TEST(VirtualGamepadScript, HeaderMistakesNameTheColumnAndTheList) {
  EXPECT_EQ(scriptError("t,leftx,lefstick\n0,0,0\n"),
            "pad.csv:1: column 3: lefstick: expected a column name: " + kColumns);
  EXPECT_EQ(scriptError("# comment first\nt,a,leftx,a\n0,0,0,0\n"),
            "pad.csv:2: column 4: a: expected a column not named before: " + kColumns);
  EXPECT_EQ(scriptError("t,connected,connected\n"),
            "pad.csv:1: column 3: connected: expected a column not named before: " + kColumns);
  EXPECT_EQ(scriptError("time,leftx\n0,0\n"),
            "pad.csv:1: column 1: time: expected t (the header: " + kColumns + ")");
  // no header: the first row is not taken for one
  EXPECT_EQ(scriptError("0,0.5\n"), "pad.csv:1: column 1: 0: expected t (the header: " + kColumns + ")");
  EXPECT_EQ(scriptError("t,LeftX\n0,0\n"), "pad.csv:1: column 2: LeftX: expected a column name: " + kColumns);
  EXPECT_EQ(scriptError("t,leftx,\n0,0,0\n"), "pad.csv:1: column 3: (missing): expected a column name: " + kColumns);
}

TEST(VirtualGamepadScript, CellMistakesNameLineColumnAndValue) {
  const std::string header = "t,leftx,righttrigger,start,connected\n";
  EXPECT_EQ(scriptError(header + "0,1.5,0,0,1\n"), "pad.csv:2: leftx: 1.5: expected a stick value in [-1, 1]");
  EXPECT_EQ(scriptError(header + "0,nan,0,0,1\n"), "pad.csv:2: leftx: nan: expected a stick value in [-1, 1]");
  EXPECT_EQ(scriptError(header + "0,,0,0,1\n"), "pad.csv:2: leftx: (missing): expected a stick value in [-1, 1]");
  EXPECT_EQ(scriptError(header + "0,0,-0.5,0,1\n"),
            "pad.csv:2: righttrigger: -0.5: expected a trigger value in [0, 1]");
  EXPECT_EQ(scriptError(header + "0,0,1.01,0,1\n"),
            "pad.csv:2: righttrigger: 1.01: expected a trigger value in [0, 1]");
  EXPECT_EQ(scriptError(header + "0,0,0,2,1\n"), "pad.csv:2: start: 2: expected 0 (released) or 1 (held)");
  EXPECT_EQ(scriptError(header + "0,0,0,1.0,1\n"), "pad.csv:2: start: 1.0: expected 0 (released) or 1 (held)");
  EXPECT_EQ(scriptError(header + "0,0,0,0,yes\n"),
            "pad.csv:2: connected: yes: expected 0 (unplugged) or 1 (connected)");
  EXPECT_EQ(scriptError(header + "-0.1,0,0,0,1\n"), "pad.csv:2: t: -0.1: expected a time >= 0 s");
  EXPECT_EQ(scriptError(header + "0x,0,0,0,1\n"), "pad.csv:2: t: 0x: expected a time >= 0 s");
  EXPECT_EQ(scriptError(header + "0,0,0,0,1\n\n# pause\n0,0,0,0,1\n"),
            "pad.csv:5: t: 0: expected a time after the previous row's");
  EXPECT_EQ(scriptError(header + "1,0,0,0,1\n0.5,0,0,0,1\n"),
            "pad.csv:3: t: 0.5: expected a time after the previous row's");
  EXPECT_EQ(scriptError(header + "0,0,0,0\n"),
            "pad.csv:2: row: 4 columns: expected 5 columns (t,leftx,righttrigger,start,connected)");
  EXPECT_EQ(scriptError(header + "0,0,0,0,1,\n"),
            "pad.csv:2: row: 6 columns: expected 5 columns (t,leftx,righttrigger,start,connected)");
  EXPECT_EQ(scriptError(header), "pad.csv:1: rows: (missing): expected at least one row");
  EXPECT_EQ(scriptError("# nothing\n\n"), "pad.csv:2: header: (missing): expected a header row: " + kColumns);
}

TEST(VirtualGamepadScript, MissingFileIsAnInputError) {
  const std::string path = testDirectory() + "/absent.csv";
  try {
    VirtualGamepadScript::load(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": file: " + path + ": expected a readable CSV file of virtual gamepad states");
  }
}

}  // namespace
}  // namespace glissade
