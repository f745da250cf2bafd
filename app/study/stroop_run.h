// The divided-attention secondary task of the thesis (section 1.6.3): every 2 s a colour word is
// shown in the ink of another colour, and the participant names the ink aloud; the experimenter
// keys what was said. Omitting an answer counts as two mistakes, a wrong colour as one and a
// collision of the arm as three.
#pragma once

#include <optional>

#include "glissade/sim/portable_random.h"
#include "study/protocol.h"

namespace glissade::study {

// One word on the screen: the colour it spells and the ink it is drawn in (never the same).
struct StroopWord {
  int number = 0;        // 0, 1, 2, ... in order of showing
  double t_shown = 0.0;  // [s]
  int word = 0;          // index into StroopTask::colours
  int ink = 0;           // index into StroopTask::colours, != word
};

// How a keyed answer was taken.
enum class StroopAnswer { kCorrect, kWrong, kIgnored /* no word up, or already answered */ };

// The counts that make the score.
struct StroopTally {
  int shown = 0;
  int correct = 0;
  int wrong = 0;
  int omitted = 0;
  int collisions = 0;
  int mistakes = 0;  // the penalties of the omissions, wrong colours and collisions
};

// One run of the task (a trial): the word sequence, seeded (the same seed gives the same
// words on every platform: each word's colours are stroopColours, study_draws.h, from a
// RandomEngine seeded with `seed`), and the score.
class StroopRun {
 public:
  // `task` must have at least two colours and a positive interval (loadProtocol checks).
  StroopRun(const StroopTask& task, unsigned seed);

  // Advances to time t [s] (from the trial's start); returns the word shown now if one is due,
  // closing the previous one (an omission if it went unanswered).
  std::optional<StroopWord> update(double t);
  // The experimenter keyed `colour` (an index into the colours) for the word on the screen.
  StroopAnswer answer(int colour);
  // The arm collided `count` times.
  void collided(int count);
  // Closes the word on the screen (end of the trial).
  void finish();

  const StroopTally& tally() const { return tally_; }
  const std::optional<StroopWord>& current() const { return current_; }
  const StroopTask& task() const { return task_; }

 private:
  void close();
  void recount();

  StroopTask task_;
  RandomEngine rng_;
  std::optional<StroopWord> current_;
  bool answered_ = false;
  double next_time_ = 0.0;
  StroopTally tally_;
};

}  // namespace glissade::study
