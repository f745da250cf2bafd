// The sliding algorithm (thesis ch. 1 and 3): project the command on the orthogonal complement
// of the limitations it moves into, and repeat until it moves into none.
#pragma once

#include "glissade/controllers/filter_input.h"
#include "glissade/controllers/filter_status.h"

namespace glissade {

// How translation and rotation share the limitations (thesis 3.2.6).
enum class SlidingVariant {
  kTrTr,  // the whole twist slides on the whole 6-D limitations (TR-TR)
  kTtRr,  // translation slides on the translational parts, rotation on the rotational parts
};

// Tuning of the sliding filter.
struct SlidingParameters {
  double stuck_ratio = 0.05;  // output below this fraction of the command reads as "stuck" [-]
  double tolerance = 1e-9;    // a dot product below -tolerance*|v| moves into a limitation [-]
};

// The sliding filter. For a 3-D task both variants are the single filter of chapter 1.
// update() never allocates and never throws.
class SlidingFilter {
 public:
  SlidingFilter(int task_dim, SlidingVariant variant, SlidingParameters params = {});

  // Filters one command. Every limitation in the input that the output would move into is
  // made active, and the projection repeated, so the output moves into none of them.
  FilterStatus update(const FilterInput& input, FilterOutput* output) const;

  SlidingVariant variant() const { return variant_; }

 private:
  int task_dim_;
  SlidingVariant variant_;
  SlidingParameters params_;
};

// For moving limitations: the smallest change of v, within the span of the listed limitations'
// normals, that brings each to normal . v = rate. Returns false (v unchanged) when every listed
// rate is zero and v already lies on them, the static case.
bool correctForRates(const LimitationSet& set, const int* indices, int count, VectorT* v);

}  // namespace glissade
