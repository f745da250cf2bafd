// What every velocity filter reads in one tick.
#pragma once

#include <algorithm>
#include <cmath>

#include "glissade/controllers/limitation.h"

namespace glissade {

// The operator's command and the limitations near the arm, in task space.
struct FilterInput {
  VectorT v_user;                              // commanded twist / velocity [m/s, rad/s]
  const LimitationSet* limitations = nullptr;  // candidates within their activation distance
};

// Whether v moves into limitation l (normal . v below its rate), within `tolerance`.
inline bool movesInto(const Limitation& l, const VectorT& v, double tolerance) {
  return l.normal.dot(v) < l.rate - tolerance;
}

// The absolute tolerance of the `movesInto` tests of one tick: `relative` times the speeds at
// play, the command's and the moving limitations' rates (a floor of 1e-12 for a zero command).
inline double commandTolerance(const FilterInput& input, double relative) {
  double scale = input.v_user.norm();
  const LimitationSet& set = *input.limitations;
  for (int i = 0; i < set.count; ++i) scale = std::max(scale, std::abs(set[i].rate));
  return relative * std::max(1e-12, scale);
}

// The filters' last guard: an output that still moves into a limitation beyond 1e3 times the
// tolerance (a numerically stubborn case) is answered by holding still, never by moving in.
// Returns true if it held still.
inline bool holdStillIfMovingInto(const LimitationSet& set, double tolerance, VectorT* v) {
  for (int i = 0; i < set.count; ++i) {
    if (movesInto(set[i], *v, 1e3 * tolerance)) {
      v->setZero();
      return true;
    }
  }
  return false;
}

}  // namespace glissade
