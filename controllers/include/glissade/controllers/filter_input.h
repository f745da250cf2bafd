// What every velocity filter reads in one tick.
#pragma once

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

}  // namespace glissade
