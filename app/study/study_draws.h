// The random draws of a study: the Stroop words (stroop_run.h) and everything a synthetic
// participant decides by chance (synthetic_study.h), each from a RandomEngine whose seed the
// study derives from its own. Header-only over glissade/sim/portable_random.h and the standard
// library, so that tests/portable_seeds/draws.cc builds these very functions with any standard
// library and shows that a seed gives the same study on each.
#pragma once

#include <cstddef>
#include <random>

#include "glissade/sim/portable_random.h"

namespace glissade::study {

// The colours of one Stroop word among n >= 2 colours (indices into StroopTask::colours).
struct StroopColours {
  int word = 0;  // the colour the word spells
  int ink = 0;   // the colour it is drawn in, never the word's
};

// The next word's colours: the word uniform in [0, n - 1], then the ink uniform among the
// n - 1 others (word + 1 + uniformInt(0, n - 2), mod n).
inline StroopColours stroopColours(RandomEngine& engine, int n) {
  StroopColours c;
  c.word = uniformInt(engine, 0, n - 1);
  c.ink = (c.word + 1 + uniformInt(engine, 0, n - 2)) % n;
  return c;
}

// The uniform draws in [0, 1) that make a synthetic participant's traits, in the order they
// are drawn (synthetic_study.cc says what each becomes).
struct TraitDraws {
  double skill = 0.0;            // 0: a novice, 1: an expert
  double max_speed = 0.0;
  double noise = 0.0;
  double one_axis = 0.0;         // below 0.6: one axis at a time
  double stall_time = 0.0;
  double stroop_wrong = 0.0;
  double stroop_reaction = 0.0;
  double rating_bias = 0.0;
};

// The trait draws of participant `number` of a study seeded `seed`: eight uniform01 from a
// RandomEngine seeded with std::seed_seq{seed, number, 0x5eed}.
inline TraitDraws traitDraws(unsigned seed, int number) {
  std::seed_seq seq{seed, static_cast<unsigned>(number), 0x5eedu};
  RandomEngine engine(seq);
  TraitDraws d;
  d.skill = uniform01(engine);
  d.max_speed = uniform01(engine);
  d.noise = uniform01(engine);
  d.one_axis = uniform01(engine);
  d.stall_time = uniform01(engine);
  d.stroop_wrong = uniform01(engine);
  d.stroop_reaction = uniform01(engine);
  d.rating_bias = uniform01(engine);
  return d;
}

// The uniform draws in [0, 1) that make a synthetic participant's human-operator traits
// (glissade/sim/human_operator_parameters.h, personOf), in the order they are drawn. Drawn
// from an engine of their own, so that the pursuit operator's participants stay as they were.
struct HumanTraitDraws {
  double several_axes = 0.0;  // below the population's share: several axes at once
  double speed = 0.0;         // reaction, decision and switch times
  double rotation = 0.0;      // rotation trial time and perception noise
  double stroop = 0.0;        // letting go of the stick at a Stroop word
  double stall = 0.0;         // patience before trying something else
};

// The human trait draws of participant `number` of a study seeded `seed`: five uniform01 from
// a RandomEngine seeded with std::seed_seq{seed, number, 0x4a4d}.
inline HumanTraitDraws humanTraitDraws(unsigned seed, int number) {
  std::seed_seq seq{seed, static_cast<unsigned>(number), 0x4a4du};
  RandomEngine engine(seq);
  HumanTraitDraws d;
  d.several_axes = uniform01(engine);
  d.speed = uniform01(engine);
  d.rotation = uniform01(engine);
  d.stroop = uniform01(engine);
  d.stall = uniform01(engine);
  return d;
}

// The seed of the synthetic operator (its normals: glissade/sim/synthetic_operator.h) in the
// trial with ordinal `ordinal` of participant `number` of a study seeded `seed`.
inline unsigned operatorSeed(unsigned seed, int number, int ordinal) {
  return seed * 104729u + static_cast<unsigned>(number * 1009 + ordinal + 1);
}

// How a synthetic participant answers one Stroop word: two uniform01 from the answerer's
// engine (seeded with the trial's Stroop seed + 1), drawn when the word appears.
struct StroopAnswerDraw {
  double choice = 0.0;  // below the omission probability: no answer; then the word; else the ink
  double delay = 0.0;   // the reaction time is stroop_reaction * (0.7 + 0.6 * delay)
};

// The draws for the next word, choice first.
inline StroopAnswerDraw stroopAnswerDraw(RandomEngine& engine) {
  StroopAnswerDraw d;
  d.choice = uniform01(engine);
  d.delay = uniform01(engine);
  return d;
}

// The seed of the noise of questionnaire item `item` as participant `number` of a study seeded
// `seed` rates a condition; `ordinal` is one more than the ordinal of the trial rated.
inline unsigned ratingSeed(unsigned seed, int number, int ordinal, std::size_t item) {
  return seed ^ static_cast<unsigned>(number * 7 + ordinal * 31 + item);
}

// The noise added to one Likert rating: 0.5 * standardNormal from a RandomEngine seeded with
// `noise_seed` [points].
inline double ratingNoise(unsigned noise_seed) {
  RandomEngine engine(noise_seed);
  return 0.5 * standardNormal(engine);
}

}  // namespace glissade::study
