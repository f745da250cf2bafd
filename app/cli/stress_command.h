// `glissade stress`: the adversarial safety sweep (stress/stress_sweep.h) from the command line.
#pragma once

#include <string>
#include <vector>

namespace glissade {

struct StressCommandOptions {
  int episodes = 100;
  int first_episode = 0;
  unsigned seed = 1;
  std::vector<std::string> modes;  // empty: tr-tr, tt-rr, qp, vsd, stop
  double episode_s = 1.0;
  bool kinematic = false;
  int threads = 0;
  bool json = false;
  std::string shard;               // "K/N": only shard K of N of the episodes
  std::vector<std::string> merge;  // reports of a sweep's shards to merge instead of running
  std::string robot;               // the arm swept (a name or a file); empty: the UR5 and the Jaco
  std::string base, tip, task_space;  // with `robot`: its chain and task space
};

// Runs the sweep (or its shard, or merges shards' reports) and prints its table (or JSON).
// Returns 1 if a sliding or QP mode showed a violation (the target is none), else 0;
// InputError for bad arguments.
int stress(const StressCommandOptions& options);

}  // namespace glissade
