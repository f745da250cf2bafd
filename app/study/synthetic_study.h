// A study anyone can run without people: N synthetic participants (the engine's operator model,
// each with a seeded, varied skill) go through a protocol headless, into a study database, so
// that protocols, trials, the record, the export and the analysis run in CI. A model, not
// people: its numbers say what the filters do for this operator model, nothing about persons.
#pragma once

#include <functional>
#include <string>

#include "glissade/sim/human_operator.h"
#include "glissade/sim/operator_kind.h"
#include "glissade/sim/simulation.h"
#include "glissade/sim/synthetic_operator.h"
#include "study/protocol.h"

namespace glissade::study {

struct SyntheticStudyOptions {
  std::string protocol;  // protocol file
  std::string db;        // study database (created if missing)
  int participants = 13;
  unsigned seed = 1;
  int first_participant = 1;      // ids S01, S02, ... from this number
  int sample_decimation = 1;      // 1: every control tick is a sample
  Dynamics dynamics = Dynamics::kMultiBody;
  double trial_timeout = 180.0;   // a trial not done by then is aborted [s]
  // Who drives: the pursuit (the default, the CI load) or the human-like model. A human batch
  // is recorded as such in its participants' note ("synthetic (seed S, operator human)").
  OperatorKind operator_kind = OperatorKind::kPursuit;
  HumanPopulation population;     // the human model's population (operator_kind kHuman)
};

// One synthetic participant's traits, drawn from the study seed and the participant number.
struct SyntheticParticipant {
  std::string id;
  OperatorParameters op;   // pursuit gain, speed, delay, noise, one axis at a time
  HumanOperatorParameters human;  // the human model's traits (drawn by syntheticHumanTraits)
  double stroop_omission = 0.1;   // probability of leaving a word unnamed
  double stroop_wrong = 0.1;      // probability of naming the word instead of the ink
  double stroop_reaction = 0.8;   // time to answer a word [s]
  double rating_bias = 0.0;       // added to every Likert rating [points]
};

// The traits of participant `number` (1-based) of a study seeded with `seed`.
SyntheticParticipant syntheticParticipant(unsigned seed, int number);

// The human-operator traits of participant `number` of a study seeded `seed`, drawn from
// `population` (humanTraitDraws, study_draws.h).
HumanOperatorParameters syntheticHumanTraits(const HumanPopulation& population, unsigned seed,
                                             int number);

// The participants' note of a synthetic batch: "synthetic (seed S)" for the pursuit operator,
// "synthetic (seed S, operator human)" for the human model.
std::string syntheticNote(unsigned seed, OperatorKind kind);

// A Likert rating of a condition by the participant model: higher for a task done faster
// relative to a straight-line pursuit at the participant's speed, lower per contact, with the
// participant's bias and seeded noise, clamped to [1, scale_points].
int syntheticRating(const SyntheticParticipant& p, double completion_time, double ideal_time,
                    int contacts, int scale_points, unsigned noise_seed);

// What a synthetic study did.
struct SyntheticStudyResult {
  int participants = 0;
  int trials = 0;
  int completed_trials = 0;
  int aborted_trials = 0;
  int resumed_sessions = 0;
  int skipped_trials = 0;  // done before an interruption, kept as recorded
  int skipped_participants = 0;  // completed by an earlier run of the same batch, left as they are
  double simulated_seconds = 0.0;
  double wall_seconds = 0.0;
};

// Runs the study; `progress` is told each participant's id as it starts. A participant already
// in the database whose session was cut short (a crash, kill -9, power loss) is resumed: the
// trials completed before are kept, the interrupted one is repeated (marked `repeated`, reason
// "interrupted"), and the session goes on from there. A participant this batch (same seed,
// same protocol) already completed is skipped, so the same command run again after a kill
// finishes the batch. InputError for a bad protocol, a participant of another batch, or one
// whose session was aborted; RecordError if another process has the database open.
SyntheticStudyResult runSyntheticStudy(const SyntheticStudyOptions& options,
                                       const std::function<void(const std::string&)>& progress = {});

}  // namespace glissade::study
