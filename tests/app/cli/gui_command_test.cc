// `glissade gui` for real, under Xvfb: a virtual game controller fed from a CSV through SDL's
// event path moves the arm as the file says, a detach halts it, a button switches the filter,
// and the last frame and the run's files are written.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/run_glissade.h"
#include "app/test_files.h"

namespace glissade {
namespace {

// trace.csv as columns by name (numbers; the text columns status and mode apart).
struct Trace {
  std::map<std::string, std::vector<double>> numbers;
  std::vector<std::string> mode;
  std::size_t rows() const { return mode.size(); }
};

Trace readTrace(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) names.push_back(cell);
  Trace trace;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t c = 0; c < names.size() && std::getline(row, cell, ','); ++c) {
      if (names[c] == "mode") {
        trace.mode.push_back(cell);
      } else if (names[c] != "status") {
        trace.numbers[names[c]].push_back(std::stod(cell));
      }
    }
  }
  return trace;
}

// Runs glissade with an X server of its own, its output discarded; returns its exit code.
int runUnderXvfb(const std::string& dir, const std::string& args) {
  const auto [code, out] =
      testing::runUnderXvfb(testing::glissadeCommand(args) + " > /dev/null 2>&1", dir, "1280x720x24");
  if (code == -1) ADD_FAILURE() << out;
  return code;
}

TEST(GuiCommand, VirtualPadMovesTheArmDetachHaltsItAndAButtonSwitchesTheMode) {
  const std::string dir = testing::testDirectory("gui_");
  // full right on the left stick (+x) from 0.3 s; unplugged at 1.5 s; back at 2.0 s;
  // button x (next mode) pressed at 2.2 s
  // then the left stick forward (+y) from 2.4 s: the replugged pad drives again
  std::ofstream(dir + "/pad.csv") << "t,leftx,lefty,x,connected\n"
                                     "0,0,0,0,1\n"
                                     "0.3,1,0,0,1\n"
                                     "1.5,0,0,0,0\n"
                                     "2.0,0,0,0,1\n"
                                     "2.2,0,0,1,1\n"
                                     "2.4,0,-1,0,1\n";
  ASSERT_EQ(runUnderXvfb(dir, "gui --scene ch1-waypoints --virtual-gamepad " + dir +
                         "/pad.csv --exit-after 2.8 --screenshot " + dir + "/last.png --out " + dir),
            0);

  // every tick of 2.8 s at the scene's 500 Hz was traced
  const Trace trace = readTrace(dir + "/trace.csv");
  ASSERT_EQ(trace.rows(), 1400u);
  const std::vector<double>& t = trace.numbers.at("t");
  const std::vector<double>& vx = trace.numbers.at("user_vx");
  const std::vector<double>& vy = trace.numbers.at("user_vy");
  const std::vector<double>& x = trace.numbers.at("ee_x");

  // the virtual pad runs in lock-step with the control loop, so every row of the file takes
  // effect at the tick that starts at its time: the stick commands +x at the mapping's full
  // speed from the tick after 0.3 s, and the tool goes that way
  const double eps = 1e-6;
  double x_start = 0, x_end = 0;
  for (std::size_t i = 0; i < trace.rows(); ++i) {
    const bool pushed = t[i] > 0.3 + eps && t[i] < 1.5 + eps;
    EXPECT_NEAR(vx[i], pushed ? 0.15 : 0.0, 1e-9) << "t " << t[i];
    if (std::abs(t[i] - 0.3) < eps) x_start = x[i];
    if (std::abs(t[i] - 1.5) < eps) x_end = x[i];
  }
  EXPECT_GT(x_end - x_start, 0.05);

  // unplugged at 1.5 s: the command is zero from the next tick, and the arm comes to rest
  for (std::size_t i = 0; i < trace.rows(); ++i) {
    if (t[i] > 1.8 && t[i] < 2.0) {
      double qd = 0;
      for (int j = 1; j <= 3; ++j) qd = std::max(qd, std::abs(trace.numbers.at("qd" + std::to_string(j))[i]));
      EXPECT_LT(qd, 0.02) << "t " << t[i];
    }
  }

  // replugged, it drives again: forward (+y) from the tick after 2.4 s
  for (std::size_t i = 0; i < trace.rows(); ++i) {
    EXPECT_NEAR(vy[i], t[i] > 2.4 + eps ? 0.15 : 0.0, 1e-9) << "t " << t[i];
  }

  // the button (pressed at 2.2 s) switched TR-TR to the next mode, once
  for (std::size_t i = 0; i < trace.rows(); ++i) {
    EXPECT_EQ(trace.mode[i], t[i] > 2.2 + eps ? "tt-rr" : "tr-tr") << "t " << t[i];
  }
  std::ifstream summary_file(dir + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  EXPECT_EQ(summary["mode"], "tt-rr");
  EXPECT_EQ(summary["mode_switches"], 1);
  EXPECT_EQ(summary["ticks"], 1400);
  EXPECT_EQ(summary["invalid_axis_values"], 0);
  EXPECT_GT(summary["gui"]["frames"].get<int>(), 10);

  // the last frame, at the window's size
  EXPECT_EQ(testing::pngSize(dir + "/last.png"), std::make_pair(1280, 720));
}

// A recorded study trial played back in the app, in real time, gives the very trace of the
// headless replay (and so of the record): every tick takes its own recorded command.
TEST(GuiCommand, AStudyTrialReplaysInTheAppExactly) {
  const std::string dir = testing::testDirectory("gui_");
  const std::string db = dir + "/study.sqlite";
  ASSERT_EQ(testing::runGlissade("study ch1-study --synthetic 1 --seed 3 --timeout 30 --db " + db).first, 0);
  ASSERT_EQ(testing::runGlissade("replay " + db + " --trial 1 --out " + dir + "/headless").first, 0);
  ASSERT_EQ(runUnderXvfb(dir, "replay " + db + " --trial 1 --gui --out " + dir + "/gui"), 0);
  auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string headless = bytes(dir + "/headless/trace.csv");
  ASSERT_GT(headless.size(), 1000u);
  EXPECT_EQ(bytes(dir + "/gui/trace.csv"), headless);
  EXPECT_GT(readTrace(dir + "/gui/trace.csv").rows(), 1000u);
}

TEST(GuiCommand, BadPadScriptIsRejectedBeforeAnyWindowOpens) {
  const std::string dir = testing::testDirectory("gui_");
  std::ofstream(dir + "/pad.csv") << "t,leftx\n0,0\n0.5,1.7\n";
  // no display needed: the script is read first
  const auto [code, err] = testing::runGlissade("gui --virtual-gamepad " + dir + "/pad.csv");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find(dir + "/pad.csv:3"), std::string::npos) << err;
  EXPECT_NE(err.find("leftx"), std::string::npos) << err;
  EXPECT_NE(err.find("1.7"), std::string::npos) << err;
}

TEST(GuiCommand, NoDisplayIsAClearErrorNotACrash) {
  const auto [code, err] = testing::runGlissade("gui --exit-after 0.1 --scene ch3-zones");
  // the test environment has no X display unless one was given to it
  auto unset = [](const char* name) {
    return std::getenv(name) == nullptr || std::string(std::getenv(name)).empty();
  };
  if (unset("DISPLAY") && unset("WAYLAND_DISPLAY")) {
    EXPECT_EQ(code, 2);
    EXPECT_NE(err.find("SDL"), std::string::npos) << err;
  } else {
    EXPECT_EQ(code, 0) << err;
  }
}

}  // namespace
}  // namespace glissade
