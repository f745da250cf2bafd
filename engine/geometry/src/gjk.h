// The GJK distance between two cores that are apart (engine-internal: Bullet types).
#pragma once

#include <LinearMath/btVector3.h>

#include "cores.h"
#include "simplex.h"

namespace glissade {

// The distance between the cores, A translated by `shift`; `guess` is a direction from B to A.
// GJK with the closest-point sub-algorithm of simplex.h, to a relative duality gap of 1e-14.
// Invalid when they overlap or touch (within 1e-13 of the cores' size); `last` (if given) then
// holds the simplex about the origin, from which EPA starts (epa.h).
CoreDistance gjk(const Cores& cores, const btVector3& shift, const btVector3& guess,
                 Simplex* last = nullptr);

}  // namespace glissade
