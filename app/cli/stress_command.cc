#include "cli/stress_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include <unistd.h>

#include "cli/robot_option.h"
#include "glissade/io/input_error.h"
#include "stress/shard.h"
#include "stress/stress_merge.h"
#include "stress/stress_sweep.h"

namespace glissade {

namespace {

// Prints the report; 1 if a guarded mode showed a violation, else 0.
int finish(const StressReport& report, bool json) {
  if (json) {
    std::cout << stressJson(report).dump(2) << "\n";
  } else {
    std::cout << stressTable(report);
  }
  for (const ModeStress& m : report.modes) {
    const bool guarded = m.mode == FilterMode::kTrTr || m.mode == FilterMode::kTtRr || m.mode == FilterMode::kQp;
    if (guarded && m.violations() > 0) return 1;
  }
  return 0;
}

}  // namespace

int stress(const StressCommandOptions& o) {
  if (!o.merge.empty()) {
    if (!o.shard.empty()) throw InputError("--merge: expected no --shard with it (it runs nothing)");
    if (!o.robot.empty()) throw InputError("--merge: expected no --robot with it (the reports name their robots)");
    std::vector<StressReport> shards;
    for (const std::string& file : o.merge) shards.push_back(readStressFile(file));
    return finish(mergeStress(shards, o.merge), o.json);
  }
  if (o.episodes < 1 || o.episodes > 10000000) {
    throw InputError("--episodes: " + std::to_string(o.episodes) + ": expected 1 to 10^7");
  }
  if (o.first_episode < 0 || o.first_episode > 1000000000) {
    throw InputError("--first-episode: " + std::to_string(o.first_episode) + ": expected 0 to 10^9");
  }
  if (!(o.episode_s >= 0.01 && o.episode_s <= 60.0)) {
    throw InputError("--episode-s: " + std::to_string(o.episode_s) + ": expected 0.01 to 60 s");
  }
  if (o.threads < 0 || o.threads > 256) {
    throw InputError("--threads: " + std::to_string(o.threads) + ": expected 0 (all cores) to 256");
  }
  if (const std::string given = givenChainOption(o.base, o.tip, o.task_space);
      o.robot.empty() && !given.empty()) {
    throw InputError(given + ": expected --robot with it (the UR5 and the Jaco have their own chains)");
  }
  StressOptions s;
  if (!o.robot.empty()) s.robots = {loadRobotOption(o.robot, o.base, o.tip, o.task_space)};
  s.episodes = o.episodes;
  s.seed = o.seed;
  s.first_episode = o.first_episode;
  if (!o.shard.empty()) {
    // the shard's contiguous part of the episodes: the shards' union is the whole sweep
    const ShardRange range = shardOption(o.shard, "--shard", o.episodes, "--episodes");
    s.first_episode = o.first_episode + range.begin;
    s.episodes = range.end - range.begin;
  }
  s.episode_s = o.episode_s;
  s.threads = o.threads;
  s.dynamics = o.kinematic ? Dynamics::kKinematic : Dynamics::kMultiBody;
  if (!o.modes.empty()) {
    s.modes.clear();
    for (const std::string& name : o.modes) {
      FilterMode mode;
      if (!parseFilterMode(name.c_str(), &mode)) {
        throw InputError("--modes: " + name + ": expected off, stop, vsd, tr-tr, tt-rr or qp");
      }
      s.modes.push_back(mode);
    }
  }
  const bool tty = !o.json && isatty(fileno(stderr));
  const StressReport report = runStress(s, [&](int done) {
    if (tty && (done % 50 == 0 || done == s.episodes)) {  // a log gets no progress
      std::fprintf(stderr, "\rstress: %d of %d episodes", done, s.episodes);
      if (done == s.episodes) std::fprintf(stderr, "\n");
    }
  });
  return finish(report, o.json);
}

}  // namespace glissade
