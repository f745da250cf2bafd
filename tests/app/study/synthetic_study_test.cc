// The synthetic participants: reproducible from the seed, varied across participants, and
// rating a condition lower the longer it took and the more it collided.
#include "study/synthetic_study.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace glissade::study
