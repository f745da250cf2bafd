// The synthetic participants: reproducible from the seed, varied across participants, and
// rating a condition lower the longer it took and the more it collided; the human model's
// traits drawn from the population, and a batch noting which operator made it.
#include "study/synthetic_study.h"

#include <gtest/gtest.h>

#include "record/study_database.h"
#include "test_directory.h"

namespace glissade::study {
namespace {

TEST(SyntheticStudyTest, ParticipantsAreReproducibleAndVaried) {
  const SyntheticParticipant a = syntheticParticipant(4, 1), again = syntheticParticipant(4, 1);
  EXPECT_EQ(a.id, "S01");
  EXPECT_EQ(a.op.gain, again.op.gain);
  EXPECT_EQ(a.op.max_speed, again.op.max_speed);
  EXPECT_EQ(a.stroop_omission, again.stroop_omission);
  int differ = 0;
  for (int n = 2; n <= 13; ++n) {
    const SyntheticParticipant p = syntheticParticipant(4, n);
    differ += p.op.max_speed != a.op.max_speed ? 1 : 0;
    EXPECT_GT(p.op.max_speed, 0.0);
    EXPECT_GE(p.op.reaction_delay, 0.0);
    EXPECT_GE(p.stroop_omission, 0.0);
    EXPECT_LE(p.stroop_omission + p.stroop_wrong, 1.0);
  }
  EXPECT_EQ(differ, 12);
  EXPECT_NE(syntheticParticipant(5, 1).op.max_speed, a.op.max_speed);
}

TEST(SyntheticStudyTest, RatingsFallWithTimeAndContacts) {
  SyntheticParticipant p = syntheticParticipant(1, 1);
  p.rating_bias = 0.0;
  double fast = 0, slow = 0, touching = 0;
  for (unsigned seed = 0; seed < 200; ++seed) {
    fast += syntheticRating(p, 10.0, 10.0, 0, 7, seed);
    slow += syntheticRating(p, 30.0, 10.0, 0, 7, seed);
    touching += syntheticRating(p, 10.0, 10.0, 3, 7, seed);
    for (int r : {syntheticRating(p, 1000.0, 1.0, 50, 7, seed), syntheticRating(p, 1.0, 10.0, 0, 7, seed)}) {
      EXPECT_GE(r, 1);
      EXPECT_LE(r, 7);
    }
  }
  EXPECT_GT(fast, slow + 200);      // about 2.4 points apart on average
  EXPECT_GT(fast, touching + 200);  // about 2.1 points apart
  EXPECT_EQ(syntheticRating(p, -1.0, 10.0, 0, 7, 3), syntheticRating(p, 30.0, 10.0, 0, 7, 3));  // not done: 3x
}

TEST(SyntheticStudyTest, HumanTraitsAreReproducibleVariedAndTheBatchSaysWhichOperator) {
  const HumanPopulation population;
  const HumanOperatorParameters a = syntheticHumanTraits(population, 4, 1);
  EXPECT_EQ(a.reaction_time, syntheticHumanTraits(population, 4, 1).reaction_time);
  int differ = 0;
  for (int n = 2; n <= 13; ++n) {
    const HumanOperatorParameters p = syntheticHumanTraits(population, 4, n);
    differ += p.reaction_time != a.reaction_time;
    // within the population's stated spread
    EXPECT_GE(p.reaction_time, population.nominal.reaction_time * (1 - population.timing_spread));
    EXPECT_LE(p.reaction_time, population.nominal.reaction_time * (1 + population.timing_spread));
  }
  EXPECT_EQ(differ, 12);
  // the pursuit participants are as they were: the human traits are drawn apart
  EXPECT_EQ(syntheticNote(1, OperatorKind::kPursuit), "synthetic (seed 1)");
  EXPECT_EQ(syntheticNote(1, OperatorKind::kHuman), "synthetic (seed 1, operator human)");

  // a human batch of one runs and is noted as such in the database
  const std::string dir = glissade::testing::testDirectory("synthetic_human_");
  SyntheticStudyOptions options;
  options.protocol = std::string(GLISSADE_TEST_ASSET_DIR) + "/studies/ch1-study.yaml";
  options.db = dir + "/human.sqlite";
  options.participants = 1;
  options.sample_decimation = 50;
  options.dynamics = Dynamics::kKinematic;
  options.operator_kind = OperatorKind::kHuman;
  const SyntheticStudyResult r = runSyntheticStudy(options);
  EXPECT_EQ(r.trials, 4);
  EXPECT_GE(r.completed_trials, 1);
  record::StudyDatabase db(options.db);
  ASSERT_TRUE(db.participant("S01").has_value());
  EXPECT_EQ(db.participant("S01")->note, "synthetic (seed 1, operator human)");
}

}  // namespace
}  // namespace glissade::study
