// `glissade run`: its files, its determinism, --compare, and its errors.
#include "cli/run_command.h"

#include <gtest/gtest.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/run_glissade.h"
#include "glissade/io/input_error.h"

namespace glissade {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string outDir(const std::string& name) { return ::testing::TempDir() + "/glissade_run_" + name; }

TEST(Run, WritesTraceAndSummary) {
  RunOptions o;
  o.scene = "ch3-partial";
  o.mode = "tr-tr";
  o.out = outDir("summary");
  const nlohmann::json s = runScene(o);
  for (const char* key : {"scene", "robot", "mode", "seed", "completed", "completion_time_s",
                          "targets_reached", "targets_total", "contacts", "contacts_unprotected",
                          "max_penetration_m", "min_clearance_m", "ticks", "control_period_s",
                          "realtime_factor"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  EXPECT_EQ(s["scene"], "ch3-partial");
  EXPECT_EQ(s["robot"], "ur5");
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_EQ(s["targets_reached"], 1);
  EXPECT_EQ(s["contacts"], 0);
  EXPECT_DOUBLE_EQ(s["control_period_s"].get<double>(), 0.002);
  EXPECT_EQ(nlohmann::json::parse(readFile(o.out + "/summary.json")), s);
  // trace: a header and one row per tick
  std::ifstream trace(o.out + "/trace.csv");
  std::string header, row;
  std::getline(trace, header);
  for (const char* column : {"t", "q1", "q6", "qd6", "user_vx", "exec_wz", "ee_x", "ee_qw",
                             "min_clearance", "active_limitations", "in_contact", "status"}) {
    EXPECT_NE(("," + header + ",").find("," + std::string(column) + ","), std::string::npos) << column;
  }
  long rows = 0;
  while (std::getline(trace, row)) ++rows;
  EXPECT_EQ(rows, s["ticks"].get<long>());
}

TEST(Run, SameSceneModeInputAndSeedGiveIdenticalTraces) {
  RunOptions o;
  o.scene = "ch1-waypoints";
  o.mode = "tr-tr";
  o.seed = 7;
  o.duration = 4.0;
  o.out = outDir("a");
  runScene(o);
  o.out = outDir("b");
  runScene(o);
  const std::string a = readFile(outDir("a") + "/trace.csv");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, readFile(outDir("b") + "/trace.csv"));
  // another seed gives another run
  o.seed = 8;
  o.out = outDir("c");
  runScene(o);
  EXPECT_NE(a, readFile(outDir("c") + "/trace.csv"));
}

TEST(Run, CsvInputIsHeldRowByRow) {
  const std::string csv = ::testing::TempDir() + "/run_input.csv";
  std::ofstream(csv) << "t,vx,vy,vz\n0,0.05,0,0\n0.5,0,0,0\n";
  RunOptions o;
  o.scene = "ch1-corridor";
  o.input = csv;
  o.duration = 1.0;
  o.out = outDir("csv");
  const nlohmann::json s = runScene(o);
  EXPECT_EQ(s["ticks"], 500);
  std::ifstream trace(o.out + "/trace.csv");
  std::string line;
  std::getline(trace, line);
  std::getline(trace, line);
  EXPECT_NE(line.find(",0.05,0,0,"), std::string::npos) << line;
}

TEST(Run, CompareRunsEveryModeAndPrintsATable) {
  RunOptions o;
  o.scene = "ch1-corridor";
  o.duration = 1.0;
  o.out = outDir("compare");
  const std::string table = compareModes(o);
  for (const char* mode : {"tr-tr", "tt-rr", "qp", "vsd", "stop", "off"}) {
    EXPECT_NE(table.find(mode), std::string::npos) << mode;
    EXPECT_TRUE(nlohmann::json::parse(readFile(o.out + "/" + mode + "/summary.json")).is_object());
  }
  EXPECT_NE(table.find("completed"), std::string::npos);
}

TEST(Run, BadOptionsAreInputErrors) {
  RunOptions o;
  o.scene = "ch1-corridor";
  o.out = outDir("bad");
  o.mode = "sideways";
  EXPECT_THROW(runScene(o), InputError);
  o.mode = "tr-tr";
  o.scene = "no-such-scene";
  EXPECT_THROW(runScene(o), InputError);
  o.scene = "ch1-corridor";
  o.input = "/nonexistent.csv";
  EXPECT_THROW(runScene(o), InputError);
}

using testing::runGlissade;

TEST(RunCli, BadArgumentsExitWithCode2) {
  const std::string out = outDir("cli");
  auto [code, err] = runGlissade("run --scene ch1-corridor --mode nope --out " + out);
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--mode: nope: expected"), std::string::npos) << err;
  std::tie(code, err) = runGlissade("run --scene ch1-corridor --duration -1 --out " + out);
  EXPECT_EQ(code, 2);
  std::tie(code, err) = runGlissade("run --scene ch1-corridor --duration abc --out " + out);
  EXPECT_EQ(code, 2);
  std::tie(code, err) = runGlissade("run --scene ch1-corridor");
  EXPECT_EQ(code, 2);  // --out is required
  std::tie(code, err) = runGlissade("run --scene missing --out " + out);
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("scene: missing: expected a scene file or a name"), std::string::npos) << err;
  std::tie(code, err) = runGlissade("bench --duration 0");
  EXPECT_EQ(code, 2);
  // an absurdly long name is an error message, not an abort
  std::tie(code, err) = runGlissade("run --scene " + std::string(300, 'x') + " --out " + out);
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("expected a scene file or a name"), std::string::npos) << err;
}

// A trace that cannot be written (its file on a full disk: /dev/full fails every write with
// ENOSPC) ends the run with an error naming it, after summary.json is written.
TEST(RunCli, ATraceOnAFullDiskIsAnErrorAndTheSummaryIsKept) {
  const std::string out = outDir("full_disk");
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  std::filesystem::create_symlink("/dev/full", out + "/trace.csv");
  auto [code, err] = runGlissade("run --scene ch1-waypoints --duration 2 --out " + out);
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find(out + "/trace.csv: the trace could not be written: " + std::strerror(ENOSPC)),
            std::string::npos)
      << err;
  const nlohmann::json summary = nlohmann::json::parse(readFile(out + "/summary.json"));
  EXPECT_EQ(summary["ticks"].get<long>(), 1000);
}

}  // namespace
}  // namespace glissade
