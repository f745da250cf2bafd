// Every subcommand, given missing, wrong-typed or out-of-range arguments, says what is wrong
// (the option and the value, or the file) and exits with code 2 before doing anything.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/run_glissade.h"
#include "app/test_files.h"

namespace glissade {
namespace {

struct BadCall {
  std::string args;      // after `glissade`; DB stands for a study database, DIR for a directory
  std::string expected;  // in the message
};

std::string substitute(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

TEST(CliArguments, EveryBadArgumentExitsWithCodeTwoAndSaysWhy) {
  const std::string dir = testing::testDirectory("cli_");
  const std::string db = dir + "/study.sqlite";
  ASSERT_EQ(testing::runGlissade("study ch1-study --synthetic 1 --kinematic --timeout 60 --decimation 10 --db " + db).first, 0);
  const std::vector<BadCall> calls = {
      // the command line itself
      {"--no-such-flag", "--no-such-flag"},
      {"no-such-command", "no-such-command"},
      // gui (all refused before a window opens)
      {"gui --width abc", "--width"},
      {"gui --width 100", "--width"},
      {"gui --exit-after -1", "--exit-after"},
      {"gui --exit-after nan", "nan"},
      {"gui --mode fly", "fly"},
      {"gui --msaa 3", "--msaa"},
      {"gui --scene no-such-scene", "no-such-scene"},
      {"gui --mapping DIR/none.yaml", "none.yaml"},
      {"gui --virtual-gamepad DIR/none.csv", "none.csv"},
      {"gui --controller-db DIR/none.txt", "none.txt"},
      // inspect
      {"inspect --q 1,2", "--q"},
      {"inspect --q a,b,c", "--q"},
      {"inspect --q nan,0,0,0,0,0", "nan"},
      {"inspect --q 1e400,0,0,0,0,0", "inf"},
      {"inspect --command 1,2", "--command"},
      {"inspect --command nan,0,0,0,0,0", "nan"},
      {"inspect --mode fly", "fly"},
      {"inspect --scene no-such-scene", "no-such-scene"},
      {"inspect --robot no-such-robot", "no-such-robot"},
      // run
      {"run", "--scene"},
      {"run --scene ch1-waypoints", "--out"},
      {"run --scene ch1-waypoints --out DIR/r --duration -1", "--duration"},
      {"run --scene ch1-waypoints --out DIR/r --duration nan", "nan"},
      {"run --scene ch1-waypoints --out DIR/r --duration abc", "--duration"},
      {"run --scene ch1-waypoints --out DIR/r --input DIR/none.csv", "none.csv"},
      {"run --scene ch1-waypoints --out DIR/r --mode fly", "fly"},
      {"run --scene ch1-waypoints --out DIR/r --render-every -2", "--render-every"},
      {"run --scene ch1-waypoints --out DIR/r --render-width 8", "--render-width"},
      {"run --scene ch1-waypoints --out DIR/r --seed -1", "--seed"},
      {"run --scene ch1-waypoints --out /proc/no/such", "/proc/no/such"},
      // bench
      {"bench --duration 0", "--duration"},
      {"bench --duration abc", "--duration"},
      {"bench --seed abc", "--seed"},
      {"bench --render-width 5", "--render-width"},
      // stress
      {"stress --episodes 0", "--episodes: 0"},
      {"stress --episodes abc", "--episodes"},
      {"stress --first-episode -1", "--first-episode: -1"},
      {"stress --episode-s 0", "--episode-s"},
      {"stress --episode-s nan", "--episode-s"},
      {"stress --threads -1", "--threads: -1"},
      {"stress --modes tr-tr,fly", "fly"},
      {"stress --seed abc", "--seed"},
      {"stress --tip hand", "--tip: hand: expected --robot"},
      {"stress --robot no-such-arm.urdf", "no-such-arm.urdf"},
      {"stress --robot ur5 --task-space sideways", "--task-space: sideways"},
      {"stress --merge a.json --robot ur5", "--merge: expected no --robot"},
      // render
      {"render", "--out"},
      {"render --out DIR/x.png --q 1", "--q"},
      {"render --out DIR/x.png --q nan,0,0,0,0,0", "nan"},
      {"render --out DIR/x.png --width 0", "--width"},
      {"render --out DIR/x.png --height 100000", "--height"},
      {"render --out DIR/x.png --scene no-such-scene", "no-such-scene"},
      // scan
      {"scan", "input"},
      {"scan DIR/none.ply", "--out"},
      {"scan DIR/none.ply --out DIR/s.yaml", "none.ply"},
      {"scan DIR/none.ply --out DIR/s.yaml --scale -1", "--scale"},
      {"scan DIR/none.ply --out DIR/s.yaml --up w", "--up"},
      {"scan DIR/none.ply --out DIR/s.yaml --parts 0", "--parts: 0"},
      {"scan DIR/none.ply --out DIR/s.yaml --max-vertices 2", "--max-vertices: 2"},
      {"scan DIR/none.ply --out DIR/s.yaml --concavity nan", "--concavity: nan"},
      {"scan DIR/none.ply --out DIR/s.yaml --min-piece 1.5", "--min-piece"},
      {"scan DIR/none.ply --out DIR/s.yaml --outliers -3", "--outliers: -3"},
      {"scan DIR/none.ply --out DIR/s.yaml --outlier-sigmas 0", "--outlier-sigmas"},
      {"scan DIR/none.ply --out DIR/s.yaml --rpy 1,2", "--rpy"},
      {"run --scene ch1-waypoints --operator robot --out DIR/r", "--operator: robot: expected pursuit or human"},
      {"run --scene ch1-waypoints --operator human --human reaction_time=x --out DIR/r", "--human: reaction_time=x"},
      {"scan DIR/none.ply --out DIR/s.yaml --crop 1,2,3", "--crop"},
      {"scan DIR/none.ply --out DIR/s.yaml --base-scene no-such-scene", "no-such-scene"},
      // study
      {"study", "protocol"},
      {"study no-such-study --synthetic 1", "no-such-study"},
      {"study ch1-study", "--participant"},
      {"study ch1-study --synthetic -1", "--synthetic: -1"},
      {"study ch1-study --synthetic 2000", "2000"},
      {"study ch1-study --synthetic abc", "--synthetic"},
      {"study ch1-study --synthetic 1 --timeout 0 --db DIR/x.sqlite", "--timeout"},
      {"study ch1-study --synthetic 1 --decimation 0 --db DIR/x.sqlite", "--decimation"},
      {"study ch1-study --synthetic 1 --db /proc/no/such.sqlite", "/proc/no/such.sqlite"},
      {"study ch1-study --synthetic 1 --seed 2 --db DB", "S01 (synthetic (seed 1)): expected a participant of this batch"},
      {"study ch1-study --synthetic 1 --participant P01", "--synthetic"},
      {"study ch1-study --synthetic 1 --operator --db DIR/x.sqlite", "--participant"},
      {"study ch1-study --synthetic 1 --operator robot --db DIR/x.sqlite", "--operator: robot: expected pursuit or human"},
      {"study ch1-study --synthetic 1 --operator human --human speed=3 --db DIR/x.sqlite", "--human: speed=3: expected NAME=VALUE"},
      {"study ch1-study --synthetic 1 --operator human --human stall_time=-1 --db DIR/x.sqlite", "--human: stall_time=-1"},
      {"study ch1-study --participant P01 --operator human --db DIR/y.sqlite", "--operator: human: expected pursuit with --participant"},
      {"study ch1-study --power --participants 2 --seeds 1 --db DIR/p", "--participants: 2"},
      {"study ch1-study --power --participants 8 --seeds 0 --db DIR/p", "--seeds: 0"},
      {"study ch1-study --power --synthetic 3 --participants 8 --db DIR/p", "--power"},
      {"study ch1-study --participant P01 --width 10 --db DIR/y.sqlite", "--width"},
      {"study ch1-study --participant P01 --timeout nan --db DIR/y.sqlite", "--timeout"},
      {"study ch1-study --participant P01 --order-row -5 --db DIR/y.sqlite", "--order-row: -5"},
      {"study ch1-study --participant ' P01' --db DIR/y.sqlite", "P01"},
      {"study ch1-study --participant P01 --experimenter-script DIR/none.yaml --db DIR/y.sqlite", "none.yaml"},
      {"study ch1-study --participant P01 --msaa 3 --db DIR/y.sqlite", "--msaa"},
      {"study ch1-study --participant P01 --virtual-gamepad DIR/none.csv --db DIR/y.sqlite", "none.csv"},
      {"study ch1-study --synthetic 1 --virtual-gamepad DIR/none.csv --db DIR/y.sqlite", "--virtual-gamepad"},
      // export, analyze, replay
      {"export", "db"},
      {"export DB", "--csv"},
      {"export DIR/none.sqlite --csv DIR/c", "none.sqlite"},
      {"export README_FILE --csv DIR/c", "README.md"},
      {"export DB --csv /proc/no/such", "/proc/no/such"},
      {"analyze DIR/none.sqlite --out DIR/a", "none.sqlite"},
      {"analyze DB", "--out"},
      {"analyze DB --out /proc/no/such", "/proc/no/such"},
      {"replay DIR/none.sqlite --trial 1", "none.sqlite"},
      {"replay DB", "--trial"},
      {"replay DB --trial abc", "--trial"},
      {"replay DB --trial -1", "--trial: -1"},
      {"replay DB --trial 99", "--trial: 99"},
      {"replay DB --trial 1 --exit-after -3", "--exit-after"},
      {"replay DB --trial 1 --gui --exit-after nan", "--exit-after"},
  };
  for (const BadCall& call : calls) {
    std::string args = substitute(call.args, "DIR", dir);
    args = substitute(args, "DB", db);
    args = substitute(args, "README_FILE", std::string(GLISSADE_TEST_ASSET_DIR) + "/../README.md");
    const std::string expected = substitute(call.expected, "DIR", dir);
    const auto [code, err] = testing::runGlissade(args + " < /dev/null");
    EXPECT_EQ(code, 2) << "glissade " << args << "\n" << err;
    EXPECT_NE(err.find(expected), std::string::npos)
        << "glissade " << args << ": the message does not name \"" << expected << "\":\n" << err;
    EXPECT_EQ(err.find("terminate called"), std::string::npos) << err;
  }
}

}  // namespace
}  // namespace glissade
