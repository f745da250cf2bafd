// `glissade study PROTOCOL --power`: a power analysis by simulation. The synthetic study runs
// again and again, for each number of participants and each seed, into a database of its
// own, which the study analysis (analysis/study_report.h) reads; per test, the share of runs
// with p < 0.05 and the effect sizes are gathered, and per condition the mean completion time
// over the seeds. A model's power, not a person's: it says how often this operator model's
// study would find each difference.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glissade/sim/human_operator_parameters.h"
#include "glissade/sim/operator_kind.h"
#include "glissade/sim/simulation.h"

namespace glissade {

// What a power analysis runs.
struct StudyPowerOptions {
  std::string protocol;                 // protocol file
  std::string directory;                // where the databases go (created)
  std::vector<int> participants;        // study sizes, each in [3, 1000]
  int seeds = 10;                       // runs per size, seeds first_seed, first_seed + 1, ...
  unsigned first_seed = 1;
  OperatorKind operator_kind = OperatorKind::kPursuit;
  int sample_decimation = 10;
  Dynamics dynamics = Dynamics::kMultiBody;
  double trial_timeout = 180.0;         // [s]
  HumanPopulation population;           // the human model's population
};

// Runs the studies and returns, per size: per part and test (name, conditions, alternative)
// the runs, the share with p < 0.05, the mean and SD of the effect size; per part and
// condition the mean over seeds of the mean completion time with a 95 % interval (normal,
// 1.96 SD / sqrt(runs)). A database already there is run again from scratch. InputError for
// bad options.
nlohmann::json runStudyPower(const StudyPowerOptions& options);

// The result of runStudyPower as a plain-text table.
std::string studyPowerTable(const nlohmann::json& power);

}  // namespace glissade
