// Prints the random draws of one synthetic run, exactly (doubles as %a hex floats), for
// portable_seeds_test.sh, which builds this program with g++ and libstdc++ and with clang++
// and libc++ and compares the two outputs byte for byte. It calls the very functions the
// engine and the study draw with, header-only: glissade/sim/portable_random.h and
// study/study_draws.h (tests/engine/sim/synthetic_operator_test.cc and
// tests/app/study/study_draws_test.cc hold the real code to them). With --std it prints draws
// of the standard library's own distributions instead, which differ between the libraries:
// the script's check that its comparison can fail.
//
// usage: draws [--std] [SEED]   (SEED: the study's seed, 1 by default)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "glissade/sim/portable_random.h"
#include "study/study_draws.h"

namespace {

using glissade::RandomEngine;

// Each distribution on its own, over edge cases: bounds of 1 and near 2^64 (where half of
// the outputs are rejected), negative and full-width integer ranges, and shuffles.
void printDistributions() {
  RandomEngine engine(42);
  std::printf("# distributions, engine seeded 42\n");
  for (const unsigned long long bound : {1ull, 2ull, 3ull, 7ull, 1000ull, (1ull << 63) + 1, ~0ull}) {
    for (int k = 0; k < 8; ++k) std::printf("below %llu: %llu\n", bound, static_cast<unsigned long long>(glissade::uniformBelow(engine, bound)));
  }
  for (int k = 0; k < 16; ++k) std::printf("int [-5, 5]: %d\n", glissade::uniformInt(engine, -5, 5));
  for (int k = 0; k < 8; ++k) std::printf("int [INT_MIN, INT_MAX]: %d\n", glissade::uniformInt(engine, -2147483647 - 1, 2147483647));
  for (int k = 0; k < 16; ++k) std::printf("uniform01: %a\n", glissade::uniform01(engine));
  for (int k = 0; k < 16; ++k) std::printf("real [-1.5, 2.5]: %a\n", glissade::uniformReal(engine, -1.5, 2.5));
  for (int k = 0; k < 32; ++k) std::printf("normal: %a\n", glissade::standardNormal(engine));
  for (int k = 0; k < 4; ++k) {
    std::vector<int> items = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
    glissade::shuffleItems(engine, &items);
    std::printf("shuffle:");
    for (int i : items) std::printf(" %d", i);
    std::printf("\n");
  }
}

// The draws of participant S01 of a study seeded `seed` (the ch3 study: five trials, ordinals
// 0 to 4, the questionnaire of five items after each of the first three), and the traits of the
// docs' thirteen participants.
void printSyntheticRun(unsigned seed) {
  const int number = 1;
  std::printf("# synthetic study, seed %u\n", seed);
  for (int n = 1; n <= 13; ++n) {
    const glissade::study::TraitDraws d = glissade::study::traitDraws(seed, n);
    std::printf("S%02d traits: %a %a %a %a %a %a %a %a\n", n, d.skill, d.max_speed, d.noise, d.one_axis,
                d.stall_time, d.stroop_wrong, d.stroop_reaction, d.rating_bias);
    const glissade::study::HumanTraitDraws h = glissade::study::humanTraitDraws(seed, n);
    std::printf("S%02d human traits: %a %a %a %a %a\n", n, h.several_axes, h.speed, h.rotation,
                h.stroop, h.stall);
  }
  for (int ordinal = 0; ordinal < 5; ++ordinal) {
    // the operator's first 120 normals: its noise of 40 ticks (fewer where a detour draws)
    const unsigned operator_seed = glissade::study::operatorSeed(seed, number, ordinal);
    RandomEngine op(operator_seed);
    std::printf("S01 trial %d operator seed %u\n", ordinal, operator_seed);
    for (int k = 0; k < 120; ++k) std::printf("normal: %a\n", glissade::standardNormal(op));
    // the Stroop words (the trial's Stroop seed as study_session.cc makes it for order row 0)
    // and the synthetic participant's answers to them
    const unsigned stroop_seed = seed * 7919u + static_cast<unsigned>(1 * 131 + ordinal + 1);
    RandomEngine words(stroop_seed), answers(stroop_seed + 1);
    std::printf("S01 trial %d Stroop seed %u\n", ordinal, stroop_seed);
    for (int k = 0; k < 30; ++k) {
      const glissade::study::StroopColours c = glissade::study::stroopColours(words, 4);
      const glissade::study::StroopAnswerDraw a = glissade::study::stroopAnswerDraw(answers);
      std::printf("word %d ink %d answer %a delay %a\n", c.word, c.ink, a.choice, a.delay);
    }
  }
  for (int ordinal = 1; ordinal <= 3; ++ordinal) {
    for (std::size_t item = 0; item < 5; ++item) {
      const unsigned noise_seed = glissade::study::ratingSeed(seed, number, ordinal, item);
      std::printf("rating %d item %zu seed %u noise %a\n", ordinal, item, noise_seed,
                  glissade::study::ratingNoise(noise_seed));
    }
  }
}

// The standard library's distributions over the same (fully specified) engine.
void printStandardDistributions(unsigned seed) {
  std::mt19937_64 engine(seed);
  std::uniform_int_distribution<int> integer(0, 9);
  std::uniform_real_distribution<double> real(-1.5, 2.5);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 32; ++k) std::printf("std int [0, 9]: %d\n", integer(engine));
  for (int k = 0; k < 32; ++k) std::printf("std real [-1.5, 2.5]: %a\n", real(engine));
  for (int k = 0; k < 32; ++k) std::printf("std normal: %a\n", normal(engine));
}

}  // namespace

int main(int argc, char** argv) {
  bool standard = false;
  unsigned seed = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--std") == 0) {
      standard = true;
    } else {
      char* end = nullptr;
      const unsigned long value = std::strtoul(argv[i], &end, 10);
      if (*argv[i] == '\0' || *end != '\0' || value > 0xffffffffu) {
        std::fprintf(stderr, "draws: %s: expected --std or a seed (0 to 4294967295)\n", argv[i]);
        return 2;
      }
      seed = static_cast<unsigned>(value);
    }
  }
  // which library this build uses, on stderr so that the outputs stay comparable
#if defined(_LIBCPP_VERSION)
  std::fprintf(stderr, "standard library: libc++ %d\n", _LIBCPP_VERSION);
#elif defined(__GLIBCXX__)
  std::fprintf(stderr, "standard library: libstdc++ %d\n", __GLIBCXX__);
#else
  std::fprintf(stderr, "standard library: unknown\n");
#endif
  if (standard) {
    printStandardDistributions(seed);
  } else {
    printDistributions();
    printSyntheticRun(seed);
  }
  return 0;
}
