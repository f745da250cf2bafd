#include "study/stroop_task.h"

#include <stdexcept>

namespace glissade {

StroopTask::StroopTask(const StroopOptions& options, unsigned seed) : options_(options), rng_(seed) {
  if (options_.colours.size() < 2) throw std::invalid_argument("Stroop task: at least two colours");
  if (!(options_.interval > 0.0)) throw std::invalid_argument("Stroop task: a positive interval");
}

std::optional<StroopWord> StroopTask::update(double t) {
  if (t < next_time_) return std::nullopt;
  close();
  const int n = static_cast<int>(options_.colours.size());
  StroopWord w;
  w.number = tally_.shown;
  w.t_shown = t;
  w.word = std::uniform_int_distribution<int>(0, n - 1)(rng_);
  // an ink other than the word: one of the n - 1 others
  w.ink = (w.word + 1 + std::uniform_int_distribution<int>(0, n - 2)(rng_)) % n;
  current_ = w;
  answered_ = false;
  ++tally_.shown;
  next_time_ += options_.interval;
  if (next_time_ <= t) next_time_ = t + options_.interval;  // a late update skips, not bursts
  return w;
}

StroopAnswer StroopTask::answer(int colour) {
  if (!current_ || answered_) return StroopAnswer::kIgnored;
  answered_ = true;
  const bool right = colour == current_->ink;
  ++(right ? tally_.correct : tally_.wrong);
  recount();
  return right ? StroopAnswer::kCorrect : StroopAnswer::kWrong;
}

void StroopTask::collided(int count) {
  tally_.collisions += count;
  recount();
}

void StroopTask::finish() {
  close();
  current_.reset();
}

void StroopTask::close() {
  if (current_ && !answered_) ++tally_.omitted;
  answered_ = true;
  recount();
}

void StroopTask::recount() {
  tally_.mistakes = options_.omission_penalty * tally_.omitted + options_.wrong_penalty * tally_.wrong +
                    options_.collision_penalty * tally_.collisions;
}

}  // namespace glissade
