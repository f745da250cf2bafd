// The divided-attention secondary task of the thesis (section 1.6.3): every 2 s a colour word is
// shown in the ink of another colour, and the participant names the ink aloud; the experimenter
// keys what was said. Omitting an answer counts as two mistakes, a wrong colour as one and a
// collision of the arm as three.
#pragma once

#include <optional>
#include <random>
#include <string>
#include <vector>

namespace glissade {

struct StroopOptions {
  double interval = 2.0;  // a new word this often [s]
  std::vector<std::string> colours = {"red", "green", "blue", "yellow"};
  int omission_penalty = 2;
  int wrong_penalty = 1;
  int collision_penalty = 3;
};

// One word on the screen: the colour it spells and the ink it is drawn in (never the same).
struct StroopWord {
  int number = 0;        // 0, 1, 2, ... in order of showing
  double t_shown = 0.0;  // [s]
  int word = 0;          // index into StroopOptions::colours
  int ink = 0;           // index into StroopOptions::colours, != word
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
  int mistakes = 0;  // omitted * omission + wrong * wrong_penalty + collisions * collision
};

// The word sequence (seeded: the same seed gives the same words) and the score.
class StroopTask {
 public:
  StroopTask(const StroopOptions& options, unsigned seed);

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
  const StroopOptions& options() const { return options_; }

 private:
  void close();
  void recount();

  StroopOptions options_;
  std::mt19937 rng_;
  std::optional<StroopWord> current_;
  bool answered_ = false;
  double next_time_ = 0.0;
  StroopTally tally_;
};

}  // namespace glissade
