#include "study/stroop_run.h"

#include <stdexcept>

#include "study/study_draws.h"

namespace glissade::study {

StroopRun::StroopRun(const StroopTask& task, unsigned seed) : task_(task), rng_(seed) {
  if (task_.colours.size() < 2) throw std::invalid_argument("Stroop task: at least two colours");
  if (!(task_.interval_s > 0.0)) throw std::invalid_argument("Stroop task: a positive interval");
}

std::optional<StroopWord> StroopRun::update(double t) {
  if (t < next_time_) return std::nullopt;
  close();
  const int n = static_cast<int>(task_.colours.size());
  StroopWord w;
  w.number = tally_.shown;
  w.t_shown = t;
  // a word, and an ink other than the word: one of the n - 1 others
  const StroopColours colours = stroopColours(rng_, n);
  w.word = colours.word;
  w.ink = colours.ink;
  current_ = w;
  answered_ = false;
  ++tally_.shown;
  next_time_ += task_.interval_s;
  if (next_time_ <= t) next_time_ = t + task_.interval_s;  // a late update skips, not bursts
  return w;
}

StroopAnswer StroopRun::answer(int colour) {
  if (!current_ || answered_) return StroopAnswer::kIgnored;
  answered_ = true;
  const bool right = colour == current_->ink;
  ++(right ? tally_.correct : tally_.wrong);
  recount();
  return right ? StroopAnswer::kCorrect : StroopAnswer::kWrong;
}

void StroopRun::collided(int count) {
  tally_.collisions += count;
  recount();
}

void StroopRun::finish() {
  close();
  current_.reset();
}

void StroopRun::close() {
  if (current_ && !answered_) ++tally_.omitted;
  answered_ = true;
  recount();
}

void StroopRun::recount() {
  tally_.mistakes = task_.omission_penalty * tally_.omitted +
                    task_.wrong_colour_penalty * tally_.wrong +
                    task_.collision_penalty * tally_.collisions;
}

}  // namespace glissade::study
