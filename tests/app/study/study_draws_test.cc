// The study's random decisions are the portable draws of study_draws.h: the Stroop words, the
// synthetic participants' traits and the noise of their ratings come from those functions and
// nothing else, so that tests/portable_seeds/draws.cc, which prints the same functions' draws
// under libstdc++ and libc++, shows what the study itself draws.
#include "study/study_draws.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "study/stroop_run.h"
#include "study/synthetic_study.h"

namespace glissade::study {
namespace {

TEST(StudyDraws, StroopWordsAreTheirSeedsStroopColours) {
  StroopTask task;
  task.colours = {"red", "green", "blue", "yellow", "purple"};
  for (unsigned seed : {0u, 1u, 7919u, 4000000000u}) {
    StroopRun run(task, seed);
    RandomEngine engine(seed);
    for (int k = 0; k < 200; ++k) {
      const auto shown = run.update(2.0 * k);
      ASSERT_TRUE(shown);
      const StroopColours expected = stroopColours(engine, 5);
      EXPECT_EQ(shown->word, expected.word) << seed << " word " << k;
      EXPECT_EQ(shown->ink, expected.ink) << seed << " word " << k;
    }
  }
}

TEST(StudyDraws, StroopColoursDrawTheWordThenAnotherInk) {
  RandomEngine engine(3), raw(3);
  for (int k = 0; k < 500; ++k) {
    const StroopColours c = stroopColours(engine, 4);
    const int word = uniformInt(raw, 0, 3);
    EXPECT_EQ(c.word, word);
    EXPECT_EQ(c.ink, (word + 1 + uniformInt(raw, 0, 2)) % 4);
    EXPECT_NE(c.ink, c.word);
  }
}

TEST(StudyDraws, TraitsAreTheParticipantsEightUniformDraws) {
  for (unsigned seed : {1u, 5u, 123456789u}) {
    for (int number = 1; number <= 13; ++number) {
      // the draws: the first eight uniform01 of the participant's engine
      std::seed_seq seq{seed, static_cast<unsigned>(number), 0x5eedu};
      RandomEngine engine(seq);
      const TraitDraws d = traitDraws(seed, number);
      for (double draw : {d.skill, d.max_speed, d.noise, d.one_axis, d.stall_time, d.stroop_wrong,
                          d.stroop_reaction, d.rating_bias}) {
        EXPECT_EQ(draw, uniform01(engine));
      }
      // the traits: each the affine map synthetic_study.cc gives it, of its draw
      const SyntheticParticipant p = syntheticParticipant(seed, number);
      EXPECT_EQ(p.op.gain, 1.2 + 1.6 * d.skill);
      EXPECT_EQ(p.op.max_speed, 0.08 + 0.10 * d.max_speed);
      EXPECT_EQ(p.op.reaction_delay, 0.35 - 0.2 * d.skill);
      EXPECT_EQ(p.op.noise, 0.006 + 0.012 * d.noise);
      EXPECT_EQ(p.op.one_axis_at_a_time, d.one_axis < 0.6);
      EXPECT_EQ(p.op.stall_time, 1.0 + 1.5 * d.stall_time);
      EXPECT_EQ(p.stroop_omission, 0.04 + 0.12 * (1.0 - d.skill));
      EXPECT_EQ(p.stroop_wrong, 0.03 + 0.10 * d.stroop_wrong);
      EXPECT_EQ(p.stroop_reaction, 0.6 + 0.6 * d.stroop_reaction);
      EXPECT_EQ(p.rating_bias, -0.8 + 1.6 * d.rating_bias);
    }
  }
}

TEST(StudyDraws, ARatingsNoiseIsItsSeedsRatingNoise) {
  SyntheticParticipant p = syntheticParticipant(1, 1);
  p.rating_bias = 0.0;
  // done in the ideal time with 1000 contacts on a 1000-point scale: 1000.5 - 700 = 300.5
  // before the noise, which is far from both ends of the scale
  int moved = 0;
  for (unsigned seed = 0; seed < 300; ++seed) {
    const double noise = ratingNoise(seed);
    RandomEngine engine(seed);
    EXPECT_EQ(noise, 0.5 * standardNormal(engine));
    const int rating = syntheticRating(p, 10.0, 10.0, 1000, 1000, seed);
    EXPECT_EQ(rating, std::lround(300.5 + noise)) << seed;
    moved += rating != 300 && rating != 301 ? 1 : 0;
  }
  EXPECT_GT(moved, 5);  // |noise| beyond 1 point (2 SD) for about 5 % of the seeds
}

}  // namespace
}  // namespace glissade::study
