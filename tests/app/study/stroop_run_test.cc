// The Stroop task: a word every 2 s in another colour's ink, seeded; the thesis's scoring.
#include "study/stroop_run.h"

#include <gtest/gtest.h>

namespace glissade::study {
namespace {

// The thesis's task: a word every 2 s, four colours, penalties 2, 1 and 3.
StroopTask thesisTask() {
  StroopTask t;
  t.colours = {"red", "green", "blue", "yellow"};
  return t;
}

TEST(StroopRunTest, AWordEveryIntervalInAnotherColoursInk) {
  StroopRun task(thesisTask(), 5);
  std::vector<StroopWord> shown;
  for (int i = 0; i <= 6000; ++i) {  // 60 s at 100 Hz
    if (auto w = task.update(0.01 * i)) shown.push_back(*w);
  }
  ASSERT_EQ(shown.size(), 31u);  // at 0, 2, ..., 60 s
  std::vector<int> inks(4, 0);
  for (std::size_t k = 0; k < shown.size(); ++k) {
    EXPECT_NEAR(shown[k].t_shown, 2.0 * k, 1e-9);
    EXPECT_EQ(shown[k].number, static_cast<int>(k));
    EXPECT_NE(shown[k].word, shown[k].ink);
    ASSERT_GE(shown[k].ink, 0);
    ASSERT_LT(shown[k].ink, 4);
    ++inks[shown[k].ink];
  }
  for (int c = 0; c < 4; ++c) EXPECT_GT(inks[c], 0) << c;  // every colour comes up
  // the same seed, the same words; another seed, other words
  StroopRun same(thesisTask(), 5), other(thesisTask(), 6);
  int differ = 0;
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const auto a = same.update(2.0 * k), b = other.update(2.0 * k);
    EXPECT_EQ(a->ink, shown[k].ink);
    EXPECT_EQ(a->word, shown[k].word);
    differ += (b->ink != a->ink || b->word != a->word) ? 1 : 0;
  }
  EXPECT_GT(differ, 5);
}

TEST(StroopRunTest, OmissionsCountTwoWrongColoursOneCollisionsThree) {
  StroopRun task(thesisTask(), 1);
  auto w = task.update(0.0);
  ASSERT_TRUE(w);
  EXPECT_EQ(task.answer(w->ink), StroopAnswer::kCorrect);
  EXPECT_EQ(task.answer(w->word), StroopAnswer::kIgnored);  // one answer per word
  w = task.update(2.0);
  EXPECT_EQ(task.answer(w->word), StroopAnswer::kWrong);   // read the word, not the ink
  task.update(4.0);                                        // not answered...
  task.update(6.0);                                        // ...an omission when the next comes
  task.collided(2);
  task.finish();                                           // the last one unanswered too
  const StroopTally& s = task.tally();
  EXPECT_EQ(s.shown, 4);
  EXPECT_EQ(s.correct, 1);
  EXPECT_EQ(s.wrong, 1);
  EXPECT_EQ(s.omitted, 2);
  EXPECT_EQ(s.collisions, 2);
  EXPECT_EQ(s.mistakes, 2 * 2 + 1 * 1 + 3 * 2);
  EXPECT_EQ(task.answer(0), StroopAnswer::kIgnored);  // nothing on the screen
}

}  // namespace
}  // namespace glissade::study
