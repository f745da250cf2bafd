// The penetration of two cores as the maximum over unit n of the separated distance
// sd(A + t n, B) - t, found by Newton's method on the unit sphere (engine-internal: Bullet
// types). For any unit n and t >= 0, sd(A + t n, B) <= sd(A, B) + t, with equality at the
// optimal normal; so only distances of cores that are apart are needed (GJK or a closed form).
// It serves where EPA cannot or need not be exact: where the Minkowski difference is flat (as
// for crossing segments) or curved, and near contact.
#pragma once

#include <LinearMath/btVector3.h>

#include "cores.h"

namespace glissade {

// The distance of the cores with A translated by `shift`, valid only when they are apart
// (`guess`: a direction from B to A): gjk (gjk.h) or a closed form (cylinder_distance.h). A
// non-owning reference to a callable `CoreDistance (const btVector3& shift, const btVector3&
// guess)`, which must outlive it; it allocates nothing.
class SeparatedDistance {
 public:
  template <typename F>
  SeparatedDistance(const F& f)  // implicit: from a lambda at the call
      : object_(&f), call_([](const void* o, const btVector3& shift, const btVector3& guess) {
          return (*static_cast<const F*>(o))(shift, guess);
        }) {}

  // The distance of A + shift and B.
  CoreDistance operator()(const btVector3& shift, const btVector3& guess) const {
    return call_(object_, shift, guess);
  }

 private:
  const void* object_;
  CoreDistance (*call_)(const void*, const btVector3&, const btVector3&);
};

// Maximises sd(A + t n, B) - t over the unit sphere by Newton's method on the residual nu - n
// (nu: the normal found at n), from the guess (of `count`, zero ones skipped) with the least
// overlap and with t just past it; then once more with t just past the penetration found, so
// that the maximum found is within that margin of the global one. Invalid if no guess is
// nonzero or no probe is apart.
CoreDistance probePenetration(const Cores& cores, const SeparatedDistance& apart,
                              const btVector3* guesses, int count);

}  // namespace glissade
